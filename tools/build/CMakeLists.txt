target_sources(shadekit_core PRIVATE package_build.cpp)
