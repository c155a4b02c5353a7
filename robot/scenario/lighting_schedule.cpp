#include "robot/scenario/lighting_schedule.hpp"

#include <stdexcept>
#include <string>

namespace autocolor::scenario {

LightingSchedule LightingSchedule::constant(const Lighting& lighting) {
  return LightingSchedule({LightingKeyframe{0.0, lighting, Transition::Step}});
}

LightingSchedule::LightingSchedule(std::vector<LightingKeyframe> keyframes) : keyframes_(std::move(keyframes)) {
  if (keyframes_.empty()) throw std::invalid_argument("lighting schedule: needs at least one keyframe");
  for (std::size_t i = 0; i < keyframes_.size(); ++i) {
    const LightingKeyframe& key = keyframes_[i];
    const std::string where = "lighting keyframe " + std::to_string(i);
    if (!(key.lighting.lux > 0)) throw std::invalid_argument(where + ": lux must be > 0");
    if (!(key.lighting.cct_k >= kMinCctK && key.lighting.cct_k <= kMaxCctK))
      throw std::invalid_argument(where + ": cct_k must lie in 1500..10000 K");
    if (i > 0 && !(key.time_s > keyframes_[i - 1].time_s))
      throw std::invalid_argument(where + ": time_s must be later than the keyframe before");
  }
}

Lighting LightingSchedule::at(double time_s) const {
  std::size_t next = 0;
  while (next < keyframes_.size() && keyframes_[next].time_s <= time_s) ++next;
  if (next == 0) return keyframes_.front().lighting;
  if (next == keyframes_.size()) return keyframes_.back().lighting;
  const LightingKeyframe& from = keyframes_[next - 1];
  const LightingKeyframe& to = keyframes_[next];
  if (to.transition == Transition::Step) return from.lighting;
  const double w = (time_s - from.time_s) / (to.time_s - from.time_s);
  const double mired = (1 - w) * 1e6 / from.lighting.cct_k + w * 1e6 / to.lighting.cct_k;
  return {(1 - w) * from.lighting.lux + w * to.lighting.lux, 1e6 / mired};
}

}  // namespace autocolor::scenario
