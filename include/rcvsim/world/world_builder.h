// Puts a WorldDef's terrain, obstacles and debris into a physics world.
#pragma once

#include <vector>

#include "rcvsim/physics/physics_world.h"
#include "rcvsim/world/world_def.h"

namespace rcvsim {

/// The bodies a world was built from, by kind.
struct WorldBodies {
  BodyId terrain;                 ///< the heightfield
  std::vector<BodyId> obstacles;  ///< static obstacles, in def order
  std::vector<BodyId> debris;     ///< loose rubble pieces
};

/// Creates every body of `def` on `terrain` (the heightfield built from def.terrain).
WorldBodies buildWorld(PhysicsWorld& physics, const WorldDef& def, const Heightfield& terrain);

/// Adds one static obstacle standing on the ground at its pose.
BodyId addObstacle(PhysicsWorld& physics, const ObstacleDef& obstacle);

/// Scatters a debris field over the terrain; pieces start just above the ground and settle.
std::vector<BodyId> addDebrisField(PhysicsWorld& physics, const DebrisFieldDef& field,
                                   const Heightfield& terrain);

}  // namespace rcvsim
