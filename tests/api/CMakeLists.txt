# api_tests: the run-time API (libshadekit.so) and its watcher, and `shadekit build --watch`.
add_library(api_cxx17_check STATIC cxx17_check.cpp)
set_target_properties(api_cxx17_check PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_link_libraries(api_cxx17_check PRIVATE shadekit_api)

shadekit_gtest(api_tests
  SOURCES api_test.cpp watch_test.cpp cli_watch_test.cpp
  LIBS shadekit_api api_cxx17_check)
add_dependencies(api_tests shadekit)
