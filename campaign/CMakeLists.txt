# Campaigns: campaign files, running trials in parallel with a journal, result sets, statistics.
gfo_library(campaign
  analysis.cpp
  campaign_spec.cpp
  campaign_file.cpp
  conditions.cpp
  footprint.cpp
  launch.cpp
  machine.cpp
  merge.cpp
  paired_runner.cpp
  results.cpp
  runner.cpp
  statistics.cpp
  summary.cpp
  to_toml.cpp
  toml_reader.cpp
)
target_link_libraries(gfo_campaign PUBLIC gfo_problems gfo_solvers nlohmann_json::nlohmann_json
  tomlplusplus::tomlplusplus Threads::Threads ${CMAKE_DL_LIBS})
target_link_libraries(gfo_campaign PRIVATE Eigen3::Eigen CLI11::CLI11)
target_include_directories(gfo_campaign PRIVATE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
# The MPI runner, only where MPI is found (GFO_MPI, top-level CMakeLists.txt).
if(GFO_MPI)
  target_sources(gfo_campaign PRIVATE mpi_runner.cpp)
  # By path rather than MPI::MPI_C, so that the exported targets need no find_dependency(MPI),
  # which would make a project using gfobench enable the C language.
  target_include_directories(gfo_campaign PRIVATE ${MPI_C_INCLUDE_DIRS})
  target_compile_options(gfo_campaign PRIVATE ${MPI_C_COMPILE_OPTIONS})
  target_compile_definitions(gfo_campaign PRIVATE ${MPI_C_COMPILE_DEFINITIONS})
  target_link_libraries(gfo_campaign PRIVATE ${MPI_C_LIBRARIES})
  target_compile_definitions(gfo_campaign PUBLIC GFO_HAVE_MPI=1)
endif()

# The flags results.json records: CMake's for this build type plus those of gfobench's own
# targets (-march=native among them).
string(TOUPPER "${CMAKE_BUILD_TYPE}" GFO_BUILD_TYPE_UPPER)
list(JOIN GFO_COMPILE_OPTIONS " " GFO_OWN_OPTIONS)
set(GFO_EFFECTIVE_CXX_FLAGS
  "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${GFO_BUILD_TYPE_UPPER}} ${GFO_OWN_OPTIONS}")
configure_file(build_info.hpp.in ${PROJECT_BINARY_DIR}/generated/campaign/build_info.hpp @ONLY)
target_include_directories(gfo_campaign PRIVATE $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)

# The default campaign, compiled in from its committed file (reconfigured when the file changes).
set(GFO_DEFAULT_CAMPAIGN_FILE ${PROJECT_SOURCE_DIR}/campaigns/default.toml)
file(READ ${GFO_DEFAULT_CAMPAIGN_FILE} GFO_DEFAULT_CAMPAIGN_TOML)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${GFO_DEFAULT_CAMPAIGN_FILE})
configure_file(default_campaign.hpp.in ${PROJECT_BINARY_DIR}/generated/campaign/default_campaign.hpp
  @ONLY)
