target_sources(shadekit_core PRIVATE manifest.cpp)
target_link_libraries(shadekit_core PUBLIC tomlplusplus::tomlplusplus)
