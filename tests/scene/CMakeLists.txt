# The scene format: parsing, validation messages, overrides, effects, the generated reference, the
# target lattice. Scenes used here live in good/ and bad/ (and the shipped ones in cases/).
grit_test(grit_scene_tests
  SOURCES
    bad_scenes_test.cpp
    collisions_test.cpp
    effects_test.cpp
    good_scenes_test.cpp
    materials_test.cpp
    overrides_test.cpp
    schema_doc_test.cpp
    target_lattice_test.cpp
    bodies_test.cpp
    fuzz_test.cpp
    presets_test.cpp
    contact_law_test.cpp
    smoothing_reach_test.cpp
  LIBS grit_scene)
target_compile_definitions(grit_scene_tests PRIVATE
  GRIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GRIT_SCENE_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
