autocolor_library(color
  SOURCES ycbcr.cpp
  PUBLIC autocolor::opencv Eigen3::Eigen)
