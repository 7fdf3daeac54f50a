# Each function test file is one ctest test, run through `shadekit test`.
file(GLOB function_tests ${CMAKE_CURRENT_SOURCE_DIR}/*.toml)
foreach(f ${function_tests})
  get_filename_component(stem ${f} NAME_WE)
  add_test(NAME functions/${stem}
           COMMAND $<TARGET_FILE:shadekit> test -I ${PROJECT_SOURCE_DIR}/glsl
                   --failures-dir ${CMAKE_CURRENT_BINARY_DIR}/failures ${f})
  set_tests_properties(functions/${stem} PROPERTIES ENVIRONMENT "${SHADEKIT_TEST_ENV}"
                       WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} TIMEOUT 600)
endforeach()
