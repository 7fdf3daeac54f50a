# shadekit build --web: the viewer page (docs/web-viewer.md). viewer.html and viewer.js are
# plain files, embedded into the binary as raw string literals (a change re-runs CMake).
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/viewer.html SK_VIEWER_HTML)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/viewer.js SK_VIEWER_JS)
foreach(part viewer.html viewer.js)
  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/${part} text)
  string(FIND "${text}" ")SKWEB\"" bad)
  if(NOT bad EQUAL -1)
    message(FATAL_ERROR "tools/web/${part} contains the raw string delimiter )SKWEB\"")
  endif()
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${CMAKE_CURRENT_SOURCE_DIR}/viewer.html ${CMAKE_CURRENT_SOURCE_DIR}/viewer.js)
configure_file(web_assets.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp @ONLY)
target_sources(shadekit_core PRIVATE web_page.cpp ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp)
