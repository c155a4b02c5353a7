autocolor_library(vision
  SOURCES regions.cpp
  PUBLIC autocolor::world autocolor::color autocolor::opencv)
