autocolor_test(agent_test
  SOURCES head_scan_test.cpp navigation_test.cpp adaptation_test.cpp confirmation_look_test.cpp
    light_doubt_guard_test.cpp
  DEPS autocolor::agent)
# The adaptation experiments (Tables II, III), small and seeded, on the simulated robot.
autocolor_test(adaptation_sim_test
  SOURCES adaptation_sim_test.cpp
  DEPS autocolor::adaptation_experiments)
target_compile_definitions(adaptation_sim_test PRIVATE AUTOCOLOR_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/robot/scenarios")
