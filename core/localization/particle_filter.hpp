#pragma once
// Monte Carlo localization over (x, y, θ) on the field: an odometry motion model with noise proportional to the
// motion, a range-and-bearing likelihood per recognised landmark, low-variance resampling, and sensor resetting
// (Augmented MCL: particles are re-drawn from the observations when the short-term average likelihood falls
// below the long-term one), so a lost or kidnapped robot recovers. Randomness comes from the caller's generator.

#include <cstddef>
#include <random>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/localization/line_map.hpp"
#include "core/world/pose.hpp"

namespace autocolor::localization {

// A known landmark seen at a range and bearing from the body centre (bearing left positive).
struct LandmarkObservation {
  Eigen::Vector2d landmark_mm = Eigen::Vector2d::Zero();  // its position in the field
  double range_mm = 0;
  double bearing_rad = 0;
  double extra_range_sd_mm = 0;  // beyond the model's, e.g. from the object's pixel size (0 = none)
};

// Odometry error, as standard deviations that grow with the motion (per step, the robot frame).
struct MotionNoise {
  double translation_per_mm = 0.10;  // mm of translation error per mm travelled
  double translation_per_rad = 20;   // mm per rad turned
  double rotation_per_rad = 0.10;    // rad per rad turned
  double rotation_per_mm = 0.0002;   // rad per mm travelled (≈ 1° a 100 mm)
  double translation_floor_mm = 3;   // every step, so that particles stay diverse while standing
  double rotation_floor_rad = 0.004;
};

// The measurement model: range noise proportional to the range, bearing noise constant, and a share of outliers
// (misrecognised objects) that keeps one wrong detection from wiping out the right particles.
struct SensorNoise {
  double range_relative = 0.10;
  double range_floor_mm = 50;
  double bearing_rad = 0.07;  // 4°
  double outlier_share = 0.05;
};

// The line-point model: a point seen on a line lies on some line, off by a distance whose sd grows with its
// range (the camera's pitch jitter moves a ground point by range² / camera height · pitch error); a share of
// points lie on none (a pole's foot, clutter). Neighbouring points of one line err together, so a frame's points
// count as at most `effective_points` independent ones.
struct LineSensorNoise {
  double distance_floor_mm = 30;
  double distance_relative = 0.05;     // mm per mm of range
  double distance_per_mm2 = 0.00008;   // mm per mm² of range
  double outlier_share = 0.1;
  double effective_points = 5;
  std::size_t max_points = 32;         // more are thinned evenly
  double max_range_mm = 2500;          // farther points say too little
};

struct ParticleFilterOptions {
  std::size_t particle_count = 500;
  MotionNoise motion;
  SensorNoise sensor;
  LineSensorNoise lines;
  double slow_rate = 0.01;  // Augmented MCL α_slow: long-term average likelihood
  double fast_rate = 0.1;   // α_fast: short-term
  // Particles are re-drawn only once the short-term average falls below this share of the long-term one, in
  // proportion to how far below: share = 1 − fast / (ratio · slow), at most max_reset_share.
  double reset_below_ratio = 0.5;
  double max_reset_share = 0.25;
  double resample_below_effective_share = 0.5;  // resample when N_eff < this · N
  double reset_sd_range_relative = 0.05;        // noise added to observations when drawing reset particles
  double reset_sd_bearing_rad = 0.05;
  // The region particles may occupy: the carpet plus a margin (mm, centred on the centre spot).
  double half_length_mm = 3200, half_width_mm = 2200;

  // Says what is wrong in `error` and returns false for unusable options.
  bool is_valid(std::string* error) const;
};

struct PoseEstimate {
  world::Pose2D mean;                                       // weighted mean, circular mean for θ
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();     // of (x mm, y mm, θ rad)
};

// Holds its particles and scratch space, sized at construction: predict() and update() never allocate.
// Copyable (a copy continues the same track given the same generator state).
class ParticleFilter {
 public:
  explicit ParticleFilter(const ParticleFilterOptions& options = {});

  // Particles around a known pose with the given standard deviations (mm, mm, rad).
  void reset(const world::Pose2D& start, const Eigen::Vector3d& sd, std::mt19937_64& rng);
  // Particles spread over the whole field: the robot knows nothing.
  void reset_uniform(std::mt19937_64& rng);

  // Moves every particle by the odometry (the body motion in the robot frame since the last step) with noise.
  void predict(const world::Pose2D& odometry, std::mt19937_64& rng);
  // Weighs particles by the observations, resamples when needed, re-draws a share from the observations when
  // the filter looks lost. Does nothing without observations.
  void update(std::span<const LandmarkObservation> observations, std::mt19937_64& rng);
  // Weighs particles by points seen on the painted lines (`points_mm`: on the carpet, in the robot frame) and
  // resamples when needed; never re-draws particles from them (lines alone are too ambiguous). Does nothing
  // without points or lines. `shake_sd_per_mm2` adds to the noise's range² term for this frame (a camera shaken
  // by the gait).
  void update_lines(std::span<const Eigen::Vector2d> points_mm, const LineMap& lines, std::mt19937_64& rng,
                    double shake_sd_per_mm2 = 0);

  PoseEstimate estimate() const;

  std::size_t size() const { return x_.size(); }
  world::Pose2D particle(std::size_t i) const { return {x_[i], y_[i], theta_[i]}; }
  double weight(std::size_t i) const { return weight_[i]; }
  // The share of particles the last update re-drew from observations (0 while the filter is confident).
  double last_reset_share() const { return last_reset_share_; }
  const ParticleFilterOptions& options() const { return options_; }

 private:
  double likelihood(std::size_t particle) const;  // of the prepared observations
  void resample(std::span<const LandmarkObservation> observations, double reset_share, std::mt19937_64& rng);
  // Normalises the weights; returns the effective sample share (1 / (N · Σ w²)). Uniform when all are zero.
  double normalise_weights();
  world::Pose2D draw_from_observations(std::span<const LandmarkObservation> observations, std::mt19937_64& rng);
  world::Pose2D draw_uniform(std::mt19937_64& rng);
  bool inside(double x, double y) const;
  void set_particle(std::size_t i, const world::Pose2D& pose);

  ParticleFilterOptions options_;
  // cos θ and sin θ are kept beside θ, so that neither step computes them per particle.
  std::vector<double> x_, y_, theta_, cos_, sin_, weight_;
  std::vector<double> next_x_, next_y_, next_theta_, next_cos_, next_sin_;  // resampling scratch
  struct PreparedObservation {
    double x, y, range, cos_bearing, sin_bearing, inv_range_var;
  };
  std::vector<PreparedObservation> prepared_;
  struct PreparedLinePoint {
    double x, y, inv_var;
  };
  std::vector<PreparedLinePoint> prepared_lines_;
  std::vector<double> log_likelihood_;  // per particle, scratch of update_lines
  double slow_average_ = 0, fast_average_ = 0;
  double last_reset_share_ = 0;
};

}  // namespace autocolor::localization
