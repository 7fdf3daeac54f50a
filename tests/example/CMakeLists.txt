# The example engine (examples/engine), built against this tree installed into a prefix, and
# compared with `shadekit render` (tests/example/example_test.sh). Like the package tests it
# needs the whole tree built, and runs in the RelWithDebInfo tree only.
add_executable(png_compare png_compare.cpp)
target_include_directories(png_compare SYSTEM PRIVATE /usr/include)
if(SHADEKIT_SANITIZE)
  add_test(NAME example_engine COMMAND sh -c "echo 'skipped: the example engine is built in the RelWithDebInfo tree (SHADEKIT_SANITIZE is on here)'; exit 77")
  set_tests_properties(example_engine PROPERTIES SKIP_RETURN_CODE 77)
  return()
endif()
add_test(NAME example_engine
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/example_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR} $<TARGET_FILE:png_compare>)
set_tests_properties(example_engine PROPERTIES TIMEOUT 400)
