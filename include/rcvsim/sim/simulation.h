// The headless simulation: a fixed-step world driven only by control frames.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "rcvsim/core/control_frame.h"
#include "rcvsim/core/event.h"
#include "rcvsim/core/instructor.h"
#include "rcvsim/core/progress.h"
#include "rcvsim/core/result.h"
#include "rcvsim/core/shape.h"
#include "rcvsim/core/snapshot.h"
#include "rcvsim/physics/fracture.h"
#include "rcvsim/physics/physics_world.h"
#include "rcvsim/scenario/simulation_def.h"
#include "rcvsim/vehicle/vehicle_settings.h"
#include "rcvsim/world/terrain.h"
#include "rcvsim/world/vegetation.h"

namespace rcvsim {

class TrackedVehicle;

/// One prop and its state in the run.
struct PropState {
  PropId id;                                       ///< its place in the scenario's props
  const PropDef* def = nullptr;                    ///< its definition (the run's own copy)
  BodyId body;                                     ///< its body while whole
  MeshId mesh;                                     ///< the model it is drawn with
  bool broken = false;                             ///< broken into fragments
  bool lost = false;                               ///< taken out by the stability guard
  bool carried = false;                            ///< on the vehicle's deck
  bool was_carried = false;                        ///< has been on the deck
  bool towed = false;                              ///< on the tow rope
  bool hit = false;                                ///< the vehicle has touched it
  std::vector<Fragment> cells;                     ///< pre-computed fragments (breakables only)
  std::vector<ShapeId> cell_shapes;                ///< their registered shapes
  std::deque<std::pair<double, double>> impulses;  ///< effective impulse of the recent steps (N s)
  std::vector<std::pair<BodyId, double>> fragments;  ///< live fragments and their death time
};

struct BuildCost;

/// Runs the world one fixed step at a time. Not copyable; one per session.
class Simulation {
 public:
  /// Builds the terrain the def describes, then the simulation; fails on a bad heightmap or a
  /// def out of range (it is checked here, whether it came from a file or from code).
  /// `progress`, when given, hears each stage as it starts, with the estimated share done.
  static Result<std::unique_ptr<Simulation>> create(const SimulationDef& def,
                                                    const BuildProgress& progress = {});
  /// Builds a simulation on an already built terrain.
  static Result<std::unique_ptr<Simulation>> create(const SimulationDef& def, Heightfield terrain,
                                                    const BuildProgress& progress = {});
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Advances one fixed step with the operator's control frame (which crosses the radio link,
  /// when the scenario has one, before the vehicle gets it).
  void step(const ControlFrame& control);
  /// An instructor's command, applied at the start of the next step with its event.
  void command(const InstructorCommand& command);
  /// The events of the last step, valid until the next step.
  std::span<const Event> events() const { return events_; }
  /// Seconds per step.
  double stepSeconds() const { return 1.0 / def_.step_hz; }
  /// Simulation time (s).
  double time() const;
  /// Steps taken since start.
  uint64_t stepCount() const { return step_count_; }
  /// Hash over every body's transform and velocity, bit-exact.
  uint64_t stateHash() const;
  /// A copy of the state for views.
  SimSnapshot snapshot() const;
  /// Every shape and model a snapshot's bodies may name; fixed once the simulation is built.
  const SceneModel& model() const { return model_; }
  /// The heightfield the terrain was built from.
  const Heightfield& terrain() const { return terrain_; }
  /// The plants and rocks the surface layers grew (trees and rocks have collision bodies).
  const std::vector<Plant>& plants() const { return plants_; }
  /// The definition this simulation was built from.
  const SimulationDef& def() const { return def_; }
  /// The vehicle rig.
  const TrackedVehicle& vehicle() const { return *vehicle_; }
  /// The physics world, read-only (for tests, benchmarks and instrumentation).
  const PhysicsWorld& physics() const;
  /// Sets a body's velocity from outside: a disturbance (tests of the stability guard).
  void disturb(BodyId body, const Vec3& velocity);
  /// Distance the chassis has travelled over the ground so far (m).
  double distanceTravelled() const { return distance_m_; }
  /// How the scenario's objectives stand.
  RunState runState() const;
  /// Every objective as the snapshot shows it, without the rest of a snapshot (bodies, dust).
  std::vector<ObjectiveSnapshot> objectives() const;
  /// A prop's state by name (null when there is none).
  const PropState* prop(const std::string& name) const;
  /// What the tow and carry buttons would act on now, as the snapshot shows it, without the
  /// rest of a snapshot.
  HoldSnapshot hold() const;
  /// Dust sprites the tracks have thrown up so far.
  uint64_t dustEmitted() const;
  /// The tow rope (zero length while none is tied).
  RopeState rope() const;
  /// Number of stability resets so far.
  int stabilityResets() const { return stability_resets_; }
  /// Number of times the operator put the vehicle back (kButtonResetVehicle).
  int operatorResets() const { return operator_resets_; }

 private:
  struct Impl;
  Simulation(const SimulationDef& def, Heightfield terrain);
  Status build(const BuildProgress& progress, const BuildCost& cost);
  void applyCommands(double now);
  ControlFrame acrossTheLink(const ControlFrame& sent, double now);
  bool guardStability(const Pose& before);
  bool onTheGround(const Pose& chassis) const;
  std::optional<Pose> clearPoseNear(const Pose& pose) const;
  void resetVehicle();
  void resetToSafePose(double now, EventSource source);
  struct ObjectiveInputs objectiveInputs(double dt, const std::vector<Vec3>& positions) const;

  SimulationDef def_;
  Heightfield terrain_;
  std::vector<Plant> plants_;
  std::unique_ptr<Impl> impl_;
  std::unique_ptr<TrackedVehicle> vehicle_;
  SceneModel model_;
  std::vector<Event> events_;
  uint64_t step_count_ = 0;
  double distance_m_ = 0.0;
  int stability_resets_ = 0;
  int operator_resets_ = 0;
};

/// `pose`'s place and heading on `terrain`: the chassis' up along the slope under its road wheels
/// (a plane fitted through the ground under them), lowered or lifted until the wheel nearest the
/// ground clears it by kSpawnClearance. The simulation spawns and resets the vehicle so.
Pose poseOnGround(const TrackedVehicleSettings& vehicle, const Heightfield& terrain,
                  const Pose& pose);
/// How far the wheel nearest the ground starts above it (m).
inline constexpr double kSpawnClearance = 0.01;

/// Checks what a simulation needs of its def (rates, limits, spawn); one error per bad field.
std::vector<Error> validateSimulationDef(const SimulationDef& def);

/// The event as a line for people ("spike hit wall `glass_panel`"), with the names the
/// scenario gives its props and objectives.
std::string describeEvent(const Event& event, const SimulationDef& def);

}  // namespace rcvsim
