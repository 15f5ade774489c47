include(GoogleTest)

# grit_test(NAME SOURCES... [LIBS ...] [LABELS ...] [PREFIX P]): one GoogleTest binary, each test registered with CTest.
# Labels: "fast" runs in CI by default; "long" is validation that runs on demand (ctest -L long).
function(grit_test name)
  cmake_parse_arguments(ARG "" "PREFIX" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} grit_options GTest::gtest_main)
  if(NOT ARG_LABELS)
    set(ARG_LABELS fast)
  endif()
  gtest_discover_tests(${name} TEST_PREFIX "${ARG_PREFIX}" PROPERTIES LABELS "${ARG_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()

# grit_coarse_and_full(NAME SOURCES... LIBS ... LABEL L SWITCH MACRO [DEFINES ...]): one source,
# two binaries: NAME (label fast_L, MACRO=0: the coarse variant in CI) and NAME_full (label long_L,
# MACRO=1: finer and longer; its tests are named full.*). ctest -L takes a regular expression, so
# -L fast and -L long select them with the others, and -L L selects both. (One label each:
# gtest_discover_tests flattens a list of labels into separate properties.)
function(grit_coarse_and_full name)
  cmake_parse_arguments(ARG "" "LABEL;SWITCH" "SOURCES;LIBS;DEFINES" ${ARGN})
  grit_test(${name} SOURCES ${ARG_SOURCES} LIBS ${ARG_LIBS} LABELS fast_${ARG_LABEL})
  grit_test(${name}_full SOURCES ${ARG_SOURCES} LIBS ${ARG_LIBS} LABELS long_${ARG_LABEL} PREFIX "full.")
  target_compile_definitions(${name} PRIVATE ${ARG_SWITCH}=0 ${ARG_DEFINES})
  target_compile_definitions(${name}_full PRIVATE ${ARG_SWITCH}=1 ${ARG_DEFINES})
endfunction()

add_subdirectory(support)
add_subdirectory(sph)
add_subdirectory(rigid)
add_subdirectory(coupling)
add_subdirectory(output)
add_subdirectory(scene)
add_subdirectory(cli)
add_subdirectory(stability)
add_subdirectory(compare)
add_subdirectory(validation)
add_subdirectory(sweep)
add_subdirectory(sequence)
add_subdirectory(paraview)
