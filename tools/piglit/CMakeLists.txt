# piglit .shader_test runner (a subset of piglit's shader_runner) on headless Mesa.
target_sources(shadekit_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/parser.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/commands.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/data_commands.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/probes.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/executor.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gl_state.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/session.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/isolation.cpp)
