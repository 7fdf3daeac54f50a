target_sources(shadekit_core PRIVATE signature.cpp gpu_batch.cpp function_eval.cpp csv_io.cpp)
