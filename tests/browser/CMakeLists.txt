# Browser tests: every GLSL ES program of a build, compiled and linked in headless Chromium
# (100es in WebGL 1, 300es in WebGL 2). See README.md.
add_executable(webgl_check webgl_check.cpp)
target_link_libraries(webgl_check PRIVATE nlohmann_json::nlohmann_json)

# shadekit_browser_test(NAME [BUILD_OPTION...]): builds the bundled package with
# `shadekit build --manifest manifest.toml --out <fresh temporary folder> BUILD_OPTION...`
# and checks that folder. Skips (77) when Chromium is missing, unless SHADEKIT_REQUIRE_BROWSER=1.
function(shadekit_browser_test name)
  add_test(NAME ${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_webgl_check.sh
                   --checker $<TARGET_FILE:webgl_check> --shadekit $<TARGET_FILE:shadekit>
                   --manifest ${PROJECT_SOURCE_DIR}/manifest.toml ${ARGN})
  set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 PROCESSORS 2
                                          LABELS browser)
endfunction()

shadekit_browser_test(browser_webgl_es)
shadekit_browser_test(browser_webgl_es_strip --strip)
