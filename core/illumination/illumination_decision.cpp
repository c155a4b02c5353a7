#include "core/illumination/illumination_decision.hpp"

#include <cassert>

namespace autocolor::illumination {

const char* illumination_action_name(IlluminationAction action) {
  switch (action) {
    case IlluminationAction::kStayWithTracked: return "stay_with_tracked";
    case IlluminationAction::kStay: return "stay";
    case IlluminationAction::kSwitch: return "switch";
    case IlluminationAction::kNewIllumination: return "new_illumination";
  }
  return "unknown";
}

IlluminationDecision decide_illumination(std::vector<RangeTest> known, std::size_t current,
                                         std::optional<RangeTest> tracked) {
  assert((known.empty() || current < known.size()) && "current illumination out of range");
  IlluminationDecision decision;
  decision.known = std::move(known);
  decision.tracked = tracked;
  decision.illumination = current;
  if (tracked && tracked->within_range) {
    decision.action = IlluminationAction::kStayWithTracked;
    return decision;
  }
  if (!decision.known.empty() && decision.known[current].within_range) {
    decision.action = IlluminationAction::kStay;
    return decision;
  }
  std::optional<std::size_t> closest;
  for (std::size_t i = 0; i < decision.known.size(); ++i) {
    if (i == current || !decision.known[i].within_range) continue;
    if (!closest || decision.known[i].average_distance < decision.known[*closest].average_distance) closest = i;
  }
  decision.action = closest ? IlluminationAction::kSwitch : IlluminationAction::kNewIllumination;
  decision.illumination = closest ? *closest : decision.known.size();
  return decision;
}

IlluminationDecision decide_illumination(std::span<const IlluminationModel> known, std::size_t current,
                                         const IlluminationModel* tracked, const RgPdf& test) {
  std::vector<RangeTest> tests;
  tests.reserve(known.size());
  for (const IlluminationModel& model : known) tests.push_back(model.test(test));
  std::optional<RangeTest> tracked_test;
  if (tracked) tracked_test = tracked->test(test);
  return decide_illumination(std::move(tests), current, tracked_test);
}

}  // namespace autocolor::illumination
