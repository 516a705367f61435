# Regression tracking and reports: compare, report, history.
add_library(gfo_report
  compare.cpp
  gnuplot.cpp
  history.cpp
  html_report.cpp
  mann_whitney.cpp
  trial_statistics.cpp
)
add_library(gfo::report ALIAS gfo_report)
target_link_libraries(gfo_report PUBLIC gfo::campaign gfo::problems gfo::solvers gfo::text_table
  nlohmann_json::nlohmann_json)
