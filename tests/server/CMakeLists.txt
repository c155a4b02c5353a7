# The daemon's end-to-end tests: node scripts that start `autocolor serve` on free loopback ports.
# They need node and the npm packages of web/ (scripts/install-deps.sh installs both) and, for the browser
# test, Debian's chromium.
find_program(NODE_EXECUTABLE node REQUIRED)
foreach(name rest bad_input protocol browser kill_restart folder_source learning)
  add_test(NAME daemon_${name} COMMAND ${NODE_EXECUTABLE} --test ${CMAKE_CURRENT_SOURCE_DIR}/${name}_test.mjs)
  set_tests_properties(daemon_${name} PROPERTIES
    TIMEOUT 300
    ENVIRONMENT "AUTOCOLOR_BIN=$<TARGET_FILE:autocolor>;AUTOCOLOR_WEB=${PROJECT_SOURCE_DIR}/web")
endforeach()

# The daemon's own C++ pieces.
autocolor_test(daemon_test SOURCES illumination_writer_test.cpp learning_planner_test.cpp wander_test.cpp DEPS autocolor::daemon)
