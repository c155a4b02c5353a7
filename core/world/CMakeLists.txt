autocolor_library(world
  SOURCES field.cpp camera.cpp obstacles.cpp route.cpp
  PUBLIC autocolor::color Eigen3::Eigen)
