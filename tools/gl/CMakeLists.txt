# shadekit_gl: headless GL contexts (OSMesa / EGL, both dlopen'ed at run time: no GL library
# is linked), FBO/texture helpers, program building, a full-screen quad.
add_library(shadekit_gl STATIC
  dynlib.cpp
  functions.cpp
  context.cpp
  osmesa_context.cpp
  egl_api.cpp
  egl_context.cpp
  framebuffer.cpp
  texture.cpp
  program.cpp
  quad.cpp)
target_include_directories(shadekit_gl PUBLIC ${PROJECT_SOURCE_DIR}/tools)
target_link_libraries(shadekit_gl PUBLIC fmt::fmt PRIVATE ${CMAKE_DL_LIBS})
