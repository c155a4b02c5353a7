autocolor_library(sources
  SOURCES ycc_png.cpp
  PUBLIC autocolor::agent autocolor::color autocolor::opencv
  PRIVATE nlohmann_json::nlohmann_json)
