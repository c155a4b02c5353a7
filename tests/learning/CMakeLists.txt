autocolor_test(learning_test
  SOURCES structure_view_test.cpp sample_extraction_test.cpp learned_colors_test.cpp sample_spread_test.cpp
    chroma_blob_test.cpp anchor_test.cpp gaze_test.cpp appearance_review_test.cpp
    review_view_test.cpp
  DEPS autocolor::learning)

# Against the simulated ERS-7 on the shipped default scenario.
autocolor_test(learning_sim_test
  SOURCES simulated_learning_test.cpp touching_look_alike_test.cpp keeper_in_goal_test.cpp second_looks_test.cpp
    replanning_test.cpp
  DEPS autocolor::learning autocolor::sim autocolor::scenario)
target_compile_definitions(learning_sim_test PRIVATE AUTOCOLOR_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/robot/scenarios")
