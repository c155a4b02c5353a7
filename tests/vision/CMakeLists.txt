autocolor_test(vision_test
  SOURCES regions_test.cpp
  DEPS autocolor::vision)
