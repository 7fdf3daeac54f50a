target_sources(shadekit_core PRIVATE toolchain_bench.cpp runner_bench.cpp timing_child.cpp model_bench.cpp
               peers.cpp peer_references.cpp uber_bench.cpp svg_plot.cpp bench_report.cpp callgrind_bench.cpp
               bench_error.cpp naive_twins.cpp svg_panels.cpp)
