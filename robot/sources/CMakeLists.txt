autocolor_library(sources
  SOURCES ycc_png.cpp frame_conversion.cpp folder_source.cpp video_source.cpp
  PUBLIC autocolor::agent autocolor::color autocolor::opencv
  PRIVATE nlohmann_json::nlohmann_json)
