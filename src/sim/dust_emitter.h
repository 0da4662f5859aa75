// Internal to src/sim: dust thrown up by the tracks and smoke puffs of breaks (the paper's
// sections IV and VI). Sprites only: they never touch the physics, so they cannot change a run.
#pragma once

#include <span>
#include <vector>

#include "rcvsim/core/random.h"
#include "rcvsim/core/snapshot.h"
#include "rcvsim/physics/physics_world.h"
#include "rcvsim/scenario/simulation_def.h"
#include "rcvsim/vehicle/tracked_vehicle.h"

namespace rcvsim {

class DustEmitter {
 public:
  DustEmitter(const SimulationDef& def, uint64_t seed);
  /// Emits, moves, grows, fades and retires sprites for one step; `events` are the step's.
  void step(const TrackedVehicle& vehicle, const PhysicsWorld& physics, double dt,
            std::span<const Event> events);
  /// The live sprites.
  void fillSnapshot(SimSnapshot& out) const;
  /// Sprites emitted by the tracks so far.
  uint64_t emitted() const { return emitted_; }

 private:
  struct Sprite {
    Vec3 position, velocity, colour;
    double radius, growth, opacity, age, lifetime;
  };
  void puff(const Vec3& at, const Vec3& colour, int count);

  const SimulationDef& def_;
  SplitMix64 rng_;
  std::vector<Sprite> sprites_;
  uint64_t emitted_ = 0;
};

}  // namespace rcvsim
