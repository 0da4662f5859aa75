#include "scene_extractor.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "rcvsim/core/log.h"

namespace rcvsim::render {

namespace {

constexpr uint32_t rgba(int r, int g, int b) {
  return uint32_t(r) | uint32_t(g) << 8 | uint32_t(b) << 16 | 0xff000000u;
}

constexpr uint32_t kRopeColor = rgba(235, 190, 30);

Eigen::Matrix3f toMatrix(const Quat& q) {
  return q.toRotationMatrix().cast<float>();
}

}  // namespace

Result<SceneExtractor> SceneExtractor::create(SceneExtractorSettings settings) {
  SceneExtractor extractor(std::move(settings));
  const std::string& assets = extractor.settings_.assets_dir;
  if (assets.empty()) return extractor;
  const std::filesystem::path dir(assets);
  auto vehicle = loadModel((dir / "vehicle.gltf").string());
  if (!vehicle) return vehicle.errors();
  extractor.vehicle_parts_ =
      bindVehicleParts(vehicle.value(), extractor.settings_.vehicle.road_wheels_per_side);
  auto op = loadModel((dir / "operator.gltf").string());
  if (!op) return op.errors();
  extractor.operator_model_ = std::move(op.value());
  return extractor;
}

void SceneExtractor::extract(const SimSnapshot& snap, DrawList& out) {
  // the belts run on by the simulated time since the last frame
  const double dt = std::isnan(last_time_) ? 0.0 : std::clamp(snap.time - last_time_, 0.0, 0.25);
  last_time_ = snap.time;
  belt_left_ += float(snap.vehicle.left_track_speed * dt);
  belt_right_ += float(snap.vehicle.right_track_speed * dt);
  out.clear();
  detail_groups_ = 0;
  placeVehicle(snap.vehicle, out);
  placeOperator(toFloat(snap.vehicle.chassis.position), out);
  for (const BodySnapshot& body : snap.bodies) placeBody(body, out);
  for (const RopeSnapshot& rope : snap.ropes) placeRope(rope, out);
}

// Vehicle parts by their names in assets/models/README.md; wheels and idlers follow the
// physics pose of their wheel body.
std::vector<SceneExtractor::BoundPart> SceneExtractor::bindVehicleParts(const ModelData& model,
                                                                        int road_wheels) {
  std::vector<BoundPart> out;
  for (const ModelPart& part : model.parts) {
    BoundPart b{part};
    if (part.name == "track_left") b.binding = Binding::LeftBelt;
    if (part.name == "track_right") b.binding = Binding::RightBelt;
    for (int side = 0; side < 2; ++side) {
      const std::string name = side ? "right" : "left";
      const std::string wheel = "wheel_" + name + "_", idler = "idler_" + name + "_";
      if (part.name.rfind(wheel, 0) == 0)
        b.road = std::atoi(part.name.c_str() + wheel.size());
      else if (part.name == idler + "front")
        b.road = -1;
      else if (part.name == idler + "rear")
        b.road = road_wheels;
      else
        continue;
      b.binding = Binding::Wheel;
      b.side = side;
      for (auto& p : b.part.positions) p -= part.origin.cast<float>();
    }
    out.push_back(std::move(b));
  }
  return out;
}

void SceneExtractor::placeVehicle(const VehicleSnapshot& v, DrawList& out) const {
  const Eigen::Matrix3f chassis_r = toMatrix(v.chassis.orientation);
  const Eigen::Vector3f chassis_t = toFloat(v.chassis.position);
  auto onChassis = [&](const ModelPart* mesh, const Eigen::Vector3f& centre,
                       const Eigen::Vector3f& size, uint32_t color) {
    out.push_back({mesh, chassis_r, chassis_r * centre + chassis_t, size, color});
  };
  if (vehicle_parts_.empty()) {
    const TrackedVehicleSettings& s = settings_.vehicle;
    onChassis(&cube_, {0, 0, float(s.hull_bottom + 0.5 * s.hull_size.z())}, toFloat(s.hull_size),
              rgba(168, 150, 62));
    const float length = float(s.contactLength() + 2 * (s.idler_offset + s.idler_radius));
    const float height =
        float(std::max(2 * s.road_wheel_radius, s.idler_lift + 2 * s.idler_radius));
    for (int side = 0; side < 2; ++side) {
      Placement track{
          &cube_, chassis_r, {}, {length, float(s.track_width), height}, rgba(52, 50, 46)};
      track.translation = chassis_r * Eigen::Vector3f(0, float((side ? -0.5 : 0.5) * s.track_gauge),
                                                      0.5f * height) +
                          chassis_t;
      track.belt = true;
      track.belt_offset = -(side ? belt_right_ : belt_left_);
      out.push_back(track);
    }
    for (const CameraMount& m : s.cameras)
      onChassis(&cube_, toFloat(m.position), Eigen::Vector3f::Constant(0.14f), rgba(25, 25, 28));
    return;
  }
  for (const BoundPart& b : vehicle_parts_) {
    Placement p{&b.part, chassis_r, chassis_t};
    if (b.binding == Binding::Wheel) {
      // the snapshot lists per side: front idler, road wheels front to back, rear idler
      const int per_side = int(v.wheels.size() / 2);
      const bool idlers = per_side == settings_.vehicle.road_wheels_per_side + 2;
      const int index = b.side * per_side + b.road + (idlers ? 1 : 0);
      if (b.road >= (idlers ? -1 : 0) && index < (b.side + 1) * per_side) {
        p.rotation = toMatrix(v.wheels[index].orientation);
        p.translation = toFloat(v.wheels[index].position);
      } else {
        p.translation += chassis_r * b.part.origin.cast<float>();
      }
    }
    p.belt = b.binding == Binding::LeftBelt || b.binding == Binding::RightBelt;
    // the belt's u grows the way the belt moves when driving forwards: shade u - travel
    p.belt_offset = -(b.binding == Binding::LeftBelt ? belt_left_ : belt_right_);
    out.push_back(p);
  }
}

// the operator stands still and turns to face the vehicle
void SceneExtractor::placeOperator(const Eigen::Vector3f& vehicle_at, DrawList& out) const {
  const Eigen::Vector3f to_vehicle = vehicle_at - settings_.operator_feet;
  const Eigen::Matrix3f facing =
      Eigen::AngleAxisf(std::atan2(to_vehicle.y(), to_vehicle.x()), Eigen::Vector3f::UnitZ())
          .toRotationMatrix();
  if (operator_model_) {
    for (const ModelPart& part : operator_model_->parts)
      out.push_back({&part, facing, settings_.operator_feet});
    return;
  }
  const uint32_t vest = rgba(240, 110, 20), trousers = rgba(40, 48, 70);
  out.push_back({&cube_,
                 facing,
                 settings_.operator_feet + Eigen::Vector3f(0, 0, 0.43f),
                 {0.22f, 0.34f, 0.86f},
                 trousers});
  out.push_back({&cube_,
                 facing,
                 settings_.operator_feet + Eigen::Vector3f(0, 0, 1.16f),
                 {0.26f, 0.42f, 0.6f},
                 vest});
  out.push_back({&sphere_, facing, settings_.operator_feet + Eigen::Vector3f(0, 0, 1.6f),
                 Eigen::Vector3f::Constant(0.12f), rgba(220, 180, 150)});
}

const SceneExtractor::Hull& SceneExtractor::hull(ShapeId id) {
  if (hulls_.size() < settings_.model.shapes.size()) hulls_.resize(settings_.model.shapes.size());
  std::optional<Hull>& hull = hulls_[id.index];
  if (!hull) {
    std::vector<Eigen::Vector3f> points;
    for (const Vec3& q : settings_.model.shape(id).hull_points) points.push_back(toFloat(q));
    ModelPart mesh = render::makeConvexHull(points);
    Eigen::Vector3f low = Eigen::Vector3f::Constant(1e30f), high = -low;
    for (const Eigen::Vector3f& q : mesh.positions) {
      low = low.cwiseMin(q);
      high = high.cwiseMax(q);
    }
    hull = Hull{std::move(mesh), 0.5f * (low + high), (high - low).cwiseMax(1e-3f)};
  }
  return *hull;
}

void SceneExtractor::placeBody(const BodySnapshot& body, DrawList& out) {
  if (!body.shape.valid() || body.shape.index >= settings_.model.shapes.size()) return;
  uint32_t color = rgba(150, 146, 138);  // concrete
  if (body.role == BodyRole::Debris) {
    const int shade = 100 + int(body.id.index * 2654435761u >> 27);  // 100 .. 131, stable per body
    color = rgba(shade + 12, shade + 4, shade - 6);
  } else if (body.role == BodyRole::Prop) {
    if (placeProp(body, out)) return;
    color = rgba(140, 100, 60);
  } else if (body.role == BodyRole::Fragment) {
    // the snapshot has no material: a pale, stable shade per piece tells them apart
    const int shade = 150 + int(body.id.index * 2246822519u >> 27);  // 150 .. 181
    color = rgba(shade + 14, shade, shade - 22);
  } else if (body.role != BodyRole::Obstacle) {
    return;  // terrain and the vehicle's own bodies are drawn from their own data
  }
  Placement p{nullptr, toMatrix(body.pose.orientation), toFloat(body.pose.position)};
  p.rgba = color;
  const ShapeInfo& shape = settings_.model.shape(body.shape);
  if (shape.kind == ShapeKind::Box) {
    p.mesh = &cube_;
    p.scale = 2.0f * toFloat(shape.half_extents);
  } else if (shape.kind == ShapeKind::Sphere) {
    p.mesh = &sphere_;
    p.scale = Eigen::Vector3f::Constant(float(shape.radius));
  } else if (shape.kind == ShapeKind::ConvexHull) {
    // a hull of a few dozen faces small on screen (debris, fragments) stands in as its box
    const Hull& h = hull(body.shape);
    p.mesh = &h.mesh;
    p.detail_group = detail_groups_++;
    Placement box = p;
    box.mesh = &cube_;
    box.translation += box.rotation * h.centre;
    box.scale = h.size;
    box.stand_in = true;
    out.push_back(p);
    out.push_back(box);
    return;
  } else {
    return;
  }
  out.push_back(p);
}

const SceneExtractor::PropModel* SceneExtractor::propModel(MeshId mesh) {
  const std::string* path = settings_.model.mesh(mesh);
  if (!path || path->empty()) return nullptr;
  if (prop_models_.size() < settings_.model.meshes.size()) {
    prop_models_.resize(settings_.model.meshes.size());
    prop_model_tried_.resize(settings_.model.meshes.size(), false);
  }
  if (!prop_model_tried_[mesh.index]) {
    prop_model_tried_[mesh.index] = true;
    auto loaded = loadModel(*path);
    if (loaded) {
      PropModel m{std::move(loaded.value())};
      size_t largest = 0;
      for (const ModelPart& part : m.model.parts) {
        for (const Eigen::Vector3f& q : part.positions) {
          m.min = m.min.cwiseMin(q);
          m.max = m.max.cwiseMax(q);
        }
        if (part.indices.size() < largest) continue;
        largest = part.indices.size();
        const Eigen::Vector4f c = part.color.cwiseMax(0.0f).cwiseMin(1.0f) * 255.0f;
        m.stand_in_rgba = rgba(int(c.x()), int(c.y()), int(c.z()));
      }
      prop_models_[mesh.index] = std::move(m);
    } else {
      logWarning("prop model " + *path +
                 " not loaded, drawing its box: " + loaded.describeErrors());
    }
  }
  return prop_models_[mesh.index] ? &*prop_models_[mesh.index] : nullptr;
}

// A prop's body is a box of the prop's size centred on its pose; the model's origin is its
// footprint centre on the ground. Its own bounds scale it to the box, axis by axis.
bool SceneExtractor::placeProp(const BodySnapshot& body, DrawList& out) {
  const ShapeInfo& shape = settings_.model.shape(body.shape);
  if (settings_.assets_dir.empty() || shape.kind != ShapeKind::Box) return false;
  const PropModel* prop = propModel(body.mesh);
  if (!prop) return false;
  const Eigen::Vector3f size = 2.0f * toFloat(shape.half_extents);
  const Eigen::Vector3f extent = prop->max - prop->min;
  Eigen::Vector3f scale;
  for (int i = 0; i < 3; ++i) scale[i] = extent[i] > 1e-6f ? size[i] / extent[i] : 1.0f;
  const Eigen::Matrix3f rotation = toMatrix(body.pose.orientation);
  // the lowest point of the model rests on the bottom of the box
  const Eigen::Vector3f offset(0, 0, -0.5f * size.z() - scale.z() * prop->min.z());
  const Eigen::Vector3f translation = toFloat(body.pose.position) + rotation * offset;
  const int group = detail_groups_++;
  for (const ModelPart& part : prop->model.parts) {
    Placement p{&part, rotation, translation, scale};
    p.detail_group = group;
    out.push_back(p);
  }
  Placement box{&cube_, rotation, toFloat(body.pose.position), size, prop->stand_in_rgba};
  box.detail_group = group;
  box.stand_in = true;
  out.push_back(box);
  return true;
}

// A taut rope is straight. A slack one hangs as a parabola whose length is about the rope's:
// sag = sqrt(3/16 (L^2 - d^2)), which is sqrt(3 d (L - d) / 8) for small slack.
void SceneExtractor::placeRope(const RopeSnapshot& rope, DrawList& out) const {
  constexpr int kSegments = 16;
  constexpr float kThickness = 0.05f;  // m
  const Eigen::Vector3f a = toFloat(rope.anchor_vehicle), b = toFloat(rope.anchor_load);
  const float chord = (b - a).norm(), length = float(rope.length);
  const float sag = rope.tension <= 0.0 && length > chord
                        ? 0.433f * std::sqrt(length * length - chord * chord)
                        : 0.0f;
  auto point = [&](int i) {
    const float t = float(i) / kSegments;
    return Eigen::Vector3f(a + t * (b - a) - Eigen::Vector3f(0, 0, 4.0f * sag * t * (1.0f - t)));
  };
  for (int i = 0; i < kSegments; ++i) {
    const Eigen::Vector3f p0 = point(i), p1 = point(i + 1);
    const float len = (p1 - p0).norm();
    if (len < 1e-5f) continue;
    Eigen::Matrix3f r;
    r.col(0) = (p1 - p0) / len;
    Eigen::Vector3f side = Eigen::Vector3f::UnitZ().cross(r.col(0));
    if (side.norm() < 1e-3f) side = Eigen::Vector3f::UnitY();
    r.col(1) = side.normalized();
    r.col(2) = r.col(0).cross(r.col(1));
    // each piece overlaps the next by a thickness, so bends show no gaps
    out.push_back(
        {&cube_, r, 0.5f * (p0 + p1), {len + kThickness, kThickness, kThickness}, kRopeColor});
  }
}

}  // namespace rcvsim::render
