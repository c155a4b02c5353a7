#include "core/localization/particle_filter.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/localization/internal/fast_atan2.hpp"
#include "core/localization/internal/random.hpp"
#include "core/localization/internal/small_angle.hpp"

namespace autocolor::localization {

namespace {
constexpr std::size_t kMaxObservations = 32;  // per update; more than the field has landmarks
constexpr int kResetAttempts = 8;             // draws landing off the field are retried this often
}  // namespace

bool ParticleFilterOptions::is_valid(std::string* error) const {
  auto fail = [error](const char* message) {
    if (error) *error = message;
    return false;
  };
  if (particle_count < 2) return fail("particle_count must be at least 2");
  if (!(sensor.range_relative >= 0) || !(sensor.range_floor_mm > 0)) return fail("range noise must be positive");
  if (!(sensor.bearing_rad > 0)) return fail("bearing noise must be positive");
  if (!(sensor.outlier_share >= 0 && sensor.outlier_share < 1)) return fail("outlier_share must lie in [0, 1)");
  if (!(slow_rate > 0 && slow_rate < fast_rate && fast_rate <= 1))
    return fail("need 0 < slow_rate < fast_rate <= 1");
  if (!(max_reset_share >= 0 && max_reset_share <= 1)) return fail("max_reset_share must lie in [0, 1]");
  if (!(reset_below_ratio > 0 && reset_below_ratio <= 1)) return fail("reset_below_ratio must lie in (0, 1]");
  if (!(half_length_mm > 0 && half_width_mm > 0)) return fail("field half sizes must be positive");
  if (!(lines.distance_floor_mm > 0 && lines.distance_relative >= 0 && lines.distance_per_mm2 >= 0))
    return fail("line distance noise must be positive");
  if (!(lines.outlier_share > 0 && lines.outlier_share < 1)) return fail("line outlier_share must lie in (0, 1)");
  if (!(lines.effective_points > 0) || lines.max_points < 1 || !(lines.max_range_mm > 0))
    return fail("line effective_points, max_points and max_range_mm must be positive");
  return true;
}

ParticleFilter::ParticleFilter(const ParticleFilterOptions& options) : options_(options) {
  std::string error;
  if (!options_.is_valid(&error)) throw std::invalid_argument("ParticleFilterOptions: " + error);
  const std::size_t n = options_.particle_count;
  for (auto* values : {&x_, &y_, &theta_, &sin_, &next_x_, &next_y_, &next_theta_, &next_cos_, &next_sin_})
    values->assign(n, 0.0);
  cos_.assign(n, 1.0);
  weight_.assign(n, 1.0 / static_cast<double>(n));
  prepared_.reserve(kMaxObservations);
  prepared_lines_.reserve(options_.lines.max_points);
  log_likelihood_.assign(n, 0.0);
}

void ParticleFilter::set_particle(std::size_t i, const world::Pose2D& pose) {
  x_[i] = pose.x;
  y_[i] = pose.y;
  theta_[i] = world::normalize_angle(pose.theta);
  cos_[i] = std::cos(theta_[i]);
  sin_[i] = std::sin(theta_[i]);
  weight_[i] = 1.0 / static_cast<double>(size());
}

bool ParticleFilter::inside(double x, double y) const {
  return std::abs(x) <= options_.half_length_mm && std::abs(y) <= options_.half_width_mm;
}

void ParticleFilter::reset(const world::Pose2D& start, const Eigen::Vector3d& sd, std::mt19937_64& rng) {
  internal::NormalSampler normal;
  for (std::size_t i = 0; i < size(); ++i) {
    const double x = start.x + sd.x() * normal(rng);
    const double y = start.y + sd.y() * normal(rng);
    set_particle(i, {x, y, start.theta + sd.z() * normal(rng)});
  }
  slow_average_ = fast_average_ = 0;
  last_reset_share_ = 0;
}

world::Pose2D ParticleFilter::draw_uniform(std::mt19937_64& rng) {
  return {(2 * internal::uniform01(rng) - 1) * options_.half_length_mm,
          (2 * internal::uniform01(rng) - 1) * options_.half_width_mm,
          (2 * internal::uniform01(rng) - 1) * std::numbers::pi};
}

void ParticleFilter::reset_uniform(std::mt19937_64& rng) {
  for (std::size_t i = 0; i < size(); ++i) set_particle(i, draw_uniform(rng));
  slow_average_ = fast_average_ = 0;
  last_reset_share_ = 0;
}

void ParticleFilter::predict(const world::Pose2D& odometry, std::mt19937_64& rng) {
  const MotionNoise& noise = options_.motion;
  const double travelled = std::hypot(odometry.x, odometry.y), turned = std::abs(odometry.theta);
  const double translation_sd =
      noise.translation_floor_mm + noise.translation_per_mm * travelled + noise.translation_per_rad * turned;
  const double rotation_sd = noise.rotation_floor_rad + noise.rotation_per_rad * turned + noise.rotation_per_mm * travelled;
  internal::NormalSampler normal;
  for (std::size_t i = 0; i < size(); ++i) {
    const double dx = odometry.x + translation_sd * normal(rng);
    const double dy = odometry.y + translation_sd * normal(rng);
    const double dtheta = odometry.theta + rotation_sd * normal(rng);
    const double c = cos_[i], s = sin_[i];
    x_[i] += c * dx - s * dy;
    y_[i] += s * dx + c * dy;
    theta_[i] = world::normalize_angle(theta_[i] + dtheta);
    // Rotate (cos θ, sin θ) by dθ instead of computing them anew; one Newton step keeps the pair on the unit circle.
    const internal::SinCos turn = internal::small_angle_sincos(dtheta);
    const double rotated_c = c * turn.cos - s * turn.sin, rotated_s = s * turn.cos + c * turn.sin;
    const double unit = 0.5 * (3.0 - (rotated_c * rotated_c + rotated_s * rotated_s));
    cos_[i] = rotated_c * unit;
    sin_[i] = rotated_s * unit;
  }
}

double ParticleFilter::likelihood(std::size_t i) const {
  const double c = cos_[i], s = sin_[i];
  const double inv_bearing_var = 1.0 / (options_.sensor.bearing_rad * options_.sensor.bearing_rad);
  const double outlier = options_.sensor.outlier_share;
  double product = 1.0;
  for (const PreparedObservation& o : prepared_) {
    const double dx = o.x - x_[i], dy = o.y - y_[i];
    const double expected_range = std::sqrt(dx * dx + dy * dy);
    // The landmark's direction in this particle's frame against the observed direction: their angle apart.
    const double ahead = c * dx + s * dy, left = -s * dx + c * dy;
    const double bearing_error =
        internal::fast_atan2(left * o.cos_bearing - ahead * o.sin_bearing, ahead * o.cos_bearing + left * o.sin_bearing);
    const double range_error = expected_range - o.range;
    const double mahalanobis =
        range_error * range_error * o.inv_range_var + bearing_error * bearing_error * inv_bearing_var;
    product *= (1.0 - outlier) * std::exp(-0.5 * mahalanobis) + outlier;
  }
  return product;
}

void ParticleFilter::update(std::span<const LandmarkObservation> observations, std::mt19937_64& rng) {
  last_reset_share_ = 0;
  if (observations.empty()) return;
  if (observations.size() > kMaxObservations) observations = observations.first(kMaxObservations);
  prepared_.clear();
  for (const LandmarkObservation& o : observations) {
    const double range_sd =
        options_.sensor.range_floor_mm + options_.sensor.range_relative * o.range_mm + o.extra_range_sd_mm;
    prepared_.push_back({o.landmark_mm.x(), o.landmark_mm.y(), o.range_mm, std::cos(o.bearing_rad),
                         std::sin(o.bearing_rad), 1.0 / (range_sd * range_sd)});
  }
  double weighted_likelihood = 0;
  for (std::size_t i = 0; i < size(); ++i) {
    const double l = likelihood(i);
    weighted_likelihood += weight_[i] * l;  // prior weights sum to one
    weight_[i] *= l;
  }
  // Per-observation average likelihood, so that frames seeing more landmarks compare with those seeing fewer.
  const double average = std::pow(weighted_likelihood, 1.0 / static_cast<double>(observations.size()));
  if (slow_average_ <= 0) slow_average_ = fast_average_ = average;
  slow_average_ += options_.slow_rate * (average - slow_average_);
  fast_average_ += options_.fast_rate * (average - fast_average_);
  const double reset_share =
      std::clamp(1.0 - fast_average_ / (options_.reset_below_ratio * slow_average_), 0.0, options_.max_reset_share);

  const double effective_share = normalise_weights();
  const auto resets = static_cast<std::size_t>(reset_share * static_cast<double>(size()));
  if (effective_share < options_.resample_below_effective_share || resets > 0)
    resample(observations, reset_share, rng);
}

double ParticleFilter::normalise_weights() {
  double total = 0;
  for (double w : weight_) total += w;
  double squared_sum = 0;
  if (total > 0) {
    for (double& w : weight_) {
      w /= total;
      squared_sum += w * w;
    }
  } else {
    std::fill(weight_.begin(), weight_.end(), 1.0 / static_cast<double>(size()));
    squared_sum = 1.0 / static_cast<double>(size());
  }
  return 1.0 / (squared_sum * static_cast<double>(size()));
}

void ParticleFilter::update_lines(std::span<const Eigen::Vector2d> points_mm, const LineMap& lines,
                                  std::mt19937_64& rng, double shake_sd_per_mm2) {
  last_reset_share_ = 0;
  if (lines.empty()) return;
  const LineSensorNoise& noise = options_.lines;
  prepared_lines_.clear();
  std::size_t in_range = 0;
  for (const Eigen::Vector2d& point : points_mm) in_range += point.norm() <= noise.max_range_mm;
  if (in_range == 0) return;
  // Every k-th point in range, so that at most max_points remain spread over the frame.
  const std::size_t stride = (in_range + noise.max_points - 1) / noise.max_points;
  std::size_t seen = 0;
  for (const Eigen::Vector2d& point : points_mm) {
    const double range = point.norm();
    if (range > noise.max_range_mm || seen++ % stride != 0) continue;
    const double sd = noise.distance_floor_mm + noise.distance_relative * range +
                      (noise.distance_per_mm2 + shake_sd_per_mm2) * range * range;
    prepared_lines_.push_back({point.x(), point.y(), 1.0 / (sd * sd)});
  }
  const double scale = std::min(1.0, noise.effective_points / static_cast<double>(prepared_lines_.size()));
  const double log_outlier = std::log(noise.outlier_share);
  double best = -INFINITY;
  for (std::size_t i = 0; i < size(); ++i) {
    const double c = cos_[i], s = sin_[i];
    double sum = 0;
    for (const PreparedLinePoint& p : prepared_lines_) {
      const double d = lines.distance_mm(x_[i] + c * p.x - s * p.y, y_[i] + s * p.x + c * p.y);
      sum += std::log((1.0 - noise.outlier_share) * std::exp(-0.5 * d * d * p.inv_var) + noise.outlier_share) - log_outlier;
    }
    log_likelihood_[i] = scale * sum;
    best = std::max(best, log_likelihood_[i]);
  }
  for (std::size_t i = 0; i < size(); ++i) weight_[i] *= std::exp(log_likelihood_[i] - best);
  if (normalise_weights() < options_.resample_below_effective_share) resample({}, 0, rng);
}

void ParticleFilter::resample(std::span<const LandmarkObservation> observations, double reset_share,
                              std::mt19937_64& rng) {
  const std::size_t n = size();
  const auto resets = static_cast<std::size_t>(reset_share * static_cast<double>(n));
  const std::size_t kept = n - resets;
  // Low-variance (systematic) resampling: one random offset, `kept` evenly spaced pointers into the weights.
  const double step = 1.0 / static_cast<double>(kept);
  double pointer = internal::uniform01(rng) * step, cumulative = weight_[0];
  std::size_t source = 0;
  for (std::size_t k = 0; k < kept; ++k) {
    while (pointer > cumulative && source + 1 < n) cumulative += weight_[++source];
    next_x_[k] = x_[source];
    next_y_[k] = y_[source];
    next_theta_[k] = theta_[source];
    next_cos_[k] = cos_[source];
    next_sin_[k] = sin_[source];
    pointer += step;
  }
  for (std::size_t k = kept; k < n; ++k) {
    const world::Pose2D pose = draw_from_observations(observations, rng);
    next_x_[k] = pose.x;
    next_y_[k] = pose.y;
    next_theta_[k] = pose.theta;
    next_cos_[k] = std::cos(pose.theta);
    next_sin_[k] = std::sin(pose.theta);
  }
  x_.swap(next_x_);
  y_.swap(next_y_);
  theta_.swap(next_theta_);
  cos_.swap(next_cos_);
  sin_.swap(next_sin_);
  std::fill(weight_.begin(), weight_.end(), 1.0 / static_cast<double>(n));
  last_reset_share_ = static_cast<double>(resets) / static_cast<double>(n);
}

world::Pose2D ParticleFilter::draw_from_observations(std::span<const LandmarkObservation> observations,
                                                     std::mt19937_64& rng) {
  internal::NormalSampler normal;
  auto noisy_range = [&](const LandmarkObservation& o) {
    return o.range_mm * (1.0 + options_.reset_sd_range_relative * normal(rng));
  };
  auto noisy_bearing = [&](const LandmarkObservation& o) {
    return o.bearing_rad + options_.reset_sd_bearing_rad * normal(rng);
  };
  auto pick = [&]() -> std::size_t {
    return std::min(observations.size() - 1,
                    static_cast<std::size_t>(internal::uniform01(rng) * static_cast<double>(observations.size())));
  };
  for (int attempt = 0; attempt < kResetAttempts; ++attempt) {
    const LandmarkObservation& first = observations[pick()];
    const LandmarkObservation& second = observations[pick()];
    Eigen::Vector2d position;
    const double r1 = noisy_range(first), b1 = noisy_bearing(first);
    const double separation = (second.landmark_mm - first.landmark_mm).norm();
    if (separation > 1.0) {
      // Two landmarks: where the two range circles cross, on the side that puts the second one at the
      // observed bearing difference.
      const double r2 = noisy_range(second), b2 = noisy_bearing(second);
      const double along = (r1 * r1 - r2 * r2 + separation * separation) / (2 * separation);
      const double across_squared = r1 * r1 - along * along;
      if (across_squared < 0) continue;
      const Eigen::Vector2d unit = (second.landmark_mm - first.landmark_mm) / separation;
      const Eigen::Vector2d normal_dir(-unit.y(), unit.x());
      const Eigen::Vector2d base = first.landmark_mm + along * unit;
      const double across = std::sqrt(across_squared);
      // Seen from the robot, the second landmark lies left of the first when b2 > b1.
      const bool second_left = world::normalize_angle(b2 - b1) > 0;
      const Eigen::Vector2d candidate = base + across * normal_dir;
      const Eigen::Vector2d to_first = first.landmark_mm - candidate, to_second = second.landmark_mm - candidate;
      const bool candidate_second_left = to_first.x() * to_second.y() - to_first.y() * to_second.x() > 0;
      position = candidate_second_left == second_left ? candidate : base - across * normal_dir;
    } else {
      // One landmark: anywhere on its range circle.
      const double around = (2 * internal::uniform01(rng) - 1) * std::numbers::pi;
      position = first.landmark_mm - r1 * Eigen::Vector2d(std::cos(around), std::sin(around));
    }
    if (!inside(position.x(), position.y())) continue;
    const Eigen::Vector2d to_first = first.landmark_mm - position;
    return {position.x(), position.y(), world::normalize_angle(std::atan2(to_first.y(), to_first.x()) - b1)};
  }
  return draw_uniform(rng);
}

PoseEstimate ParticleFilter::estimate() const {
  PoseEstimate result;
  double mean_x = 0, mean_y = 0, sum_cos = 0, sum_sin = 0;
  for (std::size_t i = 0; i < size(); ++i) {
    mean_x += weight_[i] * x_[i];
    mean_y += weight_[i] * y_[i];
    sum_cos += weight_[i] * cos_[i];
    sum_sin += weight_[i] * sin_[i];
  }
  result.mean = {mean_x, mean_y, std::atan2(sum_sin, sum_cos)};
  for (std::size_t i = 0; i < size(); ++i) {
    const Eigen::Vector3d d(x_[i] - mean_x, y_[i] - mean_y, world::normalize_angle(theta_[i] - result.mean.theta));
    result.covariance += weight_[i] * d * d.transpose();
  }
  return result;
}

}  // namespace autocolor::localization
