// The headless simulation: a fixed-step world driven only by control frames.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "rcvsim/core/control_frame.h"
#include "rcvsim/core/event.h"
#include "rcvsim/core/result.h"
#include "rcvsim/physics/physics_world.h"
#include "rcvsim/scenario/simulation_def.h"
#include "rcvsim/sim/snapshot.h"
#include "rcvsim/vehicle/vehicle_settings.h"
#include "rcvsim/world/heightfield.h"
#include "rcvsim/world/vegetation.h"

namespace rcvsim {

class TrackedVehicle;
struct PropState;

/// Runs the world one fixed step at a time. Not copyable; one per session.
class Simulation {
 public:
  /// Builds the terrain the def describes, then the simulation; fails on a bad heightmap.
  static Result<std::unique_ptr<Simulation>> create(const SimulationDef& def);
  /// Builds a simulation on an already built terrain.
  Simulation(const SimulationDef& def, Heightfield terrain);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Advances one fixed step with this control frame.
  void step(const ControlFrame& control);
  /// Seconds per step.
  double stepSeconds() const { return 1.0 / def_.step_hz; }
  /// Simulation time (s).
  double time() const;
  /// Steps taken since start.
  uint64_t stepCount() const { return step_count_; }
  /// Hash over every body's transform and velocity, bit-exact.
  uint64_t stateHash() const;
  /// Copy of the state for views; events since the last call are moved into it.
  SimSnapshot snapshot();
  /// Events since the last snapshot() or takeEvents().
  std::vector<Event> takeEvents();
  /// The heightfield the terrain was built from.
  const Heightfield& terrain() const { return terrain_; }
  /// The plants and rocks the surface layers grew (trees and rocks have collision bodies).
  const std::vector<Plant>& plants() const { return plants_; }
  /// The definition this simulation was built from.
  const SimulationDef& def() const { return def_; }
  /// The vehicle rig (for tests and instrumentation).
  TrackedVehicle& vehicle() { return *vehicle_; }
  const TrackedVehicle& vehicle() const { return *vehicle_; }
  /// Distance the chassis has travelled over the ground so far (m).
  double distanceTravelled() const { return distance_m_; }
  /// The physics world (for tests, benchmarks and instrumentation).
  PhysicsWorld& physics();
  /// How the scenario's objectives stand.
  RunState runState() const;
  /// A prop's state by name (null when there is none); see src/sim/interactions.h.
  const PropState* prop(const std::string& name) const;
  /// Dust sprites the tracks have thrown up so far.
  uint64_t dustEmitted() const;
  /// The tow rope (zero length while none is tied).
  RopeState rope() const;
  /// Number of stability resets so far.
  int stabilityResets() const { return stability_resets_; }

 private:
  struct Impl;
  SimulationDef def_;
  Heightfield terrain_;
  std::vector<Plant> plants_;
  std::unique_ptr<Impl> impl_;
  std::unique_ptr<TrackedVehicle> vehicle_;
  uint64_t step_count_ = 0;
  double distance_m_ = 0.0;
  int stability_resets_ = 0;
};

}  // namespace rcvsim
