shadekit_gtest(render_tests SOURCES render_image_test.cpp render_obj_test.cpp render_cli_test.cpp
               LIBS shadekit_core)
# The CLI tests run the shadekit binary itself (exit codes, messages, files).
add_dependencies(render_tests shadekit)
target_compile_definitions(render_tests PRIVATE SHADEKIT_CLI="$<TARGET_FILE:shadekit>")
