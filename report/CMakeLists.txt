# Regression tracking and reports: compare, report, history.
gfo_library(report
  compare.cpp
  conditions_verdict.cpp
  gnuplot.cpp
  history.cpp
  html_report.cpp
  mann_whitney.cpp
  paired.cpp
  compare_builds.cpp
  value_format.cpp
)
target_link_libraries(gfo_report PUBLIC gfo_campaign gfo_problems gfo_solvers gfo_common
  nlohmann_json::nlohmann_json)
