shadekit_gtest(scene_tests SOURCES scene_parse_test.cpp scene_build_test.cpp LIBS shadekit_core)
add_dependencies(scene_tests shadekit)  # sceneCost runs the CLI under valgrind
