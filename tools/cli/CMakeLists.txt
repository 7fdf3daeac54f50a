add_executable(shadekit main.cpp args.cpp diagnostics_out.cpp stage_input.cpp cmd_build.cpp
                        cmd_preprocess.cpp cmd_validate.cpp cmd_bench.cpp cmd_eval.cpp cmd_test.cpp cmd_lint.cpp cmd_render.cpp test_report.cpp piglit_outcomes.cpp)
target_link_libraries(shadekit PRIVATE shadekit_core CLI11::CLI11)
target_sources(shadekit PRIVATE cmd_albedo.cpp)
target_link_libraries(shadekit PRIVATE shadekit_albedo)
target_sources(shadekit PRIVATE cmd_errmap.cpp)
target_link_libraries(shadekit PRIVATE shadekit_errmap)
