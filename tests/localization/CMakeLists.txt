autocolor_test(localization_test
  SOURCES particle_filter_test.cpp fast_math_test.cpp line_map_test.cpp observations_test.cpp
  DEPS autocolor::localization)
# The localize experiment, small and seeded, on the simulated robot with the baseline map.
autocolor_test(localization_sim_test
  SOURCES localization_sim_test.cpp walking_lines_test.cpp
  DEPS autocolor::experiments)
target_compile_definitions(localization_sim_test PRIVATE AUTOCOLOR_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/robot/scenarios")
