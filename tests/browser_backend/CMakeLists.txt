# The browser backend (docs/browser-backend.md): `shadekit test --backend browser` runs the
# function tests in headless Chromium's WebGL (ANGLE on SwiftShader), WebGL 1 for 100es and
# WebGL 2 for 300es, one ctest test per test file; the protocol tests need no Chromium (a fake
# browser misbehaves on purpose); the others skip (77) without one unless
# SHADEKIT_REQUIRE_BROWSER=1. The sanitized tree checks the host side (protocol client,
# base64, verdicts), the same for every file: one file there, its sweeps capped as
# tests/functions caps them (CI time: the plain tree's whole run is ~110 s on 2 cores).
file(GLOB browser_function_tests ${PROJECT_SOURCE_DIR}/tests/functions/*.toml)
set(browser_cap)
if(SHADEKIT_SANITIZE)
  set(browser_cap --max-cases 5000)
  set(browser_function_tests ${PROJECT_SOURCE_DIR}/tests/functions/cook_torrance.toml)
endif()
set(with_chromium ${CMAKE_CURRENT_SOURCE_DIR}/with_chromium.sh)
foreach(f ${browser_function_tests})
  get_filename_component(stem ${f} NAME_WE)
  add_test(NAME browser_backend/functions/${stem}
           COMMAND ${with_chromium} $<TARGET_FILE:shadekit> test --backend browser --target 100es --target 300es
                   ${browser_cap} -I ${PROJECT_SOURCE_DIR}/glsl
                   --failures-dir ${CMAKE_CURRENT_BINARY_DIR}/failures ${f})
  set_tests_properties(browser_backend/functions/${stem} PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS browser)
endforeach()
add_test(NAME browser_backend/protocol COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/protocol_test.sh $<TARGET_FILE:shadekit>)
set_tests_properties(browser_backend/protocol PROPERTIES TIMEOUT 180)
add_test(NAME browser_backend/spin
         COMMAND ${with_chromium} ${CMAKE_CURRENT_SOURCE_DIR}/spin_test.sh $<TARGET_FILE:shadekit>)
set_tests_properties(browser_backend/spin PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180 LABELS browser)
