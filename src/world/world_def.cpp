#include "rcvsim/world/world_def.h"

namespace rcvsim {

WorldDef defaultWorld() {
  WorldDef world;
  // the autopilot's loop stays within ~12 m of the spawn, east and south of it; the training
  // obstacles stand to the west and north, in view of the cameras but out of its way
  auto obstacle = [&](ObstacleKind kind, double x, double y, double yaw_deg, Vec3 size) {
    ObstacleDef def;
    def.kind = kind;
    def.pose.position = Vec3(x, y, 0.0);
    def.pose.orientation = yawRotation(yaw_deg * M_PI / 180.0);
    def.size = size;
    world.obstacles.push_back(def);
  };
  obstacle(ObstacleKind::Step, -14.0, 14.0, 0.0, {3.0, 4.0, 0.2});
  obstacle(ObstacleKind::Ramp, -14.0, 4.0, 0.0, {4.0, 3.0, 0.8});
  for (int i = 0; i < 6; ++i)
    obstacle(ObstacleKind::Bar, -24.0 + 0.46 * i, -4.0, 0.0, {0.04, 3.0, 0.1});
  obstacle(ObstacleKind::Block, 6.0, 22.0, 0.0, {6.0, 0.3, 2.0});
  obstacle(ObstacleKind::Block, 22.0, 4.0, 90.0, {6.0, 0.3, 2.0});
  DebrisFieldDef rubble;
  rubble.count = 60;
  rubble.centre = Vec3(-6.0, -20.0, 0.0);
  rubble.radius = 3.0;
  world.debris.push_back(rubble);
  return world;
}

Result<Heightfield> buildTerrain(const TerrainDef& def) {
  if (def.heightmap_path)
    return loadHeightmapImage(*def.heightmap_path, def.heightmap_spacing, def.heightmap_min,
                              def.heightmap_max);
  return makeProceduralTerrain(def.procedural);
}

}  // namespace rcvsim
