target_sources(shadekit_core PRIVATE prelude.cpp variant.cpp)
