# shadekit_add_shaders(): a shadekit manifest's programs built as part of a CMake target
# (docs/cmake.md). Included by shadekitConfig.cmake.
#
# shadekit_add_shaders(<target>
#     [MANIFEST <file>]          default: the installed bundled package (SHADEKIT_MANIFEST)
#     [OUTPUT_DIR <dir>]         default: ${CMAKE_CURRENT_BINARY_DIR}/shadekit/<target>
#     [PROGRAMS <name>...]       only these programs of the manifest (default: all)
#     [TARGETS <target>...]      --target: replaces the manifest's targets (120 330 450 100es ...)
#     [DEFINES <NAME[=VALUE]>...] -D, after the manifest's defines
#     [INCLUDE_DIRS <dir>...]    -I, after the manifest's include_dirs
#     [HEADER] [REFLECTION] [STRIP] [SPIRV] [VULKAN] [UNIFORM_BLOCKS]
#                                outputs, or-ed with the manifest's [build] keys
#     [NO_MESA]                  validate with glslang only (--no-mesa)
#     [JOBS <n>]                 --jobs: a program's targets validated at once (default: the
#                                tool's, the core count)
#     [OUTPUTS_VAR <var>])       set <var> to every file the build writes
#
# One custom command per program, `shadekit build --program NAME --depfile`, with the
# program's depfile DIR/<program>.d: an edited include rebuilds only the programs that read
# it. The programs and the files each writes are the tool's own list, `shadekit build
# --list-outputs` at configure time (the tool's manifest reader and naming, so nothing here
# reads the TOML); editing the manifest re-runs configure, and a program is rebuilt when its
# listing changed.
include_guard(GLOBAL)
cmake_policy(PUSH)
# Functions keep the policies in effect where they are defined: DEPFILE with Makefiles and
# absolute depfile paths (CMP0116) as CMake 3.25 has them, whatever the caller's policies.
cmake_policy(VERSION 3.25)

