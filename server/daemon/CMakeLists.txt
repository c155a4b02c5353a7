# The daemon: loop thread, command queue, snapshots, REST (cpp-httplib), Foxglove WebSocket stream, metrics.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

# websocketpp 0.8.2 does not compile as C++20, so its one translation unit is a library of its own in C++17;
# only live_stream.hpp (C++17-clean) is seen by the rest.
add_library(autocolor_live_stream STATIC live_stream_server.cpp)
set_target_properties(autocolor_live_stream PROPERTIES CXX_STANDARD 17)
target_include_directories(autocolor_live_stream PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(autocolor_live_stream PRIVATE ASIO_STANDALONE _WEBSOCKETPP_CPP11_STL_)
target_link_libraries(autocolor_live_stream PRIVATE autocolor::options nlohmann_json::nlohmann_json Threads::Threads)

autocolor_library(daemon
  SOURCES
    baseline.cpp
    colormap_slice.cpp
    daemon.cpp
    event_log.cpp
    http_api.cpp
    illumination_catalog.cpp
    image_encoding.cpp
    illumination_writer.cpp
    jobs.cpp
    learn_job.cpp
    learning_planner.cpp
    loop_support.cpp
    metrics.cpp
    resource_paths.cpp
    robot_loop.cpp
    session_learner.cpp
    simulated_source.cpp
    store_persistence.cpp
    stream_channels.cpp
  PUBLIC autocolor::agent autocolor::color autocolor::illumination autocolor::learning autocolor::planning autocolor::sim
         autocolor::store
  PRIVATE autocolor_live_stream PkgConfig::HTTPLIB nlohmann_json::nlohmann_json Threads::Threads)
set_source_files_properties(resource_paths.cpp PROPERTIES COMPILE_DEFINITIONS "AUTOCOLOR_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
