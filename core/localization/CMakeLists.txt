autocolor_library(localization
  SOURCES particle_filter.cpp observations.cpp
  PUBLIC autocolor::vision autocolor::world Eigen3::Eigen)
