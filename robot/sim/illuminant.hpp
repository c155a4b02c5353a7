#pragma once
// The color of the light: a Planckian (black-body) illuminant of a given correlated color temperature.

#include <Eigen/Core>

namespace autocolor::sim {

// CIE 1931 (x, y) chromaticity of a black body at `cct_k` (Krystek's 1985 rational approximation of the
// Planckian locus in CIE 1960 (u, v), accurate to ~1e-4 over 1000..15000 K).
Eigen::Vector2d planckian_xy(double cct_k);

// Linear sRGB of that illuminant scaled to unit luminance (Y = 1); channels clamped at 0 outside the gamut.
Eigen::Vector3d illuminant_rgb(double cct_k);

}  // namespace autocolor::sim
