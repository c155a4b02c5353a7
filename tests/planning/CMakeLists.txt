autocolor_test(planning_test
  SOURCES pose_grid_test.cpp learnability_test.cpp cell_smoothing_test.cpp motion_error_model_test.cpp
          feasibility_model_test.cpp sequence_search_test.cpp replan_search_test.cpp occlusion_test.cpp
          path_evaluation_test.cpp
  DEPS autocolor::planning autocolor::learning)

# Table I on the simulated robot: one challenging configuration, two starts (about 75 s on the loaded 2-core machine).
# Six seeded learning sessions with their closing reviews: 100-180 s beside another test before those reviews;
# the replanned held-out start adds a 2000-move training phase and one session (80 s alone, 112 s beside two runs).
autocolor_test(table1_sim_test
  SOURCES table1_sim_test.cpp
  DEPS autocolor::table1_experiments
  TIMEOUT 900)
target_compile_definitions(table1_sim_test PRIVATE AUTOCOLOR_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/robot/scenarios")
