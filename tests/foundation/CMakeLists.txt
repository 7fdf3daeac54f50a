# foundation_tests: resolver, line mapping, generator, manifest, CLI and bad input.
shadekit_gtest(foundation_tests
  SOURCES resolver_test.cpp line_mapping_test.cpp generator_test.cpp manifest_test.cpp
          cli_test.cpp bad_input_test.cpp mesa_child_test.cpp parallel_build_test.cpp
          worker_processes_test.cpp
  LIBS shadekit_core)
target_compile_definitions(foundation_tests PRIVATE
  FOUNDATION_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/fixtures")
add_dependencies(foundation_tests shadekit)
