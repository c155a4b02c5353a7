#pragma once
// Jensen–Shannon distance between (r, g) pdfs (paper eq. 3, natural log).

#include <span>

#include "core/illumination/rg_histogram.hpp"

namespace autocolor::illumination {

// JS(a, b) = (KL(a, m) + KL(b, m)) / 2 with m = (a + b) / 2 and 0·ln 0 = 0; symmetric, in [0, ln 2],
// ln 2 exactly for disjoint supports. An empty pdf (an all-dark frame) is at ln 2 from any non-empty one.
// Cost: one logarithm per bin that both pdfs occupy (see docs/illumination.md for the identity).
double js_distance(const RgPdf& a, const RgPdf& b);

// Algorithm 1 line 14: dAvg = mean over j of js_distance(test, set[j]). The set must not be empty.
double average_js_distance(const RgPdf& test, std::span<const RgPdf> set);

}  // namespace autocolor::illumination
