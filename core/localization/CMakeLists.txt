autocolor_library(localization
  SOURCES particle_filter.cpp observations.cpp line_map.cpp
  PUBLIC autocolor::vision autocolor::world Eigen3::Eigen)
