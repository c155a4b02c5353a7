autocolor_test(world_test
  SOURCES pose_test.cpp camera_test.cpp field_test.cpp obstacles_test.cpp route_test.cpp
  DEPS autocolor::world)
