autocolor_library(planning
  SOURCES color_set.cpp pose_grid.cpp learnability.cpp cell_smoothing.cpp motion_error_model.cpp
          feasibility_model.cpp path_evaluation.cpp sequence_search.cpp baselines.cpp
  PUBLIC autocolor::world autocolor::color autocolor::opencv Eigen3::Eigen)
