# The web viewer page (shadekit build --web, docs/web-viewer.md) in headless Chromium: pixels
# against shadekit render for every model in WebGL 1 and 2, and a planted error's location.
# Driven by tests/browser/run_webgl_check.sh; skipped (77) without Chromium unless
# SHADEKIT_REQUIRE_BROWSER=1. See docs/web-viewer.md, "Tests".
add_executable(viewer_check viewer_check.cpp)
target_link_libraries(viewer_check PRIVATE shadekit_core nlohmann_json::nlohmann_json)  # sk::read_png

foreach(kind pixels plant ui)
  set(extra "")
  if(NOT kind STREQUAL "pixels")
    set(extra --${kind})
  endif()
  add_test(NAME web_viewer_${kind}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_viewer_test.sh --checker $<TARGET_FILE:viewer_check>
                   --shadekit $<TARGET_FILE:shadekit> --manifest ${PROJECT_SOURCE_DIR}/manifest.toml
                   --driver ${PROJECT_SOURCE_DIR}/tests/browser/run_webgl_check.sh ${extra})
  set_tests_properties(web_viewer_${kind} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 PROCESSORS 2
                                                     LABELS browser)
endforeach()

# The page's build alone (no browser): deterministic, nothing remote, errors and no half output.
add_test(NAME web_viewer_build
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/web_build_test.sh $<TARGET_FILE:shadekit> ${PROJECT_SOURCE_DIR})
set_tests_properties(web_viewer_build PROPERTIES TIMEOUT 300 PROCESSORS 2)
