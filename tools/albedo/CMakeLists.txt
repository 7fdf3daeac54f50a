# shadekit_albedo: `shadekit albedo`, the directional albedo of a module function on the GPU
# (docs/albedo.md): the quadrature, the generated shader, the double-reference check, the
# CSV and SVG outputs.
add_library(shadekit_albedo STATIC quadrature.cpp shader.cpp albedo.cpp reference.cpp report.cpp)
target_link_libraries(shadekit_albedo PUBLIC shadekit_core shadekit_reference)
