// Surface layers painted over the terrain: what the ground is at each point, how it looks, how
// it grips, what dust it throws up and what grows on it.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "rcvsim/core/math.h"

namespace rcvsim {

/// A circle on the ground.
struct Zone {
  double x = 0.0;       ///< centre (m)
  double y = 0.0;       ///< centre (m)
  double radius = 3.0;  ///< radius (m)
};

/// What a surface layer is made of; sets its defaults and what can stand on it.
enum class GroundKind { Grass, Dirt, Gravel, Sand, Concrete, Asphalt };

/// Things placed on the ground by the vegetation rules. Grass and bushes give way to the
/// vehicle; trees and rocks stop it.
enum class PlantKind { Grass, Bush, Tree, Rock };
inline constexpr int kPlantKinds = 4;

/// A named ground surface and how it behaves.
struct SurfaceLayer {
  std::string name;                          ///< e.g. "gravel"
  GroundKind ground = GroundKind::Dirt;      ///< what it is made of
  double friction = 0.75;                    ///< friction against the tracks
  Vec3 colour = {0.45, 0.37, 0.26};          ///< ground colour, red, green, blue, each 0..1
  Vec3 dust_colour = {0.55, 0.48, 0.38};     ///< colour of the dust it throws up, each 0..1
  std::array<double, kPlantKinds> plants{};  ///< plants per 100 m^2, indexed by PlantKind
  std::optional<Zone> zone;  ///< where it lies; none: everywhere not covered by later layers
};

/// A layer of `ground` with that ground's friction, colours and natural plant densities.
SurfaceLayer defaultSurfaceLayer(GroundKind ground);
/// Whether `plant` grows (or lies, for rocks) on `ground` in nature.
bool groundSupports(GroundKind ground, PlantKind plant);
/// Whether the vehicle collides with `plant`.
bool plantCollides(PlantKind plant);
/// Name of a ground kind as written in scenario files ("gravel").
const char* groundKindName(GroundKind ground);
/// Name of a plant kind as written in scenario files ("trees").
const char* plantKindName(PlantKind plant);

/// The surface layer at a ground point: the last layer whose zone holds it, else the last
/// layer without a zone; null when no layer covers it. Zone edges are frayed by noise (up to
/// 1.5 m either way), so the boundaries look natural; dust, plants and colour all agree.
const SurfaceLayer* surfaceAt(const std::vector<SurfaceLayer>& layers, double x, double y);

/// Colour of the ground at a point with unit normal z component `normal_z`: the layer's colour
/// (grassland where no layer lies) varied by Perlin noise over x and y; natural ground shows
/// bare soil on slopes.
Vec3 groundColour(const std::vector<SurfaceLayer>& layers, double x, double y, double normal_z);

}  // namespace rcvsim
