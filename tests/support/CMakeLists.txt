# What tests in several folders share: files and folders (files.hpp, temp_dir.hpp), the thread
# count (omp_threads.hpp), Python checks (python.hpp), and reading result.h5 with the plain HDF5 C
# API, as a user's own program would (h5_read: the one compiled part, linked as grit_test_support).
find_package(HDF5 REQUIRED COMPONENTS C)
add_library(grit_test_support STATIC h5_read.cpp)
target_link_libraries(grit_test_support PUBLIC ${HDF5_C_LIBRARIES} PRIVATE grit_options)
target_include_directories(grit_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(grit_test_support SYSTEM PUBLIC ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(grit_test_support PUBLIC ${HDF5_C_DEFINITIONS})
