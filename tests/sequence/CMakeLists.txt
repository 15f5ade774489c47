# Sequential impacts on one target (cli/sequence/, docs/campaigns.md): the plan, its validation,
# the launch above the deformed surface and the carry-over without runs; then real sequences on
# tests/sequence/small_sequence.toml (600 particles, 3 impacts, a few seconds each test); the
# shipped case cases/sequence_square_al6061_2d.toml under the long label.
find_package(HDF5 REQUIRED COMPONENTS C)
set(scene "${CMAKE_CURRENT_SOURCE_DIR}/small_sequence.toml")

grit_test(test_sequence_parts SOURCES test_sequence_parts.cpp LIBS grit_app)
target_compile_definitions(test_sequence_parts PRIVATE GRIT_SEQUENCE_SCENE="${scene}"
  GRIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

grit_test(test_sequence_run
  SOURCES test_sequence_run.cpp
  LIBS grit_app grit_test_support)
target_include_directories(test_sequence_run SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(test_sequence_run PRIVATE ${HDF5_C_DEFINITIONS} GRIT_SEQUENCE_SCENE="${scene}"
  GRIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The shipped case (about two minutes on one core).
grit_test(test_sequence_case
  SOURCES test_sequence_case.cpp
  LIBS grit_app grit_test_support LABELS long)
target_include_directories(test_sequence_case SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(test_sequence_case PRIVATE ${HDF5_C_DEFINITIONS} GRIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
