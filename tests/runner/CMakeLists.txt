# The test runner's own tests: planted wrong functions must fail, correct ones pass.
set(SK $<TARGET_FILE:shadekit>)
set(PLANTED -I ${CMAKE_CURRENT_SOURCE_DIR}/glsl --failures-dir ${CMAKE_CURRENT_BINARY_DIR}/failures)
add_test(NAME runner/exact_passes
         COMMAND ${SK} test ${PLANTED} ${CMAKE_CURRENT_SOURCE_DIR}/exact_expected.toml)
add_test(NAME runner/one_ulp_off_fails
         COMMAND ${SK} test ${PLANTED} ${CMAKE_CURRENT_SOURCE_DIR}/one_ulp.toml)
set_tests_properties(runner/one_ulp_off_fails PROPERTIES WILL_FAIL TRUE)
add_test(NAME runner/one_nan_in_a_million_fails
         COMMAND ${SK} test ${PLANTED} ${CMAKE_CURRENT_SOURCE_DIR}/one_nan.toml)
set_tests_properties(runner/one_nan_in_a_million_fails PROPERTIES WILL_FAIL TRUE)
add_test(NAME runner/readback_exact
         COMMAND ${SK} test ${PLANTED} ${CMAKE_CURRENT_SOURCE_DIR}/readback.toml)
set_tests_properties(runner/exact_passes runner/one_ulp_off_fails runner/one_nan_in_a_million_fails
                     runner/readback_exact PROPERTIES ENVIRONMENT "${SHADEKIT_TEST_ENV}")
# The failing runs must say why: the count of failing cases and the replay file.
add_test(NAME runner/failure_report
         COMMAND sh -c "\"$1\" test -I \"$2\" --failures-dir \"$3\" \"$4\" > \"$3/report.txt\"; grep -q '1 of 1000000 cases out of tolerance' \"$3/report.txt\" && grep -q 'nan 1' \"$3/report.txt\" && test -s \"$3/one_nan.one_nan_in_a_million.450.failed.csv\" && tail -n 1 \"$3/report.txt\" | grep -qx '0 passed, 1 failed, 0 skipped'"
                 sh ${SK} ${CMAKE_CURRENT_SOURCE_DIR}/glsl ${CMAKE_CURRENT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/one_nan.toml)
set_tests_properties(runner/failure_report PROPERTIES ENVIRONMENT "${SHADEKIT_TEST_ENV}")
