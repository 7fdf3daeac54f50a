find_package(GTest REQUIRED)
include(GoogleTest)

# Every test run keeps Mesa's shader cache in the build tree.
set(SHADEKIT_TEST_ENV
  "MESA_SHADER_CACHE_DIR=${CMAKE_BINARY_DIR}/mesa-cache"
  "SHADEKIT_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0"
  "ASAN_OPTIONS=detect_leaks=1"
  "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")

# The same environment for every test, set in ctest itself when it reads the test files (a
# list in gtest_discover_tests' PROPERTIES would be split at its semicolons).
set(shadekit_env_script ${CMAKE_CURRENT_BINARY_DIR}/shadekit_test_env.cmake)
file(WRITE ${shadekit_env_script} "")
foreach(kv ${SHADEKIT_TEST_ENV})
  string(FIND "${kv}" "=" eq)
  string(SUBSTRING "${kv}" 0 ${eq} key)
  math(EXPR after "${eq} + 1")
  string(SUBSTRING "${kv}" ${after} -1 value)
  file(APPEND ${shadekit_env_script} "set(ENV{${key}} \"${value}\")\n")
endforeach()
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${shadekit_env_script})

# shadekit_gtest(NAME SOURCES... LIBS ...): one gtest binary, each TEST one ctest test.
function(shadekit_gtest name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES} ${PROJECT_SOURCE_DIR}/tests/gtest_main.cpp)
  target_link_libraries(${name} PRIVATE ${T_LIBS} shadekit_gl GTest::gtest)
  target_compile_definitions(${name} PRIVATE SHADEKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             SHADEKIT_BINARY_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${test_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
