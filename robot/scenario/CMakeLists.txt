autocolor_library(scenario
  SOURCES lighting_schedule.cpp scenario.cpp
  PUBLIC autocolor::world
  PRIVATE nlohmann_json::nlohmann_json)
