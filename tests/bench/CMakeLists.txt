# build/bin/autocolor-bench: one Google Benchmark per pipeline stage, each beside its baseline.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
add_executable(autocolor-bench ${bench_sources})
target_link_libraries(autocolor-bench PRIVATE autocolor::options autocolor::color autocolor::illumination autocolor::planning autocolor::vision autocolor::localization autocolor::agent autocolor::learning benchmark::benchmark benchmark::benchmark_main)
target_link_libraries(autocolor-bench PRIVATE autocolor::sim)
target_compile_definitions(autocolor-bench PRIVATE AUTOCOLOR_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/robot/scenarios")
# planning_bench.cpp's least squares instantiates Eigen's AVX-512 kernels.
autocolor_quiet_gcc12_intrinsics(autocolor-bench)
