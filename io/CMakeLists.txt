# Files the tools read and write: labelled image folders, images, color map files.
autocolor_library(io
  SOURCES
    input_error.cpp
    file_bytes.cpp
    image_files.cpp
    labelled_folder.cpp
    color_map_file.cpp
  PUBLIC autocolor::color autocolor::opencv
  PRIVATE nlohmann_json::nlohmann_json)
