target_sources(shadekit_core PRIVATE package_build.cpp parallel_build.cpp process_build.cpp build_wire.cpp worker_processes.cpp program_outputs.cpp write_outputs.cpp)
