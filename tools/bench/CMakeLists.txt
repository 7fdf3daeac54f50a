target_sources(shadekit_core PRIVATE toolchain_bench.cpp runner_bench.cpp)
