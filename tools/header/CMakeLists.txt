target_sources(shadekit_core PRIVATE cpp_header.cpp cpp_literals.cpp cpp_structs.cpp)
