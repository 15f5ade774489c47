# grit sweep: --vary values, plans and their file, the table writers (fast, no runs), and the
# command end to end on real runs of tests/cli/small_impact.toml (serial, killed, interrupted,
# resumed, and on 2 MPI ranks when grit is built with MPI).
find_package(HDF5 REQUIRED COMPONENTS C)
set(scene "${PROJECT_SOURCE_DIR}/tests/cli/small_impact.toml")

grit_test(test_sweep_parts
  SOURCES test_vary.cpp test_plan.cpp test_table.cpp
  LIBS grit_sweep grit_test_support)
target_include_directories(test_sweep_parts SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(test_sweep_parts PRIVATE ${HDF5_C_DEFINITIONS} GRIT_TEST_SCENE="${scene}")

grit_test(test_sweep
  SOURCES test_sweep.cpp
  LIBS grit_sweep grit_test_support)
target_include_directories(test_sweep SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(test_sweep PRIVATE ${HDF5_C_DEFINITIONS} GRIT_TEST_SCENE="${scene}"
  GRIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GRIT_EXECUTABLE="$<TARGET_FILE:grit>")
if(GRIT_MPI AND MPI_C_FOUND AND MPIEXEC_EXECUTABLE)
  target_compile_definitions(test_sweep PRIVATE GRIT_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
add_dependencies(test_sweep grit)
