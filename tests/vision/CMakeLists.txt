autocolor_test(vision_test
  SOURCES regions_test.cpp objects_test.cpp pipeline_test.cpp
  DEPS autocolor::vision)
# Its own binary: it replaces the global operator new to count allocations.
autocolor_test(vision_loop_allocation_test
  SOURCES vision_loop_allocation_test.cpp
  DEPS autocolor::vision autocolor::localization)
# The vision path on rendered simulator frames through a map trained on the simulator's ground truth.
autocolor_test(vision_sim_test
  SOURCES vision_sim_test.cpp
  DEPS autocolor::vision autocolor::sim autocolor::scenario autocolor::color)
target_compile_definitions(vision_sim_test PRIVATE AUTOCOLOR_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/robot/scenarios")
