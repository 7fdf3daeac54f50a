# cmake -DBUILD_TREE=DIR -DPREFIX=DIR -DLIST=FILE -P install_tree.cmake
# What `cmake --install BUILD_TREE --prefix PREFIX` does, with the install manifest (every
# file installed) written to LIST instead of BUILD_TREE/install_manifest.txt, which tests
# running at the same time would overwrite.
foreach(v BUILD_TREE PREFIX LIST)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "install_tree.cmake: -D${v}=... is required")
  endif()
endforeach()
set(CMAKE_INSTALL_PREFIX "${PREFIX}")
include("${BUILD_TREE}/cmake_install.cmake")
string(REPLACE ";" "\n" files "${CMAKE_INSTALL_MANIFEST_FILES}")
file(WRITE "${LIST}" "${files}\n")
