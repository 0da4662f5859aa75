// Value snapshots of a simulation step for views, sound and assessment: plain data and ids,
// no pointers into the simulation. Bodies name their shape and model by id (core/shape.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rcvsim/core/control_frame.h"
#include "rcvsim/core/event.h"
#include "rcvsim/core/ids.h"
#include "rcvsim/core/math.h"
#include "rcvsim/core/shape.h"

namespace rcvsim {

/// One body in one frame.
struct BodySnapshot {
  BodyId id;                           ///< the body, stable for its lifetime
  BodyRole role = BodyRole::Obstacle;  ///< what the body is
  ShapeId shape;                       ///< its collision shape (SceneModel::shape)
  MeshId mesh;                         ///< a prop's model (SceneModel::mesh); invalid: its shape
  Pose pose;                           ///< world pose
  bool awake = true;                   ///< false while the body sleeps
};

/// The vehicle's state in one frame.
struct VehicleSnapshot {
  Pose chassis;                    ///< chassis frame (x forward, z up), origin on the contact line
  std::vector<Pose> wheels;        ///< every wheel, left side first, front to back
  double left_track_speed = 0.0;   ///< surface speed of the left track (m/s, + forwards)
  double right_track_speed = 0.0;  ///< surface speed of the right track (m/s)
  double ground_speed = 0.0;       ///< chassis speed along its forward axis (m/s)
  Gear gear = Gear::Normal;        ///< engaged gear
  bool handbrake = false;          ///< handbrake state
  ControlFrame control;            ///< the control frame applied in the last step
};

/// A tow rope between the vehicle and a towed prop.
struct RopeSnapshot {
  Vec3 anchor_vehicle = Vec3::Zero();  ///< the vehicle's tow eye (world)
  Vec3 anchor_load = Vec3::Zero();     ///< the towed prop's anchor (world)
  double length = 0.0;                 ///< rope length (m); slack while the anchors are closer
  double tension = 0.0;                ///< pull (N), zero while slack
};

/// One dust or smoke sprite: a soft, camera-facing disc.
struct DustSnapshot {
  Vec3 position = Vec3::Zero();      ///< centre (world, m)
  double radius = 0.5;               ///< half the sprite's size (m)
  Vec3 colour = {0.55, 0.48, 0.38};  ///< linear RGB
  double opacity = 0.3;              ///< 0..1 at the centre; the edge fades to 0
};

/// One objective's standing.
struct ObjectiveSnapshot {
  std::string description;  ///< what the trainee is asked
  bool done = false;        ///< met (for limits such as max speed: not yet broken at the end)
  bool failed = false;      ///< failed for good
};

/// Everything a view needs for one frame; copied out of the simulation after a step.
struct SimSnapshot {
  double time = 0.0;                 ///< simulation time (s)
  uint64_t step = 0;                 ///< steps taken
  VehicleSnapshot vehicle;           ///< the vehicle
  std::vector<BodySnapshot> bodies;  ///< every body except the terrain and the vehicle's own
  std::vector<RopeSnapshot> ropes;   ///< tow ropes in use
  std::vector<DustSnapshot> dust;    ///< dust and smoke sprites, oldest first
  std::vector<ObjectiveSnapshot> objectives;  ///< the scenario's objectives, in file order
  RunState run_state = RunState::Running;     ///< how the run stands
};

}  // namespace rcvsim
