autocolor_test(color_test
  SOURCES
    ycbcr_test.cpp
    gaussian_model_test.cpp
    histogram_model_test.cpp
    histogram_blur_test.cpp
    color_model_test.cpp
    color_map_test.cpp
    color_map_serialization_test.cpp
    training_test.cpp
    display_palette_test.cpp
    vignetting_test.cpp
    lens_calibration_test.cpp
  DEPS autocolor::color)
