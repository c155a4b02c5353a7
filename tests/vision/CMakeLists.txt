autocolor_test(vision_test
  SOURCES regions_test.cpp objects_test.cpp pipeline_test.cpp
  DEPS autocolor::vision)
# Its own binary: it replaces the global operator new to count allocations.
autocolor_test(vision_loop_allocation_test
  SOURCES vision_loop_allocation_test.cpp
  DEPS autocolor::vision autocolor::localization)
