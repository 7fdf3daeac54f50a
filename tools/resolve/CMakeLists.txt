target_sources(shadekit_core PRIVATE macros.cpp resolver.cpp)
