autocolor_library(localization
  SOURCES particle_filter.cpp
  PUBLIC autocolor::world Eigen3::Eigen)
