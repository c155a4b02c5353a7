# The paper's experiments on the simulated robot, as functions the CLI and the tests share.
autocolor_library(experiments
  SOURCES localize_experiment.cpp
  PUBLIC autocolor::agent autocolor::sim autocolor::scenario autocolor::color)
# Tables II, III and a light never met: Algorithm 1 on the simulated robot.
autocolor_library(adaptation_experiments
  SOURCES adaptation_setup.cpp table2_experiment.cpp find_object.cpp table3_experiment.cpp
    unknown_experiment.cpp
  PUBLIC autocolor::experiments autocolor::agent autocolor::sim autocolor::scenario autocolor::color autocolor::illumination
    autocolor::learning autocolor::planning autocolor::planner_training)
# Table I: planned color learning (core/learning, core/planning) against the heuristic and random plans.
autocolor_library(table1_experiments
  SOURCES table1_experiment.cpp
  PUBLIC autocolor::experiments autocolor::learning autocolor::planning autocolor::planner_training autocolor::sim
    autocolor::scenario autocolor::color)
