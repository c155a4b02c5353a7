#pragma once
// How the light over the field changes with time: keyframes of illuminance and color temperature.

#include <vector>

namespace autocolor::scenario {

struct Lighting {
  double lux = 1000;    // illuminance on the carpet
  double cct_k = 3500;  // correlated color temperature of the (Planckian) illuminant
};

// How a keyframe is reached from the one before it.
enum class Transition {
  Step,  // the previous light holds until `time_s`, then this one starts at once
  Ramp,  // the light moves linearly from the previous keyframe (at its time) to this one (at `time_s`)
};

struct LightingKeyframe {
  double time_s = 0;
  Lighting lighting;
  Transition transition = Transition::Step;
};

// Keyframes in increasing time; before the first the first holds, after the last the last holds.
// Lux is interpolated linearly, color temperature linearly in mired (1e6 / K), which is how it is perceived.
class LightingSchedule {
 public:
  static LightingSchedule constant(const Lighting& lighting);
  // Throws std::invalid_argument when empty, not increasing in time, or lux <= 0 / cct outside 1500..10000 K.
  explicit LightingSchedule(std::vector<LightingKeyframe> keyframes);

  Lighting at(double time_s) const;
  const std::vector<LightingKeyframe>& keyframes() const { return keyframes_; }

 private:
  std::vector<LightingKeyframe> keyframes_;
};

inline constexpr double kMinCctK = 1500, kMaxCctK = 10000;

}  // namespace autocolor::scenario
