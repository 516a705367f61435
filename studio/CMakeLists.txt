# gfobench studio: the teaching page's web server and JSON API (include/gfo/studio/), and the
# page itself (web/), copied to share/gfobench/studio in the build tree and installed there.
# The server is the studio's own (http.cpp, server.cpp); the tests' client is cpp-httplib's
# (tests/studio/CMakeLists.txt).

gfo_library(studio
  api.cpp
  api_support.cpp
  direct_rectangles.cpp
  jobs.cpp
  routes.cpp
  sessions.cpp
  http.cpp
  recording.cpp
  server.cpp
)
target_link_libraries(gfo_studio PUBLIC gfo_problems gfo_solvers)
target_link_libraries(gfo_studio PRIVATE gfo_campaign gfo_common nlohmann_json::nlohmann_json
  Threads::Threads)
target_include_directories(gfo_studio PRIVATE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_compile_definitions(gfo_studio PRIVATE
  GFO_STUDIO_INSTALLED_WEB_ROOT="${CMAKE_INSTALL_FULL_DATADIR}/gfobench/studio")

# The page's files, beside the programs of the build tree as they are in an installed tree
# (bin/../share/gfobench/studio), so that default_web_root() finds them in both.
file(GLOB_RECURSE gfo_studio_web_files CONFIGURE_DEPENDS
  RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/web ${CMAKE_CURRENT_SOURCE_DIR}/web/*)
set(gfo_studio_web_outputs)
foreach(file IN LISTS gfo_studio_web_files)
  set(output ${PROJECT_BINARY_DIR}/share/gfobench/studio/${file})
  add_custom_command(OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/web/${file} ${output}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/${file} VERBATIM)
  list(APPEND gfo_studio_web_outputs ${output})
endforeach()
add_custom_target(gfo_studio_web ALL DEPENDS ${gfo_studio_web_outputs})
add_dependencies(gfo_studio gfo_studio_web)
if(GFO_INSTALL)
  install(DIRECTORY web/ DESTINATION ${CMAKE_INSTALL_DATADIR}/gfobench/studio)
endif()
