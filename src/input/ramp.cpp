#include "rcvsim/input/ramp.h"

#include <algorithm>
#include <cmath>

namespace rcvsim {

namespace {
// Float steps of rise/N sum to a hair under 1; a nanosecond of slack makes the ramp land exactly.
constexpr double kTimeSlack = 1e-9;
}  // namespace

float Ramp::advance(int direction, double dt) {
  dt = std::max(dt, 0.0);
  const double target = direction > 0 ? 1.0 : (direction < 0 ? -1.0 : 0.0);
  if (target == 0.0 || value_ * target < 0.0) {
    // fall back to zero, and keep the rest of the step for rising the other way
    const double needed = std::abs(value_) * times_.fall_s;
    if (dt + kTimeSlack < needed) {
      value_ -= std::copysign(dt / times_.fall_s, value_);
      return value();
    }
    value_ = 0.0;
    dt = std::max(dt - needed, 0.0);
    if (target == 0.0) return value();
  }
  const double needed = (1.0 - std::abs(value_)) * times_.rise_s;
  if (dt + kTimeSlack < needed) {
    value_ += target * dt / times_.rise_s;
  } else {
    value_ = target;
  }
  return value();
}

float applyDeadZone(float raw, float dead_zone) {
  const float magnitude = std::min(std::abs(raw), 1.0f);
  if (magnitude <= dead_zone) return 0.0f;
  return std::copysign((magnitude - dead_zone) / (1.0f - dead_zone), raw);
}

}  // namespace rcvsim
