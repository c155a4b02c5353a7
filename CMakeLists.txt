cmake_minimum_required(VERSION 3.25)
project(autocolor VERSION 0.1.0 LANGUAGES CXX)

# The release build's binaries land in build/bin; other presets set their own folder.
set(AUTOCOLOR_BIN_DIR ${CMAKE_SOURCE_DIR}/build/bin CACHE PATH "Where executables land")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${AUTOCOLOR_BIN_DIR})
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(AutocolorOptions)
include(AutocolorDependencies)
include(AutocolorTargets)

enable_testing()

add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(robot)
add_subdirectory(db)
add_subdirectory(server)
add_subdirectory(tests)
