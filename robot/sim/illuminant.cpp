#include "robot/sim/illuminant.hpp"

#include <Eigen/Dense>

namespace autocolor::sim {

Eigen::Vector2d planckian_xy(double cct_k) {
  const double t = cct_k;
  const double u = (0.860117757 + 1.54118254e-4 * t + 1.28641212e-7 * t * t) /
                   (1 + 8.42420235e-4 * t + 7.08145163e-7 * t * t);
  const double v = (0.317398726 + 4.22806245e-5 * t + 4.20481691e-8 * t * t) /
                   (1 - 2.89741816e-5 * t + 1.61456053e-7 * t * t);
  const double d = 2 * u - 8 * v + 4;
  return {3 * u / d, 2 * v / d};
}

Eigen::Vector3d illuminant_rgb(double cct_k) {
  const Eigen::Vector2d xy = planckian_xy(cct_k);
  const Eigen::Vector3d xyz(xy.x() / xy.y(), 1.0, (1 - xy.x() - xy.y()) / xy.y());
  Eigen::Matrix3d srgb_from_xyz;  // IEC 61966-2-1, D65 white
  srgb_from_xyz << 3.2406, -1.5372, -0.4986, -0.9689, 1.8758, 0.0415, 0.0557, -0.2040, 1.0570;
  return (srgb_from_xyz * xyz).cwiseMax(0.0);
}

}  // namespace autocolor::sim
