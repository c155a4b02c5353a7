autocolor_library(vision
  SOURCES regions.cpp row_coverage.cpp object_ranging.cpp objects.cpp pipeline.cpp
  PUBLIC autocolor::world autocolor::color autocolor::opencv)
