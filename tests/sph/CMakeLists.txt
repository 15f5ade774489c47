grit_test(test_sph_numerics
  SOURCES test_kernel.cpp test_neighbour_grid.cpp test_corrections.cpp test_erosion.cpp test_target_body.cpp
          test_space_filling_order.cpp
          test_target_extent.cpp test_pair_force.cpp test_surface_traction.cpp
  LIBS grit_sph)
grit_test(test_sph_dynamics
  SOURCES test_conservation.cpp test_effects.cpp test_elastic_wave.cpp test_plate.cpp test_failure.cpp test_softening.cpp test_neighbour_skin.cpp test_objectivity.cpp
          test_pair_cache.cpp test_energy_ledger.cpp test_nonlocal_average.cpp test_viscosity_reconstruction.cpp test_viscosity_limiter.cpp
  LIBS grit_sph)
add_subdirectory(constitutive)
