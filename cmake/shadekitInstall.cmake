# Install rules, the relocatable CMake package and the Debian package (docs/cmake.md).
#
#   bin/shadekit                              the toolchain (imported as shadekit::cli)
#   share/shadekit/manifest.toml, glsl/       the bundled package: modules and programs
#   lib/cmake/shadekit/                       shadekitConfig.cmake, its version file, the
#                                             exported targets and shadekit_add_shaders()
#   lib/libshadekit*, include/shadekit/       the run-time C++ API, once the shadekit_api
#                                             target exists (exported as shadekit::shadekit)
#
# Included from the top CMakeLists.txt after the tools are defined.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(SHADEKIT_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/shadekit"
    CACHE STRING "Where shadekitConfig.cmake is installed, relative to the prefix")
set(SHADEKIT_INSTALL_DATADIR "${CMAKE_INSTALL_DATADIR}/shadekit"
    CACHE STRING "Where the bundled package (manifest.toml, glsl/) is installed, relative to the prefix")

# The toolchain. Its libraries are static but for system ones, so nothing else of the build
# tree is needed at run time.
set_target_properties(shadekit PROPERTIES EXPORT_NAME cli)
install(TARGETS shadekit EXPORT shadekitTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The bundled package, laid out as in the repository so the manifest's relative paths hold.
install(FILES ${PROJECT_SOURCE_DIR}/manifest.toml DESTINATION ${SHADEKIT_INSTALL_DATADIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/glsl DESTINATION ${SHADEKIT_INSTALL_DATADIR}
        FILES_MATCHING PATTERN "*.glsl" PATTERN "*.vert" PATTERN "*.frag")

# The run-time API library, when it is part of the build (tools/api).
set(SHADEKIT_HAS_API OFF)
if(TARGET shadekit_api)
  set(SHADEKIT_HAS_API ON)
  set_target_properties(shadekit_api PROPERTIES EXPORT_NAME shadekit)
  install(TARGETS shadekit_api EXPORT shadekitTargets
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  if(EXISTS ${PROJECT_SOURCE_DIR}/include/shadekit)
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/shadekit DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endif()
endif()

install(EXPORT shadekitTargets NAMESPACE shadekit:: DESTINATION ${SHADEKIT_INSTALL_CMAKEDIR})

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/shadekitConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/cmake/shadekitConfig.cmake
                              INSTALL_DESTINATION ${SHADEKIT_INSTALL_CMAKEDIR}
                              PATH_VARS SHADEKIT_INSTALL_DATADIR)
# Below 1.0 a minor release may break what the previous one offered (the manifest keys, the
# build options, the function's arguments), so 0.1.x satisfies find_package(shadekit 0.1) but
# not 0.2; from 1.0 on, the major version alone decides.
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(shadekit_compat SameMinorVersion)
else()
  set(shadekit_compat SameMajorVersion)
endif()
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/cmake/shadekitConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY ${shadekit_compat})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/cmake/shadekitConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/cmake/shadekitConfigVersion.cmake
              ${CMAKE_CURRENT_LIST_DIR}/shadekitFunctions.cmake
        DESTINATION ${SHADEKIT_INSTALL_CMAKEDIR})

# The Debian package: `cpack -G DEB` in the build tree (tests/cmake_package/deb_test.sh).
set(CPACK_PACKAGE_NAME shadekit)
set(CPACK_PACKAGE_VENDOR shadekit)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "Classic shading models as GLSL modules, and the toolchain that validates a variant per GLSL version")
set(CPACK_PACKAGE_CONTACT "shadekit maintainers <shadekit@localhost>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION devel)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# dpkg-shlibdeps sees what the binaries link; libOSMesa and libEGL (with Mesa's EGL vendor
# library, for the ES contexts) are opened with dlopen by the Mesa validator, so they are
# named here (CPack adds them to the computed Depends).
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libosmesa6, libegl1, libegl-mesa0")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "cmake (>= 3.25), ninja-build")
set(CPACK_DEBIAN_COMPRESSION_TYPE gzip)
include(CPack)
