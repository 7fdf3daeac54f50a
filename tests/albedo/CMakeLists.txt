# shadekit albedo (docs/albedo.md): the white-furnace test on the GPU backend (llvmpipe), the
# CLI's input errors and output determinism, and the quadrature in double.
add_test(NAME albedo/furnace
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/furnace_test.sh $<TARGET_FILE:shadekit> ${CMAKE_CURRENT_BINARY_DIR}/furnace)
add_test(NAME albedo/cli
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:shadekit> ${CMAKE_CURRENT_BINARY_DIR}/cli)
# No GL context: the furnace test is skipped (shadekit albedo says so and exits 2).
set_tests_properties(albedo/furnace albedo/cli PROPERTIES ENVIRONMENT "${SHADEKIT_TEST_ENV}"
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} TIMEOUT 300)
set_tests_properties(albedo/furnace PROPERTIES SKIP_REGULAR_EXPRESSION "no GL context")
shadekit_gtest(albedo_tests SOURCES quadrature_test.cpp LIBS shadekit_albedo)
