autocolor_test(color_test
  SOURCES
    ycbcr_test.cpp
    gaussian_model_test.cpp
    histogram_model_test.cpp
    color_model_test.cpp
    color_map_test.cpp
  DEPS autocolor::color)
