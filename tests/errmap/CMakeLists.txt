# shadekit errmap (docs/errmap.md): the slice parametrization and colour scales in double
# (gtest), and the CLI on the GPU backend (llvmpipe): E in the CSV against the values it came
# from, determinism, bad input. Small grids: a few seconds in all.
shadekit_gtest(errmap_tests SOURCES grid_test.cpp LIBS shadekit_errmap)
add_test(NAME errmap/cli
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:shadekit> ${CMAKE_CURRENT_BINARY_DIR}/cli)
set_tests_properties(errmap/cli PROPERTIES ENVIRONMENT "${SHADEKIT_TEST_ENV}"
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} TIMEOUT 120)