function(shadekit_add_shaders target)
  cmake_parse_arguments(PARSE_ARGV 1 SK "HEADER;REFLECTION;STRIP;SPIRV;VULKAN;UNIFORM_BLOCKS;NO_MESA"
                        "MANIFEST;OUTPUT_DIR;OUTPUTS_VAR;JOBS" "PROGRAMS;TARGETS;DEFINES;INCLUDE_DIRS")
  if(SK_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "shadekit_add_shaders: unknown arguments: ${SK_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT TARGET ${target})
    message(FATAL_ERROR "shadekit_add_shaders: '${target}' is not a target")
  endif()
  if(NOT SK_MANIFEST)
    if(NOT SHADEKIT_MANIFEST)
      message(FATAL_ERROR "shadekit_add_shaders: no MANIFEST given and no SHADEKIT_MANIFEST (find_package(shadekit))")
    endif()
    set(SK_MANIFEST "${SHADEKIT_MANIFEST}")
  endif()
  get_filename_component(manifest "${SK_MANIFEST}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  if(NOT EXISTS "${manifest}")
    message(FATAL_ERROR "shadekit_add_shaders: no manifest at ${manifest}")
  endif()
  get_filename_component(manifest_dir "${manifest}" DIRECTORY)
  # The calls on one target are numbered: each gets its own folder and custom target.
  get_property(calls TARGET ${target} PROPERTY _SHADEKIT_CALLS)
  if(NOT calls)
    set(calls 0)
  endif()
  math(EXPR calls "${calls} + 1")
  set_property(TARGET ${target} PROPERTY _SHADEKIT_CALLS ${calls})
  set(suffix "")
  if(calls GREATER 1)
    set(suffix "_${calls}")
  endif()
  if(NOT SK_OUTPUT_DIR)
    set(SK_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/shadekit/${target}${suffix}")
  endif()
  get_filename_component(out "${SK_OUTPUT_DIR}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_BINARY_DIR}")
  set(work "${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/shadekit/${target}${suffix}")

  # The executable at configure time (the listing) and in the commands, by path: after
  # `cmake -E env` a target name would not be replaced.
  set(lister "${SHADEKIT_EXECUTABLE}")
  if(NOT lister AND TARGET shadekit::cli)
    get_target_property(imported shadekit::cli IMPORTED)
    if(imported)
      get_target_property(lister shadekit::cli LOCATION)
    endif()
  endif()
  if(NOT lister OR NOT EXISTS "${lister}")
    message(FATAL_ERROR "shadekit_add_shaders: no shadekit executable to list the outputs with at configure time "
                        "(find_package(shadekit), or SHADEKIT_EXECUTABLE)")
  endif()
  if(TARGET shadekit::cli)
    set(tool "$<TARGET_FILE:shadekit::cli>")
  else()
    set(tool "${lister}")
  endif()

  set(args --depfile)
  foreach(k SPIRV UNIFORM_BLOCKS STRIP REFLECTION HEADER VULKAN NO_MESA)
    if(SK_${k})
      string(TOLOWER "--${k}" flag)
      string(REPLACE "_" "-" flag "${flag}")
      if(flag STREQUAL "--reflection")
        set(flag --reflect)
      endif()
      list(APPEND args ${flag})
    endif()
  endforeach()
  if(SK_JOBS)
    list(APPEND args --jobs ${SK_JOBS})
  endif()
  foreach(t IN LISTS SK_TARGETS)
    list(APPEND args --target ${t})
  endforeach()
  foreach(d IN LISTS SK_DEFINES)
    list(APPEND args -D ${d})
  endforeach()
  foreach(i IN LISTS SK_INCLUDE_DIRS)
    get_filename_component(i "${i}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    list(APPEND args -I ${i})
  endforeach()
  set(env "")
  if(NOT SK_NO_MESA)
    # Mesa's shader cache in the build tree, never in ~/.cache.
    set(env ${CMAKE_COMMAND} -E env "MESA_SHADER_CACHE_DIR=${CMAKE_BINARY_DIR}/shadekit-mesa-cache")
  endif()

  # The programs and their files as the tool lists them (it reads the manifest, as the build
  # does; it fails here with the manifest's FILE:LINE:COL messages). In the manifest's folder,
  # where the commands run.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${manifest}")
  set(picked "")
  foreach(name IN LISTS SK_PROGRAMS)
    list(APPEND picked --program ${name})
  endforeach()
  execute_process(
    COMMAND "${lister}" build --manifest "${manifest}" --out "${out}" ${picked} ${args} --list-outputs
    WORKING_DIRECTORY "${manifest_dir}"
    RESULT_VARIABLE rc
    OUTPUT_VARIABLE listed
    ERROR_VARIABLE errors)
  if(NOT rc EQUAL 0)
    # Indented: CMake leaves such lines as they are, one FILE:LINE:COL message a line.
    string(STRIP "${errors}" errors)
    string(REPLACE "\n" "\n  " errors "${errors}")
    message(FATAL_ERROR "shadekit_add_shaders: `shadekit build --list-outputs` failed on ${manifest} (exit ${rc}; "
                        "paths from ${manifest_dir}):\n  ${errors}")
  endif()
  if(listed MATCHES ";")
    message(FATAL_ERROR "shadekit_add_shaders: an output path has a ';' (OUTPUT_DIR '${out}'), which CMake lists cannot hold")
  endif()
  # "# program NAME SETTINGS", then the program's files, the .d ones its depfiles.
  string(REPLACE "\n" ";" lines "${listed}")
  set(programs "")
  set(program "")
  foreach(line IN LISTS lines)
    if(line MATCHES "^# program ([a-z0-9_-]+) [0-9a-f]+$")
      set(program "${CMAKE_MATCH_1}")
      list(APPEND programs ${program})
      set(listing_${program} "")
      set(files_${program} "")
      set(depfiles_${program} "")
    elseif(line STREQUAL "")
      continue()
    elseif(program STREQUAL "")
      message(FATAL_ERROR "shadekit_add_shaders: unexpected `shadekit build --list-outputs` line: ${line}")
    elseif(line MATCHES "\\.d$")
      list(APPEND depfiles_${program} "${line}")
    else()
      list(APPEND files_${program} "${line}")
    endif()
    string(APPEND listing_${program} "${line}\n")
  endforeach()

  set(all "")
  foreach(program IN LISTS programs)
    if(NOT "${out}/${program}.d" IN_LIST depfiles_${program})
      message(FATAL_ERROR "shadekit_add_shaders: `shadekit build --list-outputs` names no ${out}/${program}.d")
    endif()
    # The program's listing, rewritten only when its text changes: its SETTINGS line changes
    # with the manifest's tables (its own, not the other programs') and the arguments. What
    # the command depends on, so a manifest edit rebuilds the programs it changed alone.
    set(stamp "${work}/${program}.outputs")
    set(old "")
    if(EXISTS "${stamp}")
      file(READ "${stamp}" old)
    endif()
    if(NOT old STREQUAL listing_${program})
      file(WRITE "${stamp}" "${listing_${program}}")
    endif()
    add_custom_command(
      OUTPUT ${files_${program}}
      BYPRODUCTS ${depfiles_${program}}
      COMMAND ${env} ${tool} build --manifest "${manifest}" --program ${program} --out "${out}" ${args}
      DEPENDS "${stamp}" "${tool}"
      DEPFILE "${out}/${program}.d"
      WORKING_DIRECTORY "${manifest_dir}"
      COMMENT "shadekit: program ${program} (${target}${suffix})"
      VERBATIM)
    list(APPEND all ${files_${program}})
  endforeach()

  add_custom_target(${target}_shaders${suffix} DEPENDS ${all})
  add_dependencies(${target} ${target}_shaders${suffix})
  # Headers listed (in OUTPUT_DIR/include): that folder on the target's include path.
  set(want_header FALSE)
  foreach(f IN LISTS all)
    get_filename_component(d "${f}" DIRECTORY)
    if(d STREQUAL "${out}/include")
      set(want_header TRUE)
      break()
    endif()
  endforeach()
  if(want_header)
    get_target_property(type ${target} TYPE)
    if(type STREQUAL "UTILITY")
      set(scope "")  # a custom target compiles nothing
    elseif(type STREQUAL "INTERFACE_LIBRARY")
      set(scope INTERFACE)
    elseif(type STREQUAL "EXECUTABLE")
      set(scope PRIVATE)
    else()
      set(scope PUBLIC)
    endif()
    if(scope)
      target_include_directories(${target} ${scope} "${out}/include")
    endif()
  endif()
  set_property(TARGET ${target} APPEND PROPERTY SHADEKIT_OUTPUT_DIRS "${out}")
  if(SK_OUTPUTS_VAR)
    set(${SK_OUTPUTS_VAR} "${all}" PARENT_SCOPE)
  endif()
endfunction()

cmake_policy(POP)
