target_sources(shadekit_core PRIVATE signature.cpp gpu_batch.cpp function_eval.cpp csv_io.cpp test_file.cpp inputs.cpp function_test.cpp compare.cpp reference_eval.cpp metamorphic.cpp)
target_link_libraries(shadekit_core PUBLIC shadekit_reference)
