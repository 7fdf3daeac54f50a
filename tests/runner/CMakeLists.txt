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
# The watchdog: a shader that never terminates is killed after --timeout and named; the next
# test of the file runs in a fresh child and passes.
add_test(NAME runner/watchdog_kills_a_hung_shader
         COMMAND sh -c "\"$1\" test -I \"$2\" --timeout 3 --failures-dir \"$3\" \"$4\" > \"$3/hang.txt\"; grep -q 'no result after 3 s' \"$3/hang.txt\" && grep -q 'PASS .*runs after the hang' \"$3/hang.txt\" && tail -n 1 \"$3/hang.txt\" | grep -qx '1 passed, 1 failed, 0 skipped'"
                 sh ${SK} ${CMAKE_CURRENT_SOURCE_DIR}/glsl ${CMAKE_CURRENT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/hang.toml)
# shadekit eval: one row per input row, 9 significant digits; CSV errors name the line.
add_test(NAME runner/eval_csv
         COMMAND sh -c "\"$1\" eval -I \"$2\" --module planted.glsl --function exact_scale --inputs \"$3/eval_in.csv\" > \"$4/eval_out.csv\" && printf 'result\\n1.5\\n-3.75\\n5.00000008e+29\\n' | cmp - \"$4/eval_out.csv\""
                 sh ${SK} ${CMAKE_CURRENT_SOURCE_DIR}/glsl ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME runner/eval_bad_header
         COMMAND sh -c "\"$1\" eval -I \"$2\" --module planted.glsl --function exact_scale --inputs \"$3/eval_bad_header.csv\" 2> \"$4/bad_header.txt\"; test $? -eq 2 && grep -q 'eval_bad_header.csv:1: error: column .y. is not a parameter' \"$4/bad_header.txt\""
                 sh ${SK} ${CMAKE_CURRENT_SOURCE_DIR}/glsl ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME runner/eval_bad_number
         COMMAND sh -c "\"$1\" eval -I \"$2\" --module planted.glsl --function exact_scale --inputs \"$3/eval_bad_number.csv\" 2> \"$4/bad_number.txt\"; test $? -eq 2 && grep -q 'eval_bad_number.csv:3: error: .abc. is not a number' \"$4/bad_number.txt\""
                 sh ${SK} ${CMAKE_CURRENT_SOURCE_DIR}/glsl ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(runner/watchdog_kills_a_hung_shader runner/eval_csv runner/eval_bad_header
                     runner/eval_bad_number PROPERTIES ENVIRONMENT "${SHADEKIT_TEST_ENV}")
# E (docs/function-tests.md): S from the double reference, its floor, E's special values.
shadekit_gtest(runner_tests SOURCES sensitivity_test.cpp metamorphic_test.cpp compile_log_test.cpp LIBS shadekit_core)
# E alone passes an exact function whose relative error reaches 1e-3 at grazing angles, and
# the same for a variant against a glsl oracle in the registry; E catches a 1e-5 defect; E
# without a double reference is an error that says so; the report is the same on every run.
add_test(NAME runner/e_alone_passes
         COMMAND sh -c "\"$1\" test -I \"$2\" --failures-dir \"$3\" \"$4\" > \"$3/e_alone.txt\" && grep -q 'E max' \"$3/e_alone.txt\" && ! grep -q 'E n/a' \"$3/e_alone.txt\" && \"$1\" test -I \"$2\" --failures-dir \"$3\" \"$4\" | cmp - \"$3/e_alone.txt\""
                 sh ${SK} ${CMAKE_CURRENT_SOURCE_DIR}/glsl ${CMAKE_CURRENT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/e_alone_passes.toml)
add_test(NAME runner/e_catches_a_defect
         COMMAND sh -c "\"$1\" test -I \"$2\" --failures-dir \"$3\" \"$4\" > \"$3/e_defect.txt\"; grep -q 'cases out of tolerance' \"$3/e_defect.txt\" && grep -q 'worst E: ' \"$3/e_defect.txt\" && tail -n 1 \"$3/e_defect.txt\" | grep -qx '0 passed, 1 failed, 0 skipped'"
                 sh ${SK} ${CMAKE_CURRENT_SOURCE_DIR}/glsl ${CMAKE_CURRENT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/e_catches_defect.toml)
add_test(NAME runner/e_needs_a_reference
         COMMAND sh -c "\"$1\" test -I \"$2\" --failures-dir \"$3\" \"$4\" > \"$3/e_noref.txt\"; grep -q 'tolerance E needs a double reference' \"$3/e_noref.txt\" && grep -q 'FAIL' \"$3/e_noref.txt\""
                 sh ${SK} ${CMAKE_CURRENT_SOURCE_DIR}/glsl ${CMAKE_CURRENT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/e_needs_reference.toml)
set_tests_properties(runner/e_alone_passes runner/e_catches_a_defect runner/e_needs_a_reference
                     PROPERTIES ENVIRONMENT "${SHADEKIT_TEST_ENV}")
# Metamorphic properties (docs/function-tests.md): each planted defect of glsl/meta_broken_*.glsl
# fails (exit status 1) on its property, which the report names with a count of values over
# the bound (the signed azimuth of meta_broken_chiral.glsl is invariant under rotation about N:
# only mirror may catch it); the same tests on the planted models without a defect
# (meta_ok.toml) pass, every property with 0 values over the bound.
# (One sh argument, split by the shell: the paths have no spaces.)
set(META "-I ${CMAKE_CURRENT_SOURCE_DIR}/glsl -I ${PROJECT_SOURCE_DIR}/glsl --failures-dir ${CMAKE_CURRENT_BINARY_DIR}/failures")
foreach(pair "azimuth:rotation_about_n" "chiral:mirror" "frame:mirror_tangent" "falloff:swap" "ward:swap_brdf"
             "phong:normalization")
  string(REPLACE ":" ";" pair ${pair})
  list(GET pair 0 defect)
  list(GET pair 1 prop)
  add_test(NAME runner/meta_${prop}_catches_${defect}
           COMMAND sh -c "\"$1\" test $2 \"$3\" > \"$4/meta_${defect}.txt\"; test $? -eq 1 && grep -Eq '^    ${prop}: [1-9][0-9]* value\\(s\\) over the bound' \"$4/meta_${defect}.txt\" && grep -q '^    ${prop} worst: x ' \"$4/meta_${defect}.txt\" && tail -n 1 \"$4/meta_${defect}.txt\" | grep -qx '0 passed, 1 failed, 0 skipped' && { test ${defect} != chiral || grep -q '^    rotation_about_n: 0 value(s) over the bound' \"$4/meta_${defect}.txt\"; }"
                   sh ${SK} "${META}" ${CMAKE_CURRENT_SOURCE_DIR}/meta_${defect}.toml ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(runner/meta_${prop}_catches_${defect} PROPERTIES ENVIRONMENT "${SHADEKIT_TEST_ENV}")
endforeach()
add_test(NAME runner/meta_correct_passes
         COMMAND sh -c "\"$1\" test $2 \"$3\" > \"$4/meta_ok.txt\" && for p in rotation_about_n mirror mirror_tangent swap swap_brdf normalization; do grep -q \"^    $p: 0 value(s) over the bound\" \"$4/meta_ok.txt\" || exit 1; done && tail -n 1 \"$4/meta_ok.txt\" | grep -qx '5 passed, 0 failed, 0 skipped'"
                 sh ${SK} "${META}" ${CMAKE_CURRENT_SOURCE_DIR}/meta_ok.toml ${CMAKE_CURRENT_BINARY_DIR})
# An unknown property is an input error (exit status 2) naming the file, line and column.
add_test(NAME runner/meta_unknown_property
         COMMAND sh -c "\"$1\" test $2 \"$3\" 2> \"$4/meta_unknown.txt\"; test $? -eq 2 && grep -q 'meta_unknown_property.toml:11:15: error: unknown property .rotation. (known: .*rotation_about_n' \"$4/meta_unknown.txt\""
                 sh ${SK} "${META}" ${CMAKE_CURRENT_SOURCE_DIR}/meta_unknown_property.toml ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(runner/meta_correct_passes runner/meta_unknown_property
                     PROPERTIES ENVIRONMENT "${SHADEKIT_TEST_ENV}")
