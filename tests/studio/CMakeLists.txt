# The studio: its recording and JSON API (GoogleTest, a server on an ephemeral port), and its
# page in Debian's chromium driven by puppeteer-core (installed by npm from the committed
# browser/package-lock.json into the build tree).
# The tests' HTTP client: cpp-httplib's (Debian's libcpp-httplib-dev, known by pkg-config), an
# implementation of HTTP other than the server's own.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GFO_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
gfo_test(test_studio api_test.cpp command_test.cpp hostile_test.cpp recording_test.cpp
  LINK gfobench::studio gfobench::campaign PkgConfig::GFO_HTTPLIB nlohmann_json::nlohmann_json)
target_compile_definitions(test_studio PRIVATE
  GFO_STUDIO_WEB_ROOT="${PROJECT_SOURCE_DIR}/studio/web" GFOBENCH_BINARY="$<TARGET_FILE:gfobench>")
add_dependencies(test_studio gfobench)

find_program(GFO_NODE node)
find_program(GFO_NPM npm)
set(browser_dir ${CMAKE_CURRENT_BINARY_DIR}/browser)
if(GFO_NODE AND GFO_NPM)
  configure_file(browser/package.json ${browser_dir}/package.json COPYONLY)
  configure_file(browser/package-lock.json ${browser_dir}/package-lock.json COPYONLY)
  add_test(NAME studio_browser_setup
    COMMAND ${GFO_NPM} ci --no-audit --no-fund --loglevel=error
    WORKING_DIRECTORY ${browser_dir})
  set_tests_properties(studio_browser_setup PROPERTIES FIXTURES_SETUP studio_browser TIMEOUT 600
    ENVIRONMENT "PUPPETEER_SKIP_DOWNLOAD=1")
  add_test(NAME studio_browser
    COMMAND ${GFO_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.mjs
      --gfobench $<TARGET_FILE:gfobench> --modules ${browser_dir}
      --out ${CMAKE_CURRENT_BINARY_DIR}/browser-artefacts)
  set_tests_properties(studio_browser PROPERTIES FIXTURES_REQUIRED studio_browser
    SKIP_RETURN_CODE 77 TIMEOUT 900 RUN_SERIAL TRUE)
else()
  add_test(NAME studio_browser COMMAND sh -c
    "echo 'SKIP: node and npm were not found (GFO_WITH_BROWSER=1 scripts/install-deps.sh installs them)'; exit 77")
  set_tests_properties(studio_browser PROPERTIES SKIP_RETURN_CODE 77)
endif()
