# The run-time API (include/shadekit/, docs/api.md). Its objects are compiled once and go
# into libshadekit.so and into the shadekit executable (build --watch, bench watch).
add_library(shadekit_api_objects OBJECT package.cpp convert.cpp)
set_target_properties(shadekit_api_objects PROPERTIES POSITION_INDEPENDENT_CODE ON
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(shadekit_api_objects PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(shadekit_api_objects PUBLIC shadekit_core)

add_library(shadekit_api SHARED $<TARGET_OBJECTS:shadekit_api_objects>)
add_library(shadekit::shadekit ALIAS shadekit_api)
# SONAME libshadekit.so.0.1: before 1.0 a minor release may change the API (the package's
# version file accepts the same minor version only, cmake/shadekitInstall.cmake).
set_target_properties(shadekit_api PROPERTIES OUTPUT_NAME shadekit
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(shadekit_api PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                               $<INSTALL_INTERFACE:include>)
target_compile_features(shadekit_api PUBLIC cxx_std_17)
target_link_libraries(shadekit_api PRIVATE shadekit_core)
# The static libraries inside (the toolchain, glslang, SPIRV-Tools, toml++ users) stay
# private to the .so: only what SHADEKIT_EXPORT marks is exported.
target_link_options(shadekit_api PRIVATE "LINKER:--exclude-libs,ALL"
                    "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map")
set_property(TARGET shadekit_api APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
