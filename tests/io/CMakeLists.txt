autocolor_test(io_test
  SOURCES
    labelled_folder_test.cpp
    color_map_file_test.cpp
    colormap_cli_test.cpp
  DEPS autocolor::io nlohmann_json::nlohmann_json)
# The CLI test runs the real executable.
target_compile_definitions(io_test PRIVATE AUTOCOLOR_EXECUTABLE="$<TARGET_FILE:autocolor>")
add_dependencies(io_test autocolor)
