# Fuzz targets of every parser (docs/fuzzing.md).
#  - In the fuzz tree (top-level -DSHADEKIT_FUZZ=ON, clang): fuzzers.cmake, one libFuzzer
#    binary per target.
#  - In the normal test tree (tests/CMakeLists.txt adds this folder): one replay binary with
#    every harness, linked with shadekit_core, and per target a ctest test that feeds it the
#    committed seeds and the kept findings (regressions/), one child process per input.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/targets.def skfuzz_lines REGEX "^X\\(")
set(SKFUZZ_TARGETS)
foreach(line ${skfuzz_lines})
  string(REGEX REPLACE "^X\\(([a-z_]+)\\).*" "\\1" name "${line}")
  list(APPEND SKFUZZ_TARGETS ${name})
endforeach()

if(SHADEKIT_FUZZ)
  include(${CMAKE_CURRENT_SOURCE_DIR}/fuzzers.cmake)
  return()
endif()

add_executable(fuzz_replay replay_main.cpp fuzz_support.cpp)
target_include_directories(fuzz_replay PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fuzz_replay PRIVATE shadekit_core)
foreach(t ${SKFUZZ_TARGETS})
  target_sources(fuzz_replay PRIVATE targets/fuzz_${t}.cpp)
  set_source_files_properties(targets/fuzz_${t}.cpp PROPERTIES
                              COMPILE_DEFINITIONS "LLVMFuzzerTestOneInput=skfuzz_${t}")
  set(dirs)
  foreach(kind seeds regressions)
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/${t})
      list(APPEND dirs ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/${t})
    endif()
  endforeach()
  add_test(NAME fuzz_replay_${t} COMMAND fuzz_replay ${t} ${dirs})
  set_tests_properties(fuzz_replay_${t} PROPERTIES TIMEOUT 300 ENVIRONMENT "TMPDIR=${CMAKE_CURRENT_BINARY_DIR}")
endforeach()
