# The libFuzzer binaries (docs/fuzzing.md), included from CMakeLists.txt in the fuzz tree:
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DSHADEKIT_FUZZ=ON
# Only the tool sources the parsers need are compiled, once, into skfuzz_tools (instrumented
# for coverage, AddressSanitizer and UndefinedBehaviorSanitizer); each target links its
# harness with it. Unused functions are dropped at link time (--gc-sections), so a parser's
# file may keep code that needs glslang or GL without those being built or linked.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SHADEKIT_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
if(SHADEKIT_SANITIZE)
  message(FATAL_ERROR "SHADEKIT_FUZZ sets its own sanitizers: leave SHADEKIT_SANITIZE off")
endif()

find_package(Threads REQUIRED)
find_package(fmt REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(glm REQUIRED)
find_package(tinyobjloader REQUIRED)

set(tools ${PROJECT_SOURCE_DIR}/tools)
# The .shader_test parser: every tools/piglit source but those that run a file on GL.
file(GLOB piglit_parser CONFIGURE_DEPENDS ${tools}/piglit/*.cpp)
list(FILTER piglit_parser EXCLUDE REGEX "/(executor|session|isolation|gl_state|probes)\\.cpp$")
set(SKFUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=all)
add_library(skfuzz_tools STATIC
  ${tools}/common/diagnostic.cpp ${tools}/common/source_file.cpp ${tools}/common/target.cpp
  ${tools}/common/toml_input.cpp ${tools}/common/line_map.cpp
  ${tools}/resolve/resolver.cpp ${tools}/resolve/macros.cpp
  ${tools}/manifest/manifest.cpp
  ${tools}/scene/scene.cpp ${tools}/scene/plan.cpp
  ${tools}/run/test_file.cpp ${tools}/run/inputs.cpp ${tools}/run/metamorphic.cpp
  ${tools}/run/signature.cpp ${tools}/run/csv_io.cpp
  ${tools}/render/render_config.cpp ${tools}/render/obj_loader.cpp
  ${piglit_parser}
  ${tools}/validate/compiler_log.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_support.cpp)
target_include_directories(skfuzz_tools PUBLIC ${tools} ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(skfuzz_tools PUBLIC ${SKFUZZ_SANITIZERS} -fno-omit-frame-pointer
                       -ffunction-sections -fdata-sections
                       PRIVATE -fsanitize=fuzzer-no-link)
# signature.cpp's glslang code is never called here (the harnesses make their signatures),
# but UBSan's vptr check would keep references to glslang's type information alive.
set_source_files_properties(${tools}/run/signature.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
target_link_libraries(skfuzz_tools PUBLIC fmt::fmt tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json
                      glm::glm tinyobjloader::tinyobjloader Threads::Threads)

foreach(t ${SKFUZZ_TARGETS})
  add_executable(fuzz_${t} ${CMAKE_CURRENT_SOURCE_DIR}/targets/fuzz_${t}.cpp)
  target_compile_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer ${SKFUZZ_SANITIZERS} -Wl,--gc-sections -Wl,-z,start-stop-gc -Wl,--as-needed)
  target_link_libraries(fuzz_${t} PRIVATE skfuzz_tools)
endforeach()
