find_package(GTest REQUIRED)
include(GoogleTest)

# Every test run keeps Mesa's shader cache in the build tree.
set(SHADEKIT_TEST_ENV
  "MESA_SHADER_CACHE_DIR=${CMAKE_BINARY_DIR}/mesa-cache"
  "SHADEKIT_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0"
  "ASAN_OPTIONS=detect_leaks=1"
  "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")

# shadekit_gtest(NAME SOURCES... LIBS ...): one gtest binary, each TEST one ctest test.
function(shadekit_gtest name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE SHADEKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             SHADEKIT_BINARY_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${SHADEKIT_TEST_ENV}"
                       TIMEOUT 300)
endfunction()

file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${test_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
