# One folder per stage; data flows one way: manifest -> resolve -> generate -> validate.
# gl/ is the GL context layer shared by validate (Mesa), run/test, bench and render.

# The core library: every stage as one static library, so tests link what the CLI links.
add_library(shadekit_core STATIC)
target_include_directories(shadekit_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shadekit_core PUBLIC fmt::fmt Threads::Threads)

foreach(stage common manifest resolve generate validate strip reflect header build browser run piglit bench render lint scene api watch web)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()

foreach(part gl reference)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt AND NOT SHADEKIT_SKIP_${part})
    add_subdirectory(${part})
  endif()
endforeach()

# libshadekit.so (tools/api, tools/watch) links these static libraries: their code must be
# position-independent (Debian's glslang and SPIRV-Tools archives already are).
foreach(lib shadekit_core shadekit_gl shadekit_reference)
  if(TARGET ${lib})
    set_target_properties(${lib} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  endif()
endforeach()

add_subdirectory(albedo)  # shadekit albedo (docs/albedo.md)
add_subdirectory(errmap)  # shadekit errmap (docs/errmap.md)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()

# The CLI's `build --watch` and `bench watch` use the run-time API; the executable takes its
# objects directly, so it stays one self-contained binary (no libshadekit.so at run time).
if(TARGET shadekit AND TARGET shadekit_api_objects)
  target_link_libraries(shadekit PRIVATE shadekit_api_objects)
  target_sources(shadekit PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/watch/build_watch.cpp
                                  ${CMAKE_CURRENT_SOURCE_DIR}/bench/watch_bench.cpp)
endif()
