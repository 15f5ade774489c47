add_subdirectory(scene)
add_subdirectory(output)
add_subdirectory(compare)
# The grit command: a thin front end over the libraries.
# grit_app: running a scene, or a sequence of impacts on one target (the command's core, also used
# by the end-to-end tests).
add_library(grit_app STATIC run.cpp run_end.cpp run_loop.cpp summary.cpp summary_json.cpp
  sequence/launch.cpp sequence/carry.cpp sequence/table.cpp sequence/sequence.cpp)
target_link_libraries(grit_app PUBLIC grit_coupling grit_scene grit_output grit_sph grit_options)
target_compile_definitions(grit_app PUBLIC GRIT_VERSION="${PROJECT_VERSION}")

add_subdirectory(sweep)

add_executable(grit main.cpp openmp_wait.cpp demo.cpp bench_sph.cpp bench_machine.cpp bench_accuracy.cpp)
target_link_libraries(grit PRIVATE grit_app grit_compare grit_sweep grit_options CLI11::CLI11)
