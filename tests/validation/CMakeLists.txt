# Validation checks that hold whatever the reference data (docs/validation.md): energy bounds,
# symmetry and the rotation sense, speed scaling, convergence with resolution. test_validation is
# the coarse variant (in CI); test_validation_full runs the cases as written and finer.
grit_coarse_and_full(test_validation
  SOURCES impact_checks_test.cpp
  LIBS grit_app
  LABEL validation
  SWITCH GRIT_VALIDATION_FULL
  DEFINES GRIT_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
# The grain-cloud case, coarse (seconds): several grains, rigid collisions between them.
grit_test(test_grain_cloud SOURCES grain_cloud_test.cpp LIBS grit_app)
target_compile_definitions(test_grain_cloud PRIVATE GRIT_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
