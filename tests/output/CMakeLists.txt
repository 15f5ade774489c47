# The tests read result.h5 with the HDF5 C API directly (not through grit_output), so they check
# the file a user gets, not the library's idea of it.
find_package(HDF5 REQUIRED COMPONENTS C)

grit_test(test_output
  SOURCES test_recorder.cpp test_series.cpp test_resume.cpp test_kill.cpp test_xdmf.cpp
          test_checkpoint.cpp test_json.cpp test_json_reader.cpp test_plot_script.cpp xml.cpp xdmf_check.cpp
  LIBS grit_output grit_test_support)
target_include_directories(test_output SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(test_output PRIVATE ${HDF5_C_DEFINITIONS} GRIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
