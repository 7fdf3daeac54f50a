# Double-precision reference implementations of every shading model: the oracle the GLSL
# modules are tested against (docs/shading-models.md is the normative spec).
add_library(shadekit_reference STATIC
  common.cpp
  fresnel.cpp
  lambert_phong.cpp
  toon.cpp
  oren_nayar.cpp
  ashikhmin_shirley.cpp
  ward.cpp
  cook_torrance.cpp
  energy.cpp
  registry.cpp)
target_include_directories(shadekit_reference PUBLIC ${PROJECT_SOURCE_DIR}/tools)
target_link_libraries(shadekit_reference PUBLIC glm::glm)
