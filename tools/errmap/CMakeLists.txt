# shadekit_errmap: `shadekit errmap`, maps of the input-rounding-aware error E of a module
# function over (theta_h, theta_d) (docs/errmap.md): the grid, the colour scales, the
# evaluation (GPU through run/function_eval, reference and S through run/reference_eval) and
# the CSV, PNG and SVG outputs.
add_library(shadekit_errmap STATIC grid.cpp colour.cpp errmap.cpp report.cpp svg.cpp)
target_link_libraries(shadekit_errmap PUBLIC shadekit_core shadekit_reference)
