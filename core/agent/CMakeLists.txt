# The robot interface (header-only for now); the agent loop joins it here.
add_library(autocolor_agent INTERFACE)
add_library(autocolor::agent ALIAS autocolor_agent)
target_include_directories(autocolor_agent INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(autocolor_agent INTERFACE autocolor::world autocolor::color)
