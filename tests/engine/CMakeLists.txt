# Engine outputs: uniform blocks, reflection, C++ headers, Vulkan SPIR-V (docs/engine-outputs.md).
#
# The bundled package is built once at build time with every engine output on, into
# engine-out/; the test binary includes its headers, so a header that does not compile, or
# whose static_asserts fail, fails the build of the tests.
set(engine_out ${CMAKE_CURRENT_BINARY_DIR}/engine-out)
set(engine_programs lambert uber uber-oren-nayar-cook-torrance gouraud toon)
set(engine_headers)
foreach(p ${engine_programs})
  list(APPEND engine_headers ${engine_out}/include/${p}.h)
endforeach()
file(GLOB_RECURSE engine_glsl CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/glsl/*.glsl ${PROJECT_SOURCE_DIR}/glsl/*.vert
     ${PROJECT_SOURCE_DIR}/glsl/*.frag)
set(engine_flags --uniform-blocks --reflect --header --vulkan --spirv --depfile)
add_custom_command(
  OUTPUT ${engine_headers}
  COMMAND ${CMAKE_COMMAND} -E env MESA_SHADER_CACHE_DIR=${CMAKE_BINARY_DIR}/mesa-cache ASAN_OPTIONS=detect_leaks=0
          $<TARGET_FILE:shadekit> build --manifest ${PROJECT_SOURCE_DIR}/manifest.toml --out ${engine_out}
          ${engine_flags} > ${CMAKE_CURRENT_BINARY_DIR}/engine-out.log
  DEPENDS shadekit ${PROJECT_SOURCE_DIR}/manifest.toml ${engine_glsl}
  COMMENT "shadekit build: the bundled package with every engine output"
  VERBATIM)
add_custom_target(engine_outputs DEPENDS ${engine_headers})

shadekit_gtest(engine_tests SOURCES offsets_test.cpp render_test.cpp outputs_test.cpp literal_test.cpp LIBS shadekit_core)
add_dependencies(engine_tests engine_outputs)
target_include_directories(engine_tests PRIVATE ${engine_out}/include)
target_compile_definitions(engine_tests PRIVATE SHADEKIT_ENGINE_OUT="${engine_out}"
                                                SHADEKIT_CLI="$<TARGET_FILE:shadekit>")

set(engine_checks ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME engine_headers_compile COMMAND ${engine_checks}/compile_headers.sh ${engine_out}/include g++ clang++)
add_test(NAME engine_reflection_schema
         COMMAND /usr/bin/python3 ${engine_checks}/check_schema.py ${PROJECT_SOURCE_DIR}/docs/reflection.schema.json
                 ${engine_out})
add_test(NAME engine_spirv_val COMMAND ${engine_checks}/spirv_val.sh ${engine_out})
# The same checks on a stripped build, made at test time.
add_test(NAME engine_stripped_outputs
         COMMAND ${engine_checks}/stripped_outputs.sh $<TARGET_FILE:shadekit> ${PROJECT_SOURCE_DIR}
                 ${PROJECT_SOURCE_DIR}/docs/reflection.schema.json)
set_tests_properties(engine_stripped_outputs PROPERTIES TIMEOUT 600 PROCESSORS 2)

# shadekit build --list-outputs against the build itself (glslang only, at test time).
shadekit_gtest(list_outputs_tests SOURCES list_outputs_test.cpp LIBS fmt::fmt)
add_dependencies(list_outputs_tests shadekit)
