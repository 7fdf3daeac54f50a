# piglit_tests: the .shader_test runner (tools/piglit), with a fixed set of Debian's piglit
# files against piglit's recorded verdicts; piglit_run: its command-line driver, used by the
# opt-in conformance run over the whole glsl-1.10/1.20/1.30 subset (target piglit-conformance).
shadekit_gtest(piglit_tests
  SOURCES parser_test.cpp runner_test.cpp isolation_test.cpp fixed_set_test.cpp
  LIBS shadekit_core)
target_compile_definitions(piglit_tests PRIVATE
  PIGLIT_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/fixtures")

add_executable(piglit_run piglit_run.cpp)
target_link_libraries(piglit_run PRIVATE shadekit_core)

# Opt-in: every glsl-1.10/1.20/1.30 execution file of Debian's piglit through piglit's
# shader_runner (verdicts cached in the build folder) and through piglit_run; prints the
# table by directory, the skip reasons, every disagreement and both runners' time per file.
add_custom_target(piglit-conformance
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/conformance.py --build ${CMAKE_BINARY_DIR}
  DEPENDS piglit_run
  USES_TERMINAL
  COMMENT "piglit conformance over the whole glsl-1.10/1.20/1.30 execution subset")
