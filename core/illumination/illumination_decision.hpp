#pragma once
// The major-change test of Algorithm 1 (lines 12–30) as a pure function: which illumination to use now.

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "core/illumination/illumination_model.hpp"

namespace autocolor::illumination {

enum class IlluminationAction {
  kStayWithTracked,  // line 20: within range of the tracked illumination Ê; keep its color map
  kStay,             // line 22: within range of the current illumination
  kSwitch,           // line 24: within range of another known illumination; use its color map
  kNewIllumination,  // lines 25–29: within range of none; learn a new one
};

const char* illumination_action_name(IlluminationAction action);

struct IlluminationDecision {
  IlluminationAction action = IlluminationAction::kNewIllumination;
  // The known illumination to use: the current one for kStay / kStayWithTracked, the chosen one for
  // kSwitch, and the index the new one will get (the number of known ones) for kNewIllumination.
  std::size_t illumination = 0;
  std::vector<RangeTest> known;     // one per known illumination, in order
  std::optional<RangeTest> tracked; // present when Ê exists
};

// The decision from the tests already made. `current` indexes `known` (ignored when known is empty).
// When several other illuminations are within range, the one with the smallest dAvg is chosen.
IlluminationDecision decide_illumination(std::vector<RangeTest> known, std::size_t current,
                                         std::optional<RangeTest> tracked);

// Tests `test` against every known illumination and the tracked Ê (may be null), then decides.
IlluminationDecision decide_illumination(std::span<const IlluminationModel> known, std::size_t current,
                                         const IlluminationModel* tracked, const RgPdf& test);

}  // namespace autocolor::illumination
