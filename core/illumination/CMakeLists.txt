autocolor_library(illumination
  SOURCES rg_histogram.cpp js_distance.cpp illumination_model.cpp illumination_decision.cpp model_merge.cpp
  PUBLIC autocolor::color Eigen3::Eigen)
# The JS sum over common bins is an `omp simd` reduction (vectorised without -ffast-math's reassociation).
set_source_files_properties(js_distance.cpp PROPERTIES COMPILE_OPTIONS "-fopenmp-simd")
# model_merge.cpp's LLT solve instantiates Eigen's AVX-512 kernels.
autocolor_quiet_gcc12_intrinsics(autocolor_illumination)
