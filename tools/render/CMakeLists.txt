target_sources(shadekit_core PRIVATE mesh.cpp shading_state.cpp block_upload.cpp draw.cpp
                                     obj_loader.cpp png_writer.cpp label_text.cpp camera.cpp
                                     render_config.cpp contact_sheet.cpp render_job.cpp)
target_link_libraries(shadekit_core PUBLIC glm::glm)
# Wavefront OBJ parsing (Debian: libtinyobjloader-dev).
find_package(tinyobjloader REQUIRED)
target_link_libraries(shadekit_core PUBLIC tinyobjloader::tinyobjloader)
