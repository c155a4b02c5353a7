autocolor_library(world
  SOURCES field.cpp camera.cpp
  PUBLIC autocolor::color Eigen3::Eigen)
