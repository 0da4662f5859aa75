// Puts a world's data into a physics world: terrain, obstacles, debris and the trees and rocks
// the vegetation rules placed. Above both world (the data) and physics (the bodies).
#pragma once

#include <vector>

#include "rcvsim/physics/physics_world.h"
#include "rcvsim/world/vegetation.h"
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

/// Adds a static collision body for every tree (its trunk) and rock; grass and bushes get none
/// (an invalid id in their place, so the result is indexed like `plants`).
std::vector<BodyId> addPlantBodies(PhysicsWorld& physics, const std::vector<Plant>& plants);

}  // namespace rcvsim
