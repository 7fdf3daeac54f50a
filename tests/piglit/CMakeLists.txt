# piglit_tests: the .shader_test runner (tools/piglit); piglit_run: its command-line driver,
# used by the opt-in conformance.sh (not part of ctest).
shadekit_gtest(piglit_tests
  SOURCES parser_test.cpp runner_test.cpp isolation_test.cpp
  LIBS shadekit_core)
target_compile_definitions(piglit_tests PRIVATE
  PIGLIT_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/fixtures")

add_executable(piglit_run piglit_run.cpp)
target_link_libraries(piglit_run PRIVATE shadekit_core)
