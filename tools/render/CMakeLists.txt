target_sources(shadekit_core PRIVATE mesh.cpp shading_state.cpp draw.cpp)
target_link_libraries(shadekit_core PUBLIC glm::glm)
