# shadekit bench models: the SVG writer, the peer adapters, timing and uber vs specialized.
shadekit_gtest(shadekit_bench_tests SOURCES bench_test.cpp LIBS shadekit_core)
# The guard ledger's own logic (tests/bench/guards/ledger.py): the ablations and the test files
# it writes for them; no GPU.
add_test(NAME bench/guard_ledger COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/guards/ledger_test.py)
