autocolor_test(illumination_test
  SOURCES rg_histogram_test.cpp js_distance_test.cpp illumination_model_test.cpp illumination_decision_test.cpp
          model_merge_test.cpp vector_log_test.cpp
  DEPS autocolor::illumination)
# The GCC 12.2 AVX-512 miscompile of constant stores (see core/illumination/CMakeLists.txt) hits tests too.
target_compile_options(illumination_test PRIVATE $<$<CXX_COMPILER_ID:GNU>:-mprefer-vector-width=256>)
