# Campaigns: campaign files, running trials in parallel with a journal, result sets, statistics.
add_library(gfo_campaign
  campaign_spec.cpp
  results.cpp
)
add_library(gfo::campaign ALIAS gfo_campaign)
target_link_libraries(gfo_campaign PUBLIC gfo::problems gfo::solvers nlohmann_json::nlohmann_json
  tomlplusplus::tomlplusplus Threads::Threads)
