autocolor_test(color_test
  SOURCES ycbcr_test.cpp
  DEPS autocolor::color)
