cmake_minimum_required(VERSION 3.25)
project(shadekit VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SHADEKIT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SHADEKIT_TESTS "Build the test suite" ON)

add_compile_options(-Wall -Wextra)
if(SHADEKIT_SANITIZE)
  # vptr checks need RTTI of every class they see, and Debian's glslang is built without it.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
endif()

# The libFuzzer targets of every parser (docs/fuzzing.md): with clang, a tree of its own that
# builds tests/fuzz and the few tool sources it needs, and nothing else.
option(SHADEKIT_FUZZ "Build only the libFuzzer targets (clang; docs/fuzzing.md)" OFF)
if(SHADEKIT_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()

# glslang 12's config needs Threads found first.
find_package(Threads REQUIRED)
find_package(glslang 12 CONFIG REQUIRED)
# SPIRV-Tools' validator checks the Vulkan SPIR-V in process (spirv-tools package).
find_package(SPIRV-Tools CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
# Only libOSMesa and libEGL are linked: every GL entry point is loaded through the
# context's GetProcAddress (tools/gl/functions.*), so libOpenGL never shadows OSMesa.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
find_package(glm REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_subdirectory(tools)
# cmake --install, the CMake package (find_package(shadekit)) and cpack -G DEB: docs/cmake.md.
include(cmake/shadekitInstall.cmake)
if(SHADEKIT_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
