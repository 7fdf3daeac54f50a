# Interrupted, concurrent and failing writes of `shadekit build`, on the real binary and the
# bundled package (docs/engine-outputs.md, "Writing the output folder"). Each test is one
# ctest test of a few seconds; the mount cases skip, with the reason, where the machine
# gives no mount namespace.
shadekit_gtest(robustness_tests SOURCES interrupt_test.cpp concurrent_test.cpp failing_writes_test.cpp)
add_dependencies(robustness_tests shadekit)
