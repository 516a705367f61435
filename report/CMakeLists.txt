# Regression tracking and reports: compare, report, history.
gfo_library(report
  compare.cpp
  conditions_verdict.cpp
  gnuplot.cpp
  history.cpp
  html_report.cpp
  mann_whitney.cpp
  paired.cpp
  report_section.cpp
  sections/all_problems.cpp
  sections/landscape.cpp
  sections/overview.cpp
  sections/plots.cpp
  sections/problems.cpp
  sections/summary.cpp
  compare_builds.cpp
  value_format.cpp
)
target_link_libraries(gfo_report PUBLIC gfo_campaign gfo_problems gfo_solvers gfo_common
  nlohmann_json::nlohmann_json)
target_include_directories(gfo_report PRIVATE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
