autocolor_test(robot_test
  SOURCES scenario_test.cpp
  DEPS autocolor::scenario autocolor::sim autocolor::sources)
target_compile_definitions(robot_test PRIVATE AUTOCOLOR_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/robot/scenarios")
