# A scratch engine that uses only the installed shadekit package (tests/cmake_package).
cmake_minimum_required(VERSION 3.25)
project(shadekit_consumer LANGUAGES CXX)

find_package(shadekit 0.1 CONFIG REQUIRED)

# The test passes its own copy of the package; the installed one is the default.
set(CONSUMER_MANIFEST "${SHADEKIT_MANIFEST}" CACHE FILEPATH "The shadekit manifest to build")

add_executable(consumer main.cpp)
target_compile_features(consumer PRIVATE cxx_std_17)
# Glslang only, three targets, one thread a command: what the test asserts is the build's
# dependency graph.
shadekit_add_shaders(consumer MANIFEST "${CONSUMER_MANIFEST}" TARGETS 120 450 300es HEADER NO_MESA JOBS 1
                     OUTPUTS_VAR consumer_outputs)
list(JOIN consumer_outputs "\n" text)
file(WRITE "${CMAKE_BINARY_DIR}/outputs.txt" "${text}\n")

# The run-time API library, in installations that have it.
if(shadekit_HAS_API)
  add_executable(api_consumer api.cpp)
  target_link_libraries(api_consumer PRIVATE shadekit::shadekit)
endif()

# One program on one target validated by Mesa too (Mesa's messages carry the column), built
# only when asked for: cmake --build . --target consumer_mesa.
add_custom_target(consumer_mesa)
shadekit_add_shaders(consumer_mesa MANIFEST "${CONSUMER_MANIFEST}" PROGRAMS toon TARGETS 450
                     OUTPUTS_VAR mesa_outputs)
list(JOIN mesa_outputs "\n" text)
file(WRITE "${CMAKE_BINARY_DIR}/outputs-mesa.txt" "${text}\n")
