// Test helper: a trainee at the keyboard of a window session (under Xvfb), driving a scenario's
// plan as a careful first-timer does or as a careless one does (tests/app/keyboard_walk_test.cpp
// says how each drives), through synthetic key events between frames.
#pragma once

#include <SDL.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>

#include "plan_driver.h"
#include "training_session.h"
#include "window_driver.h"

namespace rcvsim::test {

/// How a walk ended.
struct Walk {
  std::string result;
  double score = 0, time_s = 0;
  RunTally tally;
};

/// top speeds of the MV-3's gears (m/s, docs/physics.md's data sheet)
inline constexpr double kTopSpeed[] = {1.60, 0.70};
/// a careful driver keeps below this share of a speed limit in force
inline constexpr double kCarefulShare = 0.85;

/// The keys a driver holds, pressed and let go as its wish changes.
class Keys {
 public:
  void hold(SDL_Scancode code, bool down) {
    if (held_[code] == down) return;
    held_[code] = down;
    key(code, down);
  }
  void releaseAll() {
    for (auto& [code, down] : held_) hold(code, false);
  }

 private:
  std::map<SDL_Scancode, bool> held_;
};

// the tightest speed limit in force now (m/s); a big number when none is
inline double limitInForce(const SimSnapshot& snap) {
  double limit = 1e9;
  for (const ObjectiveSnapshot& o : snap.objectives)
    if (o.in_force && o.speed_limit_mps > 0) limit = std::min(limit, o.speed_limit_mps);
  return limit;
}

// one frame of the careful driver's keys for what the plan asks now
/// What a careful driver remembers from one frame to the next.
struct CarefulMemory {
  double gear_tap = -1;   ///< when G was last pressed (s)
  double last_speed = 0;  ///< the speed the last frame showed (m/s)
};

inline void carefulKeys(Keys& keys, const ControlFrame& wish, const SimSnapshot& snap,
                        CarefulMemory& memory) {
  const VehicleSnapshot& v = snap.vehicle;
  if (wish.gear != v.gear && snap.time > memory.gear_tap + 0.5) {
    tap(SDL_SCANCODE_G);
    memory.gear_tap = snap.time;
  }
  if (wish.buttons & kButtonTow) tap(SDL_SCANCODE_T);
  if (wish.buttons & kButtonCarry) tap(SDL_SCANCODE_E);
  const double pace = std::min(std::abs(wish.throttle) * kTopSpeed[int(v.gear)],
                               kCarefulShare * limitInForce(snap));
  // the speed two frames on if it keeps gaining as it did since the last frame (the throttle
  // takes about a frame to ramp down once let go): a driver eases off before the pace, and on a
  // slow machine, whose frames are far apart, earlier
  const double speed = v.ground_speed;
  const double gain = speed - std::exchange(memory.last_speed, speed);
  keys.hold(SDL_SCANCODE_W, wish.throttle > 0.05 && std::max(speed, speed + 2 * gain) < pace);
  keys.hold(SDL_SCANCODE_S, wish.throttle < -0.05 && std::max(-speed, -speed - 2 * gain) < pace);
  keys.hold(SDL_SCANCODE_A, wish.steering < -0.2);
  keys.hold(SDL_SCANCODE_D, wish.steering > 0.2);
}

// a careless driver's: W held flat out in the normal gear all the way, steering as the plan
// does, the plan's buttons pressed; it never slows, stops or changes gear
inline void carelessKeys(Keys& keys, const ControlFrame& wish) {
  if (wish.buttons & kButtonTow) tap(SDL_SCANCODE_T);
  if (wish.buttons & kButtonCarry) tap(SDL_SCANCODE_E);
  keys.hold(SDL_SCANCODE_W, true);
  keys.hold(SDL_SCANCODE_A, wish.steering < -0.2);
  keys.hold(SDL_SCANCODE_D, wish.steering > 0.2);
}

/// From the start of the drive to the end screen: the plan driven with the keys, carefully or
/// not; a careless driver past its plan stops after 20 s. The keys are let go at the end.
inline void driveToTheEnd(TrainingSession& s, PlanDriver& plan, bool careful) {
  Keys keys;
  CarefulMemory memory;
  double finished_at = -1;
  const double limit = s.scenario().sim.time_limit_s + 5;
  framesUntil(
      s,
      [&] {
        if (s.phase() != SessionPhase::Driving) return s.phase() == SessionPhase::Ended;
        const SimSnapshot snap = s.simulation().snapshot();
        const ControlFrame wish = plan.next(snap.vehicle.chassis, snap.time);
        if (careful) {
          carefulKeys(keys, wish, snap, memory);
        } else {
          carelessKeys(keys, wish);
          if (plan.finished() && finished_at < 0) finished_at = snap.time;
        }
        // past its plan a careless driver has done what it would: the run is stopped
        return !careful && finished_at >= 0 && snap.time > finished_at + 20;
      },
      limit);
  keys.releaseAll();
}

}  // namespace rcvsim::test
