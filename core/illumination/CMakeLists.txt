autocolor_library(illumination
  SOURCES rg_histogram.cpp js_distance.cpp illumination_model.cpp illumination_decision.cpp model_merge.cpp
  PUBLIC autocolor::color Eigen3::Eigen)
# The JS sum over common bins is an `omp simd` reduction (vectorised without -ffast-math's reassociation).
set_source_files_properties(js_distance.cpp PROPERTIES COMPILE_OPTIONS "-fopenmp-simd")
# GCC 12.2 with AVX-512 (-march=native on a Zen 4 host) miscompiles 512-bit SLP-vectorised constant stores:
# std::vector<double>{0.5, 0.5, 0, 0, 0, 0, 0, 0} comes out as eight 0.5. 256-bit vectors avoid it.
target_compile_options(autocolor_illumination PRIVATE $<$<CXX_COMPILER_ID:GNU>:-mprefer-vector-width=256>)
