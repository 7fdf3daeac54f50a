# gl_tests: the GL context layer (tools/gl) on OSMesa and EGL surfaceless.
shadekit_gtest(gl_tests
  SOURCES test_util.cpp context_test.cpp render_test.cpp texture_test.cpp
          fixed_function_test.cpp program_test.cpp
  LIBS shadekit_gl)

# The binary must not link any GL library (libGL/libOpenGL would shadow OSMesa's entry points).
add_test(NAME gl_no_gl_library_linked
         COMMAND sh -c "! readelf -d \"$1\" | grep -E 'NEEDED.*(libGL|libOpenGL|libEGL|libOSMesa)'"
                 sh $<TARGET_FILE:gl_tests>)
