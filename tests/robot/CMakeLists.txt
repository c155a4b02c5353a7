autocolor_test(robot_test
  SOURCES scenario_test.cpp illuminant_test.cpp scene_test.cpp sensor_test.cpp legged_motion_test.cpp
          simulated_robot_test.cpp sources_test.cpp
  DEPS autocolor::scenario autocolor::sim autocolor::sources)
target_compile_definitions(robot_test PRIVATE AUTOCOLOR_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/robot/scenarios")

# Trains color maps on simulated frames and checks that lighting changes break them (docs/simulator.md).
autocolor_test(robot_illumination_test
  SOURCES cross_illumination_test.cpp
  DEPS autocolor::scenario autocolor::sim autocolor::color)
target_compile_definitions(robot_illumination_test PRIVATE AUTOCOLOR_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/robot/scenarios")
