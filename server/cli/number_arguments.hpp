#pragma once
// Comma-separated numbers on the command line, such as --pose X,Y,THETA or --head PAN,TILT.

#include <cstddef>
#include <string>
#include <vector>

#include "core/world/pose.hpp"

namespace autocolor::cli {

// Exactly `count` numbers separated by commas; otherwise std::invalid_argument naming `argument` and `form`.
std::vector<double> parse_number_list(const std::string& text, std::size_t count, const std::string& argument,
                                      const std::string& form);

// "X,Y,THETA" in mm, mm and degrees.
world::Pose2D parse_pose_argument(const std::string& text, const std::string& argument);

}  // namespace autocolor::cli
