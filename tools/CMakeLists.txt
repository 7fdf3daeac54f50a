# One folder per stage; data flows one way: manifest -> resolve -> generate -> validate.
# gl/ is the GL context layer shared by validate (Mesa), run/test, bench and render.

# The core library: every stage as one static library, so tests link what the CLI links.
add_library(shadekit_core STATIC)
target_include_directories(shadekit_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shadekit_core PUBLIC fmt::fmt Threads::Threads)

foreach(stage common manifest resolve generate validate strip reflect header build run piglit bench render lint scene)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()

foreach(part gl reference)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt AND NOT SHADEKIT_SKIP_${part})
    add_subdirectory(${part})
  endif()
endforeach()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()
