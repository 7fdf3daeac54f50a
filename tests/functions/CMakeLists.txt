# Each function test file is one ctest test, run through `shadekit test`. The sanitized tree
# checks the host code (inputs, references, E, verdicts), which is the same at any count: its
# random sweeps are capped at 5000 cases (the RelWithDebInfo tree runs them whole).
file(GLOB function_tests ${CMAKE_CURRENT_SOURCE_DIR}/*.toml)
set(function_test_cap)
if(SHADEKIT_SANITIZE)
  set(function_test_cap --max-cases 5000)
endif()
foreach(f ${function_tests})
  get_filename_component(stem ${f} NAME_WE)
  add_test(NAME functions/${stem}
           COMMAND $<TARGET_FILE:shadekit> test ${function_test_cap} -I ${PROJECT_SOURCE_DIR}/glsl
                   --failures-dir ${CMAKE_CURRENT_BINARY_DIR}/failures ${f})
  set_tests_properties(functions/${stem} PROPERTIES ENVIRONMENT "${SHADEKIT_TEST_ENV}"
                       WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} TIMEOUT 600)
endforeach()
