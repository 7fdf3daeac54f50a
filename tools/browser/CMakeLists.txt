# The browser backend (docs/browser-backend.md): GPU jobs in headless Chromium's WebGL over the
# DevTools protocol. runner.js is a plain file embedded as a raw string literal.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/runner.js SK_RUNNER_JS)
string(FIND "${SK_RUNNER_JS}" ")SKJS\"" bad)
if(NOT bad EQUAL -1)
  message(FATAL_ERROR "tools/browser/runner.js contains the raw string delimiter )SKJS\"")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/runner.js)
configure_file(runner_js.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/runner_js.cpp @ONLY)
target_sources(shadekit_core PRIVATE chromium.cpp cdp.cpp browser_jobs.cpp ${CMAKE_CURRENT_BINARY_DIR}/runner_js.cpp)
