// Internal to src/sim: the props of a run and what the vehicle does with them (the paper's
// section IV): breaking through, towing, carrying; and the objectives scored on them.
#pragma once

#include <deque>
#include <string>
#include <vector>

#include "rcvsim/core/event.h"
#include "rcvsim/core/snapshot.h"
#include "rcvsim/physics/fracture.h"
#include "rcvsim/physics/physics_world.h"
#include "rcvsim/scenario/simulation_def.h"
#include "rcvsim/sim/simulation.h"
#include "rcvsim/vehicle/tracked_vehicle.h"

namespace rcvsim {

/// Tuning of the interactions; the defaults are what the tests and scenarios assume.
struct InteractionSettings {
  double rope_length = 4.0;   ///< tow rope length (m)
  double reach = 3.0;         ///< a carried load is picked up this far around the footprint (m)
  double break_window = 0.1;  ///< impulses are summed over this long for a break (s)
  double blunt_share = 0.05;  ///< a hit through the hull counts this much of a spike hit
  double fragment_life_min = 4.0;  ///< shortest fragment lifetime (s)
  double fragment_life_max = 8.0;  ///< longest fragment lifetime (s)
  double impact_force = 40000.0;   ///< a vehicle contact above this force is an impact (N)
  double impact_gap = 0.5;         ///< impacts closer together than this count once (s)
};

/// The static bodies of the world, so an impact can say what was hit.
struct WorldBodyIds {
  BodyId terrain;                 ///< the heightfield
  std::vector<BodyId> obstacles;  ///< by ObstacleId
  std::vector<BodyId> plants;     ///< by PlantId; invalid for plants without a body
};

class Interactions {
 public:
  Interactions(PhysicsWorld& physics, TrackedVehicle& vehicle, const SimulationDef& def,
               const Heightfield& terrain, WorldBodyIds world, uint64_t seed,
               InteractionSettings settings = {});
  /// Acts on this step's tow and carry buttons.
  void beforeStep(const ControlFrame& control, double time, std::vector<Event>& events);
  /// Breaks, fragment lifetimes, the carried load, the rope.
  void afterStep(double time, double dt, std::vector<Event>& events);
  /// Forgets a body the stability guard took out of the world.
  void forget(BodyId body);
  /// Props (with their models), ropes and the tow and carry prompts.
  void fillSnapshot(SimSnapshot& out) const;
  /// What the tow and carry buttons would act on now.
  HoldSnapshot hold() const;
  /// A prop by name, or null.
  const PropState* prop(const std::string& name) const;
  /// The tow rope's state (zero length when there is none).
  RopeState rope() const;
  /// Every prop, by PropId.
  const std::vector<PropState>& props() const { return props_; }
  /// Where each whole prop is now (a broken one: where it broke), by PropId.
  std::vector<Vec3> propPositions() const;
  /// Whether the vehicle has touched each obstacle, by ObstacleId.
  const std::vector<bool>& obstaclesTouched() const { return obstacle_touched_; }
  /// Whether it carries or tows something now.
  bool carrying() const { return carried_ != nullptr; }
  bool towing() const { return towed_ != nullptr; }
  /// Every model file the props are drawn with, by MeshId.
  const std::vector<std::string>& meshes() const { return meshes_; }

 private:
  bool inReach(const Pose& pose, const Vec3& half_extents) const;
  PropState* propOfBody(BodyId id);
  const PropState* propOfBody(BodyId id) const;
  const PropState* towCandidate() const;
  const PropState* carryCandidate() const;
  Event refused(double time, Hold hold, Refusal why) const;
  Event impactEvent(const ContactImpulse& contact, bool vehicle_is_a, VehiclePart part,
                    double time) const;
  void shatter(PropState& prop, const Vec3& where, double energy, VehiclePart part, double time,
               std::vector<Event>& events);
  void toggleTow(std::vector<Event>& events, double time);
  void toggleCarry(std::vector<Event>& events, double time);
  bool setDown(std::vector<Event>& events, double time);
  void sumImpulses(double time, double dt, std::vector<Event>& events);
  void breakProps(double time, double dt, std::vector<Event>& events);
  void expireFragments(double time, std::vector<Event>& events);
  void carryAndTow(double time, std::vector<Event>& events);

  PhysicsWorld& physics_;
  TrackedVehicle& vehicle_;
  const Heightfield& terrain_;
  WorldBodyIds world_;
  InteractionSettings settings_;
  uint64_t seed_;
  std::vector<PropState> props_;
  std::vector<std::string> meshes_;
  RopeId rope_;
  PropState* towed_ = nullptr;
  PropState* carried_ = nullptr;
  bool rope_was_taut_ = false;
  double last_impact_time_ = -1e9;
  std::vector<bool> obstacle_touched_;
  // this step's summed contact impulses per prop: from the vehicle, from anything else
  std::vector<double> step_impulse_, world_impulse_;
  std::vector<Vec3> step_point_;
  std::vector<VehiclePart> step_part_;
};

}  // namespace rcvsim
