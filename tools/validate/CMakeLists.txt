target_sources(shadekit_core PRIVATE compiler_log.cpp glslang_check.cpp mesa_check.cpp mesa_wire.cpp mesa_worker.cpp process_heap.cpp)
target_link_libraries(shadekit_core PUBLIC glslang::glslang glslang::glslang-default-resource-limits
                                           glslang::SPIRV SPIRV-Tools-static)
target_link_libraries(shadekit_core PUBLIC shadekit_gl)
