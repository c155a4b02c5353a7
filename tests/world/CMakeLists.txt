autocolor_test(world_test
  SOURCES pose_test.cpp camera_test.cpp field_test.cpp
  DEPS autocolor::world)
