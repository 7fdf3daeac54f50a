# The browser backend (docs/browser-backend.md): `shadekit test --backend browser` runs the
# function tests in headless Chromium's WebGL (ANGLE on SwiftShader), WebGL 1 for 100es and
# WebGL 2 for 300es, one ctest test per test file; the protocol tests need no Chromium (a fake
# browser misbehaves on purpose); the others skip (77) without one unless
# SHADEKIT_REQUIRE_BROWSER=1. The sanitized tree checks the host side (protocol client,
# base64, process handling) with the protocol and spin tests; the function files run in the
# plain tree only (their host side is the GL backends', which the sanitized tree's
# tests/functions already runs; CI time: the browser files take ~110 s on 2 cores).
set(browser_function_tests)
if(NOT SHADEKIT_SANITIZE)
  file(GLOB browser_function_tests ${PROJECT_SOURCE_DIR}/tests/functions/*.toml)
endif()
set(with_chromium ${CMAKE_CURRENT_SOURCE_DIR}/with_chromium.sh)
foreach(f ${browser_function_tests})
  get_filename_component(stem ${f} NAME_WE)
  add_test(NAME browser_backend/functions/${stem}
           COMMAND ${with_chromium} $<TARGET_FILE:shadekit> test --backend browser --target 100es --target 300es
                   -I ${PROJECT_SOURCE_DIR}/glsl
                   --failures-dir ${CMAKE_CURRENT_BINARY_DIR}/failures ${f})
  set_tests_properties(browser_backend/functions/${stem} PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS browser)
endforeach()
add_test(NAME browser_backend/protocol COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/protocol_test.sh $<TARGET_FILE:shadekit>)
set_tests_properties(browser_backend/protocol PROPERTIES TIMEOUT 180 LABELS browser)
add_test(NAME browser_backend/real_chromium
         COMMAND ${with_chromium} ${CMAKE_CURRENT_SOURCE_DIR}/real_chromium_test.sh $<TARGET_FILE:shadekit>)
set_tests_properties(browser_backend/real_chromium PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180 LABELS browser)
