# grit_compare: `grit compare`: reference tables (CSV), run summaries (summary.json), matching,
# the error arithmetic, the side-by-side report and compare.csv; the plots are drawn by
# scripts/plot_compare.py (docs/compare.md).
add_library(grit_compare STATIC
  csv.cpp
  quantities.cpp
  reference_table.cpp
  run_summary.cpp
  matching.cpp
  report.cpp
  plots.cpp
  command.cpp)
target_link_libraries(grit_compare PUBLIC grit_app grit_output grit_options)
target_compile_definitions(grit_compare PRIVATE
  GRIT_PLOT_COMPARE_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/plot_compare.py")
