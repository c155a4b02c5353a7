# Every dependency comes from Debian's packages; scripts/install-deps.sh installs them.
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(SQLiteCpp REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)

# Debian splits OpenCV by module and only its all-modules meta package ships OpenCVConfig.cmake, which
# would pull in VTK and Qt; so the modules used here are found one by one.
find_path(OpenCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
add_library(autocolor_opencv INTERFACE)
add_library(autocolor::opencv ALIAS autocolor_opencv)
target_include_directories(autocolor_opencv SYSTEM INTERFACE ${OpenCV_INCLUDE_DIR})
foreach(module core imgproc imgcodecs ml videoio)
  find_library(OpenCV_${module}_LIBRARY opencv_${module} REQUIRED)
  target_link_libraries(autocolor_opencv INTERFACE ${OpenCV_${module}_LIBRARY})
endforeach()
