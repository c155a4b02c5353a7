autocolor_library(color
  SOURCES
    ycbcr.cpp
    gaussian_model.cpp
    histogram_model.cpp
    histogram_blur.cpp
    color_model.cpp
    color_map.cpp
    internal/table_builder.cpp
    color_map_serialization.cpp
    training.cpp
    evaluation.cpp
    display_palette.cpp
    camera_response.cpp
    vignetting.cpp
    lens_calibration.cpp
  PUBLIC autocolor::opencv Eigen3::Eigen
  PRIVATE PkgConfig::ZSTD Threads::Threads)
