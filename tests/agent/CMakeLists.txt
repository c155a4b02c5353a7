autocolor_test(agent_test
  SOURCES head_scan_test.cpp navigation_test.cpp
  DEPS autocolor::agent)
