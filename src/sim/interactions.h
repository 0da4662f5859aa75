// Internal to src/sim: the props of a run and what the vehicle does with them (the paper's
// section IV): breaking through, towing, carrying; and the objectives scored on them.
#pragma once

#include <deque>
#include <string>
#include <vector>

#include "rcvsim/physics/fracture.h"
#include "rcvsim/physics/physics_world.h"
#include "rcvsim/scenario/simulation_def.h"
#include "rcvsim/sim/snapshot.h"
#include "rcvsim/vehicle/tracked_vehicle.h"

namespace rcvsim {

/// Tuning of the interactions; the defaults are what the tests and scenarios assume.
struct InteractionSettings {
  double rope_length = 4.0;        ///< tow rope length (m)
  double reach = 3.0;              ///< query volume margin around the vehicle (m)
  double break_window = 0.1;       ///< impulses are summed over this long for a break (s)
  double blunt_share = 0.05;       ///< a hit through the hull counts this much of a spike hit
  double fragment_life_min = 4.0;  ///< shortest fragment lifetime (s)
  double fragment_life_max = 8.0;  ///< longest fragment lifetime (s)
  double impact_force = 40000.0;   ///< a vehicle contact above this force is an impact (N)
};

/// One prop and its state in the run.
struct PropState {
  const PropDef* def = nullptr;                    ///< its definition
  BodyId body;                                     ///< its body while whole
  bool broken = false;                             ///< broken into fragments
  bool carried = false;                            ///< on the vehicle's deck
  bool towed = false;                              ///< on the tow rope
  bool hit = false;                                ///< the vehicle has touched it
  std::vector<Fragment> cells;                     ///< pre-computed fragments (breakables only)
  std::deque<std::pair<double, double>> impulses;  ///< effective impulse of the recent steps (N s)
  std::vector<std::pair<BodyId, double>> fragments;  ///< live fragments and their death time
};

class Interactions {
 public:
  Interactions(PhysicsWorld& physics, TrackedVehicle& vehicle, const SimulationDef& def,
               const Heightfield& terrain, BodyId terrain_body, uint64_t seed,
               InteractionSettings settings = {});
  /// Acts on this step's tow and carry buttons.
  void beforeStep(const ControlFrame& control, double time, std::vector<Event>& events);
  /// Breaks, fragment lifetimes, the carried load, the rope; scores the objectives.
  void afterStep(double time, double dt, std::vector<Event>& events);
  /// Ropes, objectives and the run's state.
  void fillSnapshot(SimSnapshot& out) const;
  /// A prop by name, or null.
  const PropState* prop(const std::string& name) const;
  /// The tow rope's state (zero length when there is none).
  RopeState rope() const;
  /// How the run stands.
  RunState runState() const { return run_state_; }

 private:
  std::vector<BodyId> inReach() const;
  PropState* propOfBody(BodyId id);
  void shatter(PropState& prop, const Vec3& where, double energy, double time,
               std::vector<Event>& events);
  void toggleTow(std::vector<Event>& events, double time);
  void toggleCarry(std::vector<Event>& events, double time);
  void scoreObjectives(double time, std::vector<Event>& events);

  PhysicsWorld& physics_;
  TrackedVehicle& vehicle_;
  const SimulationDef& def_;
  const Heightfield& terrain_;
  BodyId terrain_body_;
  InteractionSettings settings_;
  uint64_t seed_;
  std::vector<PropState> props_;
  RopeId rope_;
  PropState* towed_ = nullptr;
  PropState* carried_ = nullptr;
  bool rope_was_taut_ = false;
  double last_impact_time_ = -1e9;
  std::vector<ObjectiveSnapshot> objectives_;
  RunState run_state_ = RunState::Running;
  bool impacted_this_step_ = false;
};

}  // namespace rcvsim
