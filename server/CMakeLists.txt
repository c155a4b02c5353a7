add_executable(autocolor main.cpp)
target_link_libraries(autocolor PRIVATE autocolor::options autocolor::color CLI11::CLI11)
