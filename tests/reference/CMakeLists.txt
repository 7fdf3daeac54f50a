shadekit_gtest(reference_tests
  SOURCES
    common_test.cpp
    basic_test.cpp
    oren_nayar_test.cpp
    ashikhmin_shirley_test.cpp
    ward_test.cpp
    cook_torrance_test.cpp
    hard_cases_test.cpp
    registry_test.cpp
    fresnel_test.cpp
  LIBS shadekit_reference)
