autocolor_test(vision_test
  SOURCES regions_test.cpp objects_test.cpp
  DEPS autocolor::vision)
