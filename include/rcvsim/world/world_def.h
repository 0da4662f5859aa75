// What a world is made of: terrain, static obstacles and loose debris.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rcvsim/core/math.h"
#include "rcvsim/world/terrain.h"

namespace rcvsim {

/// Static obstacle shapes used for training and the experiments.
enum class ObstacleKind {
  Step,   ///< a box whose top is a level step (size: length along x, width, height)
  Bar,    ///< a thin tall bar lying across the path (size: thickness, length, height)
  Ramp,   ///< a wedge rising along its local +x (size: run, width, rise)
  Block,  ///< a plain box (walls, kerbs)
};

/// One static obstacle; its pose puts the centre of its footprint on the ground.
struct ObstacleDef {
  ObstacleKind kind = ObstacleKind::Block;  ///< shape
  Pose pose;                                ///< footprint centre at the base, yaw about z
  Vec3 size = {1.0, 1.0, 1.0};              ///< see ObstacleKind (m)
  double friction = 0.8;                    ///< surface friction
  std::string name;                         ///< how objectives name it; may be empty
  std::vector<std::string> tags;            ///< words objectives and criteria pick it by
};

/// A pile of loose convex rubble scattered over a disc.
struct DebrisFieldDef {
  int count = 300;             ///< number of pieces
  Vec3 centre = Vec3::Zero();  ///< centre of the pile (z ignored: dropped onto the ground)
  double radius = 4.0;         ///< radius of the disc the pieces are scattered over (m)
  double min_size = 0.1;       ///< smallest piece extent (m)
  double max_size = 0.5;       ///< largest piece extent (m)
  double density = 1800.0;     ///< kg/m^3 (broken concrete)
  int hull_points = 8;         ///< points per convex piece; few points keep contacts cheap
  double spacing = 1.05;       ///< grid cell per piece, in largest piece sizes (>1 leaves gaps)
  int max_layers = 8;          ///< pieces beyond this many full layers are not placed
  uint64_t seed = 7;           ///< shapes and placement
};

/// Where the terrain comes from.
struct TerrainDef {
  std::optional<std::string> heightmap_path;  ///< PNG heightmap; when empty `procedural` is used
  double heightmap_spacing = 0.5;             ///< metres between heightmap pixels
  double heightmap_min = 0.0;                 ///< height of black (m)
  double heightmap_max = 4.0;                 ///< height of white (m)
  ProceduralTerrainDef procedural;            ///< used when there is no heightmap
  double friction = 0.8;                      ///< ground friction (rubber on soil)
};

/// A complete world.
struct WorldDef {
  TerrainDef terrain;                  ///< ground
  std::vector<ObstacleDef> obstacles;  ///< static obstacles
  std::vector<DebrisFieldDef> debris;  ///< loose rubble
};

/// The default training world: rolling terrain around a level yard with a step, a ramp, a bar
/// field and a rubble pile, leaving open ground north-east of the spawn for the autopilot.
WorldDef defaultWorld();

/// Builds the heightfield a terrain def describes.
Result<Heightfield> buildTerrain(const TerrainDef& def);

}  // namespace rcvsim
