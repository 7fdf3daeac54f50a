# The installed CMake package and the Debian package (docs/cmake.md). Each test installs this
# build tree into a temporary prefix first, so it needs the whole tree built (ctest after
# cmake --build). They build a scratch consumer with Ninja and with Unix Makefiles and make
# the .deb: the plain tree runs them; the sanitized tree (SHADEKIT_SANITIZE) reports them
# skipped, since an ASan+UBSan shadekit would only make the same builds slower.
set(package_tests ${CMAKE_CURRENT_SOURCE_DIR})
# `shadekit build --list-outputs` against what the build writes, and shadekit_add_shaders on
# it in a scratch project (the built tool, glslang only: a few seconds; both trees).
add_test(NAME cmake_package_list_outputs
         COMMAND ${CMAKE_COMMAND} -DSHADEKIT=$<TARGET_FILE:shadekit>
                 -DFUNCTIONS=${PROJECT_SOURCE_DIR}/cmake/shadekitFunctions.cmake -DFIXTURE=${package_tests}/fixture
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR} -P ${package_tests}/list_outputs_test.cmake)
set_tests_properties(cmake_package_list_outputs PROPERTIES TIMEOUT 300
                     ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true;ASAN_OPTIONS=detect_leaks=0")
if(SHADEKIT_SANITIZE)
  foreach(t cmake_package_ninja cmake_package_makefiles cmake_package_deb)
    add_test(NAME ${t} COMMAND sh -c "echo 'skipped: the package tests run in the RelWithDebInfo tree (SHADEKIT_SANITIZE is on here)'; exit 77")
    set_tests_properties(${t} PROPERTIES SKIP_RETURN_CODE 77)
  endforeach()
  return()
endif()

add_test(NAME cmake_package_ninja COMMAND ${package_tests}/consumer_test.sh ${CMAKE_BINARY_DIR} Ninja)
add_test(NAME cmake_package_makefiles COMMAND ${package_tests}/consumer_test.sh ${CMAKE_BINARY_DIR} "Unix Makefiles")
# Installs and removes a system package when run as root: never beside another apt-get.
add_test(NAME cmake_package_deb COMMAND ${package_tests}/deb_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(cmake_package_ninja cmake_package_makefiles cmake_package_deb PROPERTIES TIMEOUT 300)
set_tests_properties(cmake_package_deb PROPERTIES SKIP_RETURN_CODE 77 RESOURCE_LOCK system_packages)
