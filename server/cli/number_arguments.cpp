#include "server/cli/number_arguments.hpp"

#include <sstream>
#include <stdexcept>

namespace autocolor::cli {

std::vector<double> parse_number_list(const std::string& text, std::size_t count, const std::string& argument,
                                      const std::string& form) {
  const std::invalid_argument error(argument + ": expected " + form + ", got \"" + text + "\"");
  if (text.empty() || text.back() == ',') throw error;
  std::vector<double> values;
  std::stringstream stream(text);
  std::string part;
  while (std::getline(stream, part, ',')) {
    std::size_t used = 0;
    try {
      values.push_back(std::stod(part, &used));
    } catch (const std::exception&) {
      throw error;
    }
    if (used != part.size()) throw error;
  }
  if (values.size() != count) throw error;
  return values;
}

world::Pose2D parse_pose_argument(const std::string& text, const std::string& argument) {
  const std::vector<double> values = parse_number_list(text, 3, argument, "X,Y,THETA (mm, mm, degrees)");
  return {values[0], values[1], world::deg_to_rad(values[2])};
}

}  // namespace autocolor::cli
