#include "rcvsim/scenario/scenario.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>

#include "criteria_reading.h"
#include "link_reading.h"
#include "objectives.h"
#include "placement.h"
#include "rcvsim/core/files.h"
#include "rcvsim/core/quote.h"
#include "rcvsim/core/suggest.h"
#include "rcvsim/core/toml_reader.h"
#include "reader.h"

namespace rcvsim {

namespace fs = std::filesystem;
using namespace scenario_reading;

namespace {

constexpr size_t kMaxFileBytes = 4u << 20;

Vec3 defaultSize(PropKind kind) {
  switch (kind) {
    case PropKind::Wall:
      return {4.0, 0.2, 2.2};
    case PropKind::Crate:
      return {1.0, 1.0, 1.0};
    case PropKind::Barrel:
      return {0.6, 0.6, 0.9};
    case PropKind::Rock:
      return {1.0, 0.9, 0.7};
    case PropKind::Tree:
      return {0.4, 0.4, 6.0};
    case PropKind::Car:
      return {4.2, 1.8, 1.5};
    case PropKind::Stretcher:
      return {2.0, 0.6, 0.35};
    case PropKind::Post:
      return {0.15, 0.15, 1.2};
  }
  return {1.0, 1.0, 1.0};
}

double defaultMass(PropKind kind) {
  switch (kind) {
    case PropKind::Crate:
      return 80.0;
    case PropKind::Barrel:
      return 60.0;
    case PropKind::Rock:
      return 1200.0;
    case PropKind::Car:
      return 1200.0;
    case PropKind::Stretcher:
      return 95.0;  // with the casualty
    default:
      return 0.0;  // walls, trees and posts stand fixed
  }
}

double defaultThreshold(Material m) {
  switch (m) {
    case Material::Glass:
      return 200.0;
    case Material::Wood:
      return 1500.0;
    case Material::Brick:
      return 8000.0;
    case Material::Concrete:
      return 20000.0;
  }
  return 1500.0;
}

std::string defaultMesh(const PropDef& p) {
  switch (p.kind) {
    case PropKind::Wall:
      if (p.breakable && p.breakable->material == Material::Glass) return "wall_glass.gltf";
      if (p.breakable && p.breakable->material == Material::Wood) return "wall_wood.gltf";
      return "wall_brick.gltf";
    case PropKind::Crate:
      return "crate.gltf";
    case PropKind::Barrel:
      return "barrel.gltf";
    case PropKind::Rock:
      return "rock.gltf";
    case PropKind::Tree:
      return "tree.gltf";
    case PropKind::Car:
      return "car.gltf";
    case PropKind::Stretcher:
      return "stretcher.gltf";
    case PropKind::Post:
      return "";  // drawn as its box
  }
  return "";
}

const std::initializer_list<std::pair<const char*, PropKind>> kPropKinds = {
    {"wall", PropKind::Wall},           {"crate", PropKind::Crate}, {"barrel", PropKind::Barrel},
    {"rock", PropKind::Rock},           {"tree", PropKind::Tree},   {"car", PropKind::Car},
    {"stretcher", PropKind::Stretcher}, {"post", PropKind::Post}};

const std::initializer_list<std::pair<const char*, ObstacleKind>> kObstacleKinds = {
    {"step", ObstacleKind::Step},
    {"bar", ObstacleKind::Bar},
    {"ramp", ObstacleKind::Ramp},
    {"block", ObstacleKind::Block}};

void readTerrain(Reader& root, Scenario& s, const Context& ctx) {
  TerrainDef& terrain = s.sim.world.terrain;
  root.table("terrain", [&](Reader& t) {
    s.locations.terrain = t.where();
    const std::optional<std::string> heightmap = readString(t, "heightmap");
    const bool has_heightmap = t.has("heightmap");
    if (heightmap) {
      const std::string path = resolveAsset(t, "heightmap", *heightmap, "terrain", ctx);
      if (!path.empty()) terrain.heightmap_path = path;
    }
    t.number("spacing", terrain.heightmap_spacing, 0.05, 20.0);
    t.number("min_height", terrain.heightmap_min, -1000.0, 1000.0);
    t.number("max_height", terrain.heightmap_max, -1000.0, 1000.0);
    t.number("friction", terrain.friction, 0.05, 3.0);
    if (!has_heightmap) {
      for (const char* key : {"spacing", "min_height", "max_height"})
        if (t.has(key)) t.fail(key, "only used with `heightmap`");
    } else if (terrain.heightmap_max <= terrain.heightmap_min) {
      t.fail("max_height", "must be above min_height");
    }
    if (terrain.heightmap_path && terrain.heightmap_max > terrain.heightmap_min) {
      Result<Heightfield> image =
          loadHeightmapImage(*terrain.heightmap_path, terrain.heightmap_spacing,
                             terrain.heightmap_min, terrain.heightmap_max);
      if (!image) {
        t.fail("heightmap", "cannot use " + quote(*heightmap, '`') +
                                " as a heightmap: " + image.errors().front().message);
        terrain.heightmap_path.reset();
      } else {
        s.terrain_extent =
            Vec3(image->width(), image->depth(), terrain.heightmap_max - terrain.heightmap_min);
      }
    }
    ProceduralTerrainDef& p = terrain.procedural;
    t.table("procedural", [&](Reader& g) {
      if (has_heightmap)
        g.fail(nullptr, "give either `heightmap` or [terrain.procedural], not both");
      g.integer("columns", p.columns, 17, 2049);
      g.integer("rows", p.rows, 17, 2049);
      g.number("spacing", p.spacing, 0.05, 10.0);
      g.number("amplitude", p.amplitude, 0.0, 50.0);
      g.number("feature_size", p.feature_size, 1.0, 1000.0);
      g.integer("octaves", p.octaves, 1, 8);
      g.number("flat_radius", p.flat_radius, 0.0, 500.0);
      g.unsignedInteger("seed", p.seed);
    });
  });
  if (!terrain.heightmap_path) {
    const ProceduralTerrainDef& p = terrain.procedural;
    s.terrain_extent = Vec3(p.spacing * (p.columns - 1), p.spacing * (p.rows - 1), p.amplitude);
  }
}

void readSurfaces(Reader& root, Scenario& s) {
  root.tables("surfaces", [&](Reader& t, size_t) {
    s.locations.surfaces.push_back(t.where());
    // the ground kind comes first: it gives every other key its default
    GroundKind ground = GroundKind::Dirt;
    t.choice("ground", ground,
             {{"grass", GroundKind::Grass},
              {"dirt", GroundKind::Dirt},
              {"gravel", GroundKind::Gravel},
              {"sand", GroundKind::Sand},
              {"concrete", GroundKind::Concrete},
              {"asphalt", GroundKind::Asphalt}});
    SurfaceLayer layer = defaultSurfaceLayer(ground);
    layer.name.clear();
    t.require("name");
    t.string("name", layer.name);
    t.number("friction", layer.friction, 0.05, 3.0);
    t.vec3("colour", layer.colour, 0.0, 1.0);
    t.vec3("dust_colour", layer.dust_colour, 0.0, 1.0);
    t.table("plants", [&](Reader& p) {
      for (int k = 0; k < kPlantKinds; ++k) {
        const auto kind = static_cast<PlantKind>(k);
        const char* key = plantKindName(kind);
        if (!p.schema() && !p.has(key)) continue;
        double density = layer.plants[k];
        p.number(key, density, 0.0, 500.0);
        if (density > 0 && !groundSupports(ground, kind))
          p.fail(key, std::string(key) + " do not grow on " + groundKindName(ground) +
                          " ground; set it to 0 or choose another ground");
        else
          layer.plants[k] = density;
      }
    });
    t.table("zone", [&](Reader& z) {
      Zone zone;
      z.require("x");
      z.require("y");
      z.number("x", zone.x, -kWorld, kWorld);
      z.number("y", zone.y, -kWorld, kWorld);
      z.number("radius", zone.radius, 0.5, 500.0);
      layer.zone = zone;
    });
    for (const SurfaceLayer& other : s.sim.surfaces)
      if (!layer.name.empty() && other.name == layer.name)
        t.fail("name", "duplicate surface name " + quote(layer.name));
    s.sim.surfaces.push_back(layer);
  });
}

void readObstacles(Reader& root, Scenario& s) {
  root.tables("obstacles", [&](Reader& t, size_t) {
    s.locations.obstacles.push_back(t.where());
    ObstacleDef o;
    t.require("kind");
    t.choice("kind", o.kind, kObstacleKinds);
    double x = 0, y = 0, yaw_deg = 0;
    t.number("x", x, -kWorld, kWorld);
    t.number("y", y, -kWorld, kWorld);
    t.number("yaw_deg", yaw_deg, -360.0, 360.0);
    t.vec3("size", o.size, 0.01, 100.0);
    t.number("friction", o.friction, 0.05, 3.0);
    t.string("name", o.name);
    t.strings("tags", o.tags);
    for (const ObstacleDef& other : s.sim.world.obstacles)
      if (!o.name.empty() && other.name == o.name)
        t.fail("name", "duplicate obstacle name " + quote(o.name));
    o.pose.position = Vec3(x, y, 0.0);
    o.pose.orientation = yawRotation(yaw_deg * kDeg);
    s.sim.world.obstacles.push_back(o);
  });
  root.tables("debris", [&](Reader& t, size_t) {
    DebrisFieldDef d;
    double x = 0, y = 0;
    t.integer("count", d.count, 1, 5000);
    t.number("x", x, -kWorld, kWorld);
    t.number("y", y, -kWorld, kWorld);
    t.number("radius", d.radius, 0.1, 100.0);
    t.number("min_size", d.min_size, 0.02, 5.0);
    t.number("max_size", d.max_size, 0.02, 5.0);
    t.number("density", d.density, 100.0, 20000.0);
    t.integer("hull_points", d.hull_points, 4, 64);
    t.unsignedInteger("seed", d.seed);
    if (d.max_size < d.min_size) t.fail("max_size", "must be at least min_size");
    d.centre = Vec3(x, y, 0.0);
    s.sim.world.debris.push_back(d);
  });
}

void readProps(Reader& root, Scenario& s, const Context& ctx) {
  root.tables("props", [&](Reader& t, size_t) {
    s.locations.props.push_back(t.where());
    PropDef p;
    t.require("name");
    const std::optional<std::string> name = readString(t, "name");
    if (name) p.name = *name;
    if (name && name->empty()) t.fail("name", "must not be empty");
    if (!p.name.empty() && s.findProp(p.name))
      t.fail("name", "duplicate prop name " + quote(p.name) + "; prop names must be unique");
    t.require("kind");
    t.choice("kind", p.kind, kPropKinds);
    p.size = defaultSize(p.kind);
    p.mass_kg = defaultMass(p.kind);
    double x = 0, y = 0, z = 0, yaw_deg = 0;
    t.number("x", x, -kWorld, kWorld);
    t.number("y", y, -kWorld, kWorld);
    t.number("z", z, -50.0, 100.0);
    t.number("yaw_deg", yaw_deg, -360.0, 360.0);
    p.pose.position = Vec3(x, y, z);
    p.pose.orientation = yawRotation(yaw_deg * kDeg);
    t.vec3("size", p.size, 0.01, 100.0);
    t.number("mass", p.mass_kg, 0.0, 100000.0);
    t.table("breakable", [&](Reader& b) {
      Breakable brk;
      b.require("material");
      b.choice("material", brk.material,
               {{"glass", Material::Glass},
                {"wood", Material::Wood},
                {"brick", Material::Brick},
                {"concrete", Material::Concrete}});
      double threshold = -1.0;
      b.number("threshold", threshold, 1.0, 1e9);
      brk.threshold_j = threshold > 0 ? threshold : defaultThreshold(brk.material);
      p.breakable = brk;
    });
    t.table("towable", [&](Reader& w) {
      Towable tow;
      w.vec3("anchor", tow.anchor, -50.0, 50.0);
      p.towable = tow;
    });
    t.boolean("carryable", p.carryable);
    t.strings("tags", p.tags);
    const std::optional<std::string> mesh = readString(t, "mesh");
    if (t.has("mesh")) {
      if (mesh) p.mesh = resolveAsset(t, "mesh", *mesh, "models", ctx);
    } else if (!t.schema()) {
      const std::string fallback = defaultMesh(p);
      if (!fallback.empty()) {
        const fs::path path = ctx.assets / "models" / fallback;
        std::error_code ec;
        if (fs::is_regular_file(path, ec))
          p.mesh = path.string();
        else
          t.fail("kind", "the default model `" + path.string() + "` is missing; set `mesh`");
      }
    }
    s.sim.props.push_back(p);
  });
}

// the vehicle file (or the default one); returns whether it loaded
bool readVehicle(Reader& root, Scenario& s, const Context& ctx) {
  bool vehicle_given = false;
  bool vehicle_ok = false;
  auto loadVehicle = [&](Reader* at, const std::string& file) {
    Result<TrackedVehicleSettings> vehicle = loadVehicleSettings(s.vehicle_path);
    if (vehicle) {
      s.sim.vehicle = vehicle.value();
      vehicle_ok = true;
      return;
    }
    const std::string message = "vehicle file " + quote(file, '`') + " has " +
                                std::to_string(vehicle.errors().size()) +
                                " problem(s), listed after this file's";
    if (at)
      at->fail("file", message);
    else
      ctx.errors->push_back(Error{ctx.source, 0, 0, "vehicle.file", message});
    for (Error e : vehicle.errors()) {
      if (e.file.empty()) e.file = s.vehicle_path;
      ctx.extra->push_back(std::move(e));
    }
  };
  root.table("vehicle", [&](Reader& t) {
    const std::optional<std::string> file = readString(t, "file");
    if (!t.has("file") || t.schema()) return;
    vehicle_given = true;
    if (!file) return;
    s.vehicle_path = resolveAsset(t, "file", *file, "vehicles", ctx);
    if (!s.vehicle_path.empty()) loadVehicle(&t, *file);
  });
  if (!vehicle_given && !root.schema()) {
    const fs::path fallback = ctx.assets / "vehicles" / "mv3.toml";
    std::error_code ec;
    if (fs::is_regular_file(fallback, ec)) {
      s.vehicle_path = fallback.string();
      loadVehicle(nullptr, fallback.string());
    } else {
      ctx.errors->push_back(Error{ctx.source, 0, 0, "vehicle.file",
                                  "the default vehicle file `" + fallback.string() +
                                      "` is missing; check the assets folder or set vehicle.file"});
    }
  }
  return vehicle_ok;
}

// where the vehicle starts and with what, and how the operator station looks
void readStation(Reader& root, Scenario& s, bool vehicle_ok) {
  root.table("spawn", [&](Reader& t) {
    s.locations.spawn = t.where();
    double x = 0, y = 0, yaw_deg = 0;
    t.number("x", x, -kWorld, kWorld);
    t.number("y", y, -kWorld, kWorld);
    t.number("yaw_deg", yaw_deg, -360.0, 360.0);
    s.sim.spawn.position = Vec3(x, y, 0.0);
    s.sim.spawn.orientation = yawRotation(yaw_deg * kDeg);
  });
  root.table("tools", [&](Reader& t) {
    t.boolean("spike", s.sim.tools.spike);
    t.boolean("shield", s.sim.tools.shield);
  });
  root.table("dust", [&](Reader& t) {
    t.boolean("enabled", s.sim.dust.enabled);
    t.number("density", s.sim.dust.density, 0.0, 10.0);
  });
  root.table("environment", [&](Reader& t) {
    t.number("fog_density", s.environment.fog_density, 0.0, 0.5);
    t.number("time_of_day_h", s.environment.time_of_day_h, 0.0, 24.0);
    t.number("sun_azimuth_deg", s.environment.sun_azimuth_deg, 0.0, 360.0);
    // the wind blows from a compass bearing; the simulation wants the way it blows to
    double wind_speed = s.sim.wind.head<2>().norm();
    double wind_from_deg =
        std::fmod(std::atan2(-s.sim.wind.x(), -s.sim.wind.y()) / kDeg + 360.0, 360.0);
    t.number("wind_speed", wind_speed, 0.0, 30.0);
    t.number("wind_from_deg", wind_from_deg, 0.0, 360.0);
    s.sim.wind =
        Vec3(-std::sin(wind_from_deg * kDeg), -std::cos(wind_from_deg * kDeg), 0.0) * wind_speed;
  });
  root.table("cameras", [&](Reader& t) {
    t.string("active", s.cameras.active);
    t.integer("resolution_divisor", s.cameras.resolution_divisor, 1, 16);
    if (t.schema() || !t.has("active") || !vehicle_ok) return;
    std::vector<std::string> names;
    for (const CameraMount& c : s.sim.vehicle.cameras) names.push_back(c.name);
    if (std::find(names.begin(), names.end(), s.cameras.active) != names.end()) return;
    std::string all;
    for (const std::string& n : names) all += (all.empty() ? "" : ", ") + n;
    t.fail("active", "the vehicle has no camera " + quote(s.cameras.active) +
                         didYouMean(s.cameras.active, names) + "; it has " + all);
  });
}

/// Reads every key of a scenario into `s`; in schema mode only notes the key paths.
void readScenario(Reader& root, Scenario& s, const Context& ctx) {
  root.require("name");
  root.string("name", s.name);
  root.string("description", s.description);
  root.number("time_limit_s", s.sim.time_limit_s, 10.0, 86400.0);
  root.unsignedInteger("seed", s.sim.seed);
  root.number("step_hz", s.sim.step_hz, 30.0, 2000.0);

  // the vehicle first: the camera set-up is checked against its cameras
  const bool vehicle_ok = readVehicle(root, s, ctx);
  readStation(root, s, vehicle_ok);
  readLink(root, s);
  readTerrain(root, s, ctx);
  readSurfaces(root, s);
  readObstacles(root, s);
  readProps(root, s, ctx);
  readObjectives(root, s);  // after the props: targets are checked against them
  readCriteria(root, s);
}

}  // namespace

void locateInScenario(std::vector<Error>& errors, const Scenario& s) {
  const ScenarioLocations& at = s.locations;
  auto entry = [](const std::vector<EntryLocation>& list, const std::string& field,
                  const std::string& key) -> EntryLocation {
    if (!field.starts_with(key + "["))
      return list.empty() || field != key ? EntryLocation{} : list.front();
    const size_t index = std::strtoul(field.c_str() + key.size() + 1, nullptr, 10);
    return index < list.size() ? list[index] : EntryLocation{};
  };
  for (Error& e : errors) {
    if (!e.file.empty()) continue;
    e.file = s.source_path;
    EntryLocation where;
    if (e.field == "spawn") where = at.spawn;
    if (e.field == "terrain") where = at.terrain;
    if (e.field.starts_with("link")) where = at.link;
    for (const auto& [list, key] : {std::pair{&at.props, "props"},
                                    {&at.obstacles, "obstacles"},
                                    {&at.objectives, "objectives"},
                                    {&at.criteria, "criteria"},
                                    {&at.faults, "faults"},
                                    {&at.surfaces, "surfaces"}}) {
      const EntryLocation found = entry(*list, e.field, key);
      if (found.line > 0) where = found;
    }
    e.line = where.line;
    e.column = where.column;
  }
}

const PropDef* Scenario::findProp(const std::string& prop_name) const {
  for (const PropDef& p : sim.props)
    if (p.name == prop_name) return &p;
  return nullptr;
}

std::vector<std::string> propKindNames() {
  std::vector<std::string> names;
  for (const auto& [name, kind] : kPropKinds) names.push_back(name);
  return names;
}

std::vector<std::string> obstacleKindNames() {
  std::vector<std::string> names;
  for (const auto& [name, kind] : kObstacleKinds) names.push_back(name);
  return names;
}

const char* propKindName(PropKind kind) {
  for (const auto& [name, value] : kPropKinds)
    if (value == kind) return name;
  return "?";
}

Result<Scenario> parseScenario(const std::string& text, const std::string& source_name,
                               const std::string& base_dir, const std::string& assets_dir) {
  Result<toml::table> parsed = parseToml(text, source_name);
  if (!parsed) return parsed.errors();
  std::vector<Error> errors, extra;
  Context ctx{source_name, normalRoot(base_dir), normalRoot(assets_dir), &errors, &extra};
  Scenario s;
  s.source_path = source_name;
  s.source_text = text;
  s.base_dir = ctx.base.string();
  s.sim.time_limit_s = 600.0;  // a scenario always ends; ten minutes unless it says otherwise
  TomlTable table(&parsed.value(), "", source_name, errors);
  Reader root(table, "", nullptr);
  readScenario(root, s, ctx);
  table.finish();
  // where things stand is only worth checking in a file that reads well
  if (errors.empty() && extra.empty()) checkPlacement(s, source_name, errors);
  // this file's problems in reading order (unlocated ones last), then the vehicle file's
  std::stable_sort(errors.begin(), errors.end(), [](const Error& a, const Error& b) {
    auto key = [](const Error& e) {
      return std::pair(e.line > 0 ? e.line : std::numeric_limits<int>::max(), e.column);
    };
    return key(a) < key(b);
  });
  errors.insert(errors.end(), extra.begin(), extra.end());
  if (!errors.empty()) return errors;
  return s;
}

Daylight daylightFor(const EnvironmentSettings& env) {
  const double elevation_deg =
      std::max(5.0, 60.0 * std::sin(M_PI * (env.time_of_day_h - 6.0) / 12.0));
  const double elevation = elevation_deg * kDeg, azimuth = env.sun_azimuth_deg * kDeg;
  const Daylight noon;  // its defaults are the light of a high sun
  Daylight d;
  d.sun_direction = Vec3(std::sin(azimuth) * std::cos(elevation),
                         std::cos(azimuth) * std::cos(elevation), std::sin(elevation));
  // 0 with the sun on the horizon, 1 from 35 degrees up: noon light
  const double high = std::clamp((elevation_deg - 5.0) / 30.0, 0.0, 1.0);
  const auto blend = [high](const Vec3& low, const Vec3& noon) {
    return low + high * (noon - low);
  };
  d.sun_colour = blend({0.78, 0.46, 0.26}, noon.sun_colour);
  d.sky_colour = blend({0.36, 0.36, 0.44}, noon.sky_colour);
  d.fog_colour = blend({0.80, 0.62, 0.50}, noon.fog_colour);
  return d;
}

Result<Scenario> loadScenario(const std::string& path, const std::string& assets_dir) {
  Result<std::string> text = readFileLimited(path, kMaxFileBytes, "scenario file");
  if (!text) return text.errors();
  return parseScenario(text.value(), path, fs::path(path).parent_path().string(), assets_dir);
}

std::vector<std::string> scenarioKeyPaths() {
  std::vector<std::string> keys;
  std::vector<Error> scratch, extra;
  TomlTable table(nullptr, "", "", scratch);
  Reader root(table, "", &keys);
  Context ctx{"", fs::path("."), fs::path("."), &scratch, &extra};
  Scenario s;
  readScenario(root, s, ctx);
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  return keys;
}

}  // namespace rcvsim
