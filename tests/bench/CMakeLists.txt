# shadekit bench models: the SVG writer, the peer adapters, timing and uber vs specialized.
shadekit_gtest(shadekit_bench_tests SOURCES bench_test.cpp LIBS shadekit_core)
