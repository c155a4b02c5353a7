autocolor_test(illumination_test
  SOURCES rg_histogram_test.cpp js_distance_test.cpp illumination_model_test.cpp illumination_decision_test.cpp
          model_merge_test.cpp vector_log_test.cpp
  DEPS autocolor::illumination)
