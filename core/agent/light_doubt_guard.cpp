#include "core/agent/light_doubt_guard.hpp"

namespace autocolor::agent {

void LightDoubtGuard::after_observe(const AdaptationStep& adapted, LocalizingRobot& localizer, std::mt19937_64& rng) {
  if (!adapted.test) return;
  const bool in_range = adapted.test->agreeing_tests == 0;
  if (in_range || adapted.test->acted) {
    localizer.set_observations_trusted(true);
    localizer.set_checkpoint();
  } else if (last_test_in_range_) {
    // The first test of a doubt: the light may have changed any time since the last one.
    localizer.return_to_checkpoint(rng);
    localizer.set_observations_trusted(false);
  }
  last_test_in_range_ = in_range;
}

}  // namespace autocolor::agent
