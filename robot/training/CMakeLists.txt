autocolor_library(planner_training
  SOURCES training_phase.cpp
  PUBLIC autocolor::planning autocolor::localization autocolor::sim autocolor::scenario)
