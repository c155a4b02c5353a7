autocolor_library(illumination
  SOURCES rg_histogram.cpp js_distance.cpp illumination_model.cpp illumination_decision.cpp model_merge.cpp
  PUBLIC autocolor::color Eigen3::Eigen)
# The JS sums call log() in loops that GCC vectorises (glibc's libmvec) only when log() need not set errno;
# inputs there are always positive, so errno is never set anyway.
set_source_files_properties(js_distance.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fopenmp-simd")
