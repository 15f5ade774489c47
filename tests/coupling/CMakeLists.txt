grit_test(test_coupling
  SOURCES test_surface_distance.cpp test_impact.cpp test_restart.cpp test_hertz.cpp test_bodies_and_walls.cpp
    test_grain_collisions.cpp test_resting_target.cpp test_kinematic_wall.cpp
  LIBS grit_coupling)
target_compile_definitions(test_coupling PRIVATE GRIT_SHAPES_DIR="${PROJECT_SOURCE_DIR}/cases/shapes")

# Validation against Hertz in 3D: minutes, not seconds. Run with ctest -L long.
grit_test(test_coupling_long SOURCES test_hertz_sphere.cpp LIBS grit_coupling LABELS long)
