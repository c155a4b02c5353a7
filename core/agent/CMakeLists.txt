# The agent: the robot interface, the per-frame localizing robot and walking to field targets on top of it.
autocolor_library(agent
  SOURCES head_scan.cpp localizing_robot.cpp navigation.cpp
    minor_change.cpp illumination_adapter.cpp confirmation_look.cpp settled_views.cpp
    corrected_robot.cpp light_doubt_guard.cpp
  PUBLIC autocolor::world autocolor::color autocolor::vision autocolor::localization autocolor::illumination)
