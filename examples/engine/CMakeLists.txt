# A small engine that draws shadekit programs: it uses only an installed shadekit
# (find_package), never shadekit's build tree. See examples/engine/README.md.
#
#   cmake -S examples/engine -B build-engine -DCMAKE_PREFIX_PATH=<shadekit's prefix>
#   cmake --build build-engine
#   build-engine/engine --target 450 --diffuse oren_nayar --specular cook_torrance -o sphere.png
cmake_minimum_required(VERSION 3.25)
project(shadekit_engine_example LANGUAGES CXX)

find_package(shadekit 0.1 CONFIG REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(glm CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
# A window where a display exists: GLFW from Debian (libglfw3-dev), optional.
find_package(glfw3 3.3 CONFIG QUIET)
find_path(STB_INCLUDE_DIR stb/stb_image_write.h REQUIRED)

# The manifest whose programs the engine draws: the installed bundled package by default.
set(ENGINE_MANIFEST "${SHADEKIT_MANIFEST}" CACHE FILEPATH "The shadekit manifest the engine builds")

add_executable(engine main.cpp options.cpp context.cpp sphere.cpp renderer.cpp image.cpp reload.cpp)
target_compile_features(engine PRIVATE cxx_std_17)
target_compile_options(engine PRIVATE -Wall -Wextra)
target_include_directories(engine SYSTEM PRIVATE "${STB_INCLUDE_DIR}")
target_link_libraries(engine PRIVATE shadekit::shadekit OpenGL::OpenGL OpenGL::EGL glm::glm CLI11::CLI11)
# The manifest's path, for --watch (hot reload through the run-time API).
target_compile_definitions(engine PRIVATE "ENGINE_MANIFEST=\"${ENGINE_MANIFEST}\"")
if(glfw3_FOUND)
  target_sources(engine PRIVATE window.cpp)
  target_link_libraries(engine PRIVATE glfw)
  target_compile_definitions(engine PRIVATE ENGINE_HAS_GLFW=1)
endif()

# The uber program (every model, chosen by uniforms) for GLSL 1.20 (fixed-function state
# through a compatibility context) and 4.50 (std140 blocks filled from the header's structs).
# HEADER puts build/shadekit/engine/include on the include path: #include "uber.h".
shadekit_add_shaders(engine MANIFEST "${ENGINE_MANIFEST}" PROGRAMS uber TARGETS 120 450 HEADER)
