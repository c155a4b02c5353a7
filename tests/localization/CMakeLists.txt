autocolor_test(localization_test
  SOURCES particle_filter_test.cpp fast_math_test.cpp
  DEPS autocolor::localization)
