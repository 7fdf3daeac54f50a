target_sources(shadekit_core PRIVATE package_build.cpp parallel_build.cpp program_outputs.cpp write_outputs.cpp)
