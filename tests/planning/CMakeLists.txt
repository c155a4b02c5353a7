autocolor_test(planning_test
  SOURCES pose_grid_test.cpp learnability_test.cpp cell_smoothing_test.cpp motion_error_model_test.cpp
          feasibility_model_test.cpp sequence_search_test.cpp
  DEPS autocolor::planning)
