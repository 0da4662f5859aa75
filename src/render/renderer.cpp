#include "rcvsim/render/renderer.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <unordered_map>

#include "dust_renderer.h"
#include "feed_screen.h"
#include "gl_util.h"
#include "marker_renderer.h"
#include "rcvsim/core/log.h"
#include "rcvsim/render/model.h"
#include "rcvsim/render/view_pose.h"
#include "scene_batch.h"
#include "shaders.h"
#include "terrain_mesh.h"
#include "vegetation_renderer.h"
#include "view.h"

namespace rcvsim {

using render::Placement;
using render::ViewCamera;
using Clock = std::chrono::steady_clock;

namespace {

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

constexpr uint32_t rgba(int r, int g, int b) {
  return uint32_t(r) | uint32_t(g) << 8 | uint32_t(b) << 16 | 0xff000000u;
}

// How a model part follows the rig.
enum class Binding { Chassis, LeftBelt, RightBelt, Wheel };

struct BoundPart {
  ModelPart part;  // wheels and idlers: positions relative to their axle centre
  Binding binding = Binding::Chassis;
  int side = 0;  // 0 left, 1 right
  int road = 0;  // road wheel from the front; -1 front idler, road_wheels_per_side rear idler
};

// Vehicle parts by their names in assets/models/README.md; wheels and idlers follow the
// physics pose of their wheel body.
std::vector<BoundPart> bindVehicleParts(const ModelData& model, int road_wheels) {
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

struct Target {
  GLuint fbo = 0, color = 0, depth = 0;
  int width = 0, height = 0;
};

Target makeTarget(int w, int h) {
  Target t{0, 0, 0, w, h};
  glCreateTextures(GL_TEXTURE_2D, 1, &t.color);
  glTextureStorage2D(t.color, 1, GL_RGBA8, w, h);
  glCreateRenderbuffers(1, &t.depth);
  glNamedRenderbufferStorage(t.depth, GL_DEPTH_COMPONENT24, w, h);
  glCreateFramebuffers(1, &t.fbo);
  glNamedFramebufferTexture(t.fbo, GL_COLOR_ATTACHMENT0, t.color, 0);
  glNamedFramebufferRenderbuffer(t.fbo, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t.depth);
  const float black[4] = {0, 0, 0, 1};
  glClearNamedFramebufferfv(t.fbo, GL_COLOR, 0, black);
  return t;
}

void destroyTarget(Target& t) {
  glDeleteFramebuffers(1, &t.fbo);
  glDeleteTextures(1, &t.color);
  glDeleteRenderbuffers(1, &t.depth);
}

Image readTexture(GLuint texture, int w, int h) {
  Image image{w, h, std::vector<uint8_t>(size_t(w) * h * 4)};
  std::vector<uint8_t> flipped(image.rgba.size());
  glGetTextureImage(texture, 0, GL_RGBA, GL_UNSIGNED_BYTE, GLsizei(flipped.size()), flipped.data());
  for (int y = 0; y < h; ++y)  // GL's first row is the bottom one
    std::copy_n(flipped.data() + size_t(h - 1 - y) * w * 4, size_t(w) * 4, image.at(0, y));
  return image;
}

constexpr uint32_t kRopeColor = rgba(235, 190, 30);

Eigen::Matrix3f toMatrix(const Quat& q) {
  return q.toRotationMatrix().cast<float>();
}
Eigen::Vector3f toVector(const Vec3& v) {
  return v.cast<float>();
}

struct QuadVertex {
  float x, y;
  uint32_t rgba;
};

}  // namespace

struct Renderer::Impl {
  GlContext* context = nullptr;
  RendererSettings settings;
  TrackedVehicleSettings vehicle;
  int cameras = 0;
  std::vector<std::string> names;
  HudLayout layout;

  std::optional<render::TerrainMesh> terrain;
  std::optional<render::SceneBatch> batch;
  std::optional<render::VegetationRenderer> vegetation;
  render::DustRenderer dust;
  render::MarkerRenderer markers;  // the objectives' zones, beacons and target chevrons
  ModelPart cube = render::makeCube();
  ModelPart sphere = render::makeSphere();
  SceneModel model;                             // shapes and models the bodies name
  std::vector<std::optional<ModelPart>> hulls;  // by ShapeId, built when first drawn
  std::vector<BoundPart> vehicle_parts;         // empty: boxes from the settings
  std::optional<ModelData> operator_model;
  struct PropModel {
    ModelData model;
    Eigen::Vector3f min = Eigen::Vector3f::Constant(1e30f);  // bounds in the model frame
    Eigen::Vector3f max = Eigen::Vector3f::Constant(-1e30f);
  };
  // by MeshId, loaded on first use; a model that fails to load is warned of once and drawn as
  // its box
  std::vector<std::optional<PropModel>> prop_models;
  std::vector<bool> prop_model_tried;
  Eigen::Vector3f operator_feet = Eigen::Vector3f::Zero();
  double operator_ground = 0.0;

  GLuint lit = 0, plant = 0, sky = 0, quad = 0, image = 0, feed = 0;
  GLuint quad_vao = 0, quad_vbo = 0, empty_vao = 0;
  Target screen;
  // Every small view renders into its own region of one atlas per frame parity: llvmpipe
  // finishes all pending work whenever a texture it rendered into gets bound for sampling,
  // so one atlas costs one such wait per frame instead of one per camera.
  std::array<Target, 2> atlas;
  std::array<std::vector<int64_t>, 2> rendered_frame;  // [parity][view]: frame last drawn in
  int cam_w = 0, cam_h = 0;
  int64_t frame = 0;

  double last_time = std::nan("");
  float belt_left = 0, belt_right = 0;
  std::optional<Clock::time_point> last_start;
  double frame_ms = 0.0;
  std::optional<ViewPose> free_camera;  // the main view's camera while reviewing

  // the radio link's video side, made on the first frame a snapshot has a link
  std::unique_ptr<render::FeedScreen> feeds;
  bool feeds_failed = false;
  Target main_capture;  // the active camera at the link's capture size
  Target preview;       // the HUD frame made smaller for a reader that wants less (a station)
  struct Capture {
    int feed = -1;      // the camera; -1: nothing captured
    double time = 0.0;  // simulation time of the picture
  };
  Capture main_pending;  // drawn last frame into main_capture, read this frame
  std::vector<double>
      slot_pending;  // by camera: capture time of last frame's atlas image; < 0 none

  ~Impl() {
    destroyTarget(screen);
    for (Target& t : atlas) destroyTarget(t);
    feeds.reset();
    if (main_capture.fbo) destroyTarget(main_capture);
    if (preview.fbo) destroyTarget(preview);
    for (GLuint p : {lit, plant, sky, quad, image, feed}) glDeleteProgram(p);
    glDeleteVertexArrays(1, &quad_vao);
    glDeleteVertexArrays(1, &empty_vao);
    glDeleteBuffers(1, &quad_vbo);
  }

  Status loadModels();
  Status buildPrograms();
  void buildScene(const Heightfield& ground, const Scenery& scenery);
  void buildTargets();
  Status setLight(const Scenery& scenery);
  Status applyLight();
  ViewCamera cameraFor(int view, const SimSnapshot& snap, int w, int h, bool small) const;
  void placeScene(const SimSnapshot& snap);
  const PropModel* propModel(MeshId mesh);
  const ModelPart& hullMesh(ShapeId id);
  void placeVehicle(const VehicleSnapshot& v);
  void placeOperator(const Eigen::Vector3f& vehicle_at);
  void placeBody(const BodySnapshot& body);
  bool placeProp(const BodySnapshot& body);
  void placeRope(const RopeSnapshot& rope);
  /// GL viewport (lower-left origin) of a view's region in the atlas.
  Rect atlasRegion(int view) const { return {view * cam_w, 0, cam_w, cam_h}; }
  /// A view's picture out of a read-back atlas (its rows run top down, GL's bottom up).
  Image atlasSlot(const Image& atlas_image, int view) const {
    const Rect r = atlasRegion(view);
    return atlas_image.crop(r.x, atlas_image.height - r.y - r.h, r.w, r.h);
  }
  /// GL rectangle (lower-left origin) of a top-left-origin screen rectangle.
  Rect glRect(const Rect& r) const { return {r.x, settings.height - r.y - r.h, r.w, r.h}; }
  bool hasSlot(const HudState& hud, int view) const {
    return view != hud.active_view && !layout.slots[view].empty() && (hud.slot_mask & (1u << view));
  }
  bool activeSlotShown(const HudState& hud) const {
    const int v = hud.active_view;
    return v < int(layout.slots.size()) && !layout.slots[v].empty() && (hud.slot_mask & (1u << v));
  }
  std::vector<int> composeSlots(const HudState& hud, bool linked, render::DrawCounters& counters);
  bool startLink();
  void sendCaptures(const SimSnapshot& snap, int active_feed);
  void drawFeedSlots(const HudState& hud);
  void miniatureOfMainView(const HudState& hud);
  void advanceClocks(const SimSnapshot& snap, Clock::time_point start);
  bool captureDue(int feed, const SimSnapshot& snap, int active_feed);
  void drawView(const ViewCamera& camera, bool small, const Rect& viewport,
                const std::vector<int>& keep, render::DrawCounters& counters);
  void drawOverlay(const HudState& hud, const SimSnapshot& snap, render::DrawCounters& counters);
};

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::~Renderer() = default;

namespace {

// settings built in code are checked as a file's would be
std::vector<Error> validate(const RendererSettings& s) {
  std::vector<Error> errors;
  auto check = [&errors](bool ok, const char* field, const char* message) {
    if (!ok) errors.push_back(Error{"", 0, 0, field, message});
  };
  check(s.width > 0 && s.height > 0, "renderer.size", "frame size must be positive");
  check(s.camera_width >= 0 && s.camera_height >= 0, "renderer.camera_size",
        "camera window size must not be negative");
  const SceneLight& l = s.light;
  check(l.sun_direction.allFinite() && l.sun_direction.norm() > 1e-6, "renderer.sun_direction",
        "must be a finite, non-zero direction");
  check(l.sun_colour.allFinite() && l.sky_colour.allFinite() && l.fog_colour.allFinite(),
        "renderer.colours", "must be finite");
  check(l.fog_distance > 0 && std::isfinite(l.fog_distance), "renderer.fog_distance",
        "must be positive and finite");
  check(s.terrain_pixel_error > 0 && std::isfinite(s.terrain_pixel_error),
        "renderer.terrain_pixel_error", "must be positive and finite");
  check(s.feed_width >= 16 && s.feed_width <= 4096, "renderer.feed_width",
        "must lie in [16, 4096] px");
  check(s.small_view_far > 1 && std::isfinite(s.small_view_far), "renderer.small_view_far",
        "must be finite and over 1 m");
  check(s.dust_overdraw >= 0 && std::isfinite(s.dust_overdraw), "renderer.dust_overdraw",
        "must be finite and not negative");
  check(s.views.third_person_offset.allFinite() && s.views.operator_position.allFinite() &&
            std::isfinite(s.views.operator_eye_height),
        "renderer.views", "must be finite");
  return errors;
}

}  // namespace

Result<std::unique_ptr<Renderer>> Renderer::create(GlContext& context,
                                                   const RendererSettings& settings,
                                                   const Heightfield& terrain,
                                                   const TrackedVehicleSettings& vehicle,
                                                   const Scenery& scenery) {
  if (std::vector<Error> errors = validate(settings); !errors.empty()) return errors;
  if (terrain.columns < 2 || terrain.rows < 2 ||
      terrain.heights.size() != size_t(terrain.columns) * terrain.rows)
    return Error{"", 0, 0, "renderer.terrain", "heightfield is empty or inconsistent"};
  auto impl = std::make_unique<Impl>();
  impl->context = &context;
  impl->settings = settings;
  impl->vehicle = vehicle;
  impl->cameras = int(vehicle.cameras.size());
  impl->model = scenery.model;
  if (Status loaded = impl->loadModels(); !loaded) return loaded.errors();
  if (Status built = impl->buildPrograms(); !built) return built.errors();
  impl->buildScene(terrain, scenery);
  impl->buildTargets();
  if (Status lit = impl->setLight(scenery); !lit) return lit.errors();
  if (glGetError() != GL_NO_ERROR)
    return Error{"", 0, 0, "renderer", "OpenGL error while creating GPU resources"};
  return std::unique_ptr<Renderer>(new Renderer(std::move(impl)));
}

Status Renderer::Impl::loadModels() {
  if (settings.assets_dir.empty()) return Ok{};
  const std::filesystem::path dir(settings.assets_dir);
  auto model = loadModel((dir / "vehicle.gltf").string());
  if (!model) return model.errors();
  vehicle_parts = bindVehicleParts(model.value(), vehicle.road_wheels_per_side);
  auto op = loadModel((dir / "operator.gltf").string());
  if (!op) return op.errors();
  operator_model = std::move(op.value());
  return Ok{};
}

Status Renderer::Impl::buildPrograms() {
  std::vector<Error> errors;
  auto program = [&](const char* name, const std::string& vs, const char* fs) -> GLuint {
    auto p = render::buildProgram(name, vs.c_str(), fs);
    if (p) return p.value();
    errors.insert(errors.end(), p.errors().begin(), p.errors().end());
    return 0;
  };
  namespace s = render::shaders;
  const std::string lit_header = std::string("#version 450 core\n") + s::kLighting;
  lit = program("lit", lit_header + s::kLitVertex, s::kLitFragment);
  plant = program("plant", lit_header + s::kPlantVertex, s::kLitFragment);
  sky = program("sky", s::kSkyVertex, s::kSkyFragment);
  quad = program("hud", s::kQuadVertex, s::kQuadFragment);
  image = program("hud_image", s::kQuadVertex, s::kImageFragment);
  feed = program("feed", s::kFeedVertex, s::kFeedFragment);
  if (!errors.empty()) return errors;
  return Ok{};
}

// the ground, the plants, the batch the moving things go into, and where the operator stands
void Renderer::Impl::buildScene(const Heightfield& ground, const Scenery& scenery) {
  terrain.emplace(ground, scenery.surfaces);
  vegetation.emplace(scenery.plants, settings.assets_dir, plant, scenery.wind.head<2>().norm());
  markers.setGround(ground);
  const float cell = float(render::TerrainMesh::kChunkQuads * ground.spacing);
  batch.emplace(float(ground.minX()), float(ground.minY()), cell,
                int(std::ceil(ground.width() / cell)), int(std::ceil(ground.depth() / cell)));
  const Vec3& op = settings.views.operator_position;
  operator_ground = render::nearestSampleHeight(ground, op.x(), op.y());
  operator_feet = {float(op.x()), float(op.y()), float(operator_ground)};
}

// the HUD's layout and the framebuffers: the screen and the small views' atlases
void Renderer::Impl::buildTargets() {
  cam_w = settings.camera_width > 0 ? settings.camera_width : settings.width / kCameraSlotsAcross;
  cam_h = settings.camera_height > 0 ? settings.camera_height
                                     : cam_w * settings.height / settings.width;
  layout = layoutHud(settings.width, settings.height, cam_w, cam_h, cameras);
  for (const CameraMount& m : vehicle.cameras) names.push_back(m.name);
  names.push_back("third_person");
  names.push_back("operator");
  screen = makeTarget(settings.width, settings.height);
  for (Target& t : atlas) t = makeTarget(cam_w * viewCount(cameras), cam_h);
  for (auto& r : rendered_frame) r.assign(viewCount(cameras), -1);

  glCreateVertexArrays(1, &empty_vao);
  glCreateBuffers(1, &quad_vbo);
  glCreateVertexArrays(1, &quad_vao);
  glVertexArrayVertexBuffer(quad_vao, 0, quad_vbo, 0, sizeof(QuadVertex));
  glEnableVertexArrayAttrib(quad_vao, 0);
  glVertexArrayAttribFormat(quad_vao, 0, 2, GL_FLOAT, GL_FALSE, 0);
  glVertexArrayAttribBinding(quad_vao, 0, 0);
  glEnableVertexArrayAttrib(quad_vao, 1);
  glVertexArrayAttribFormat(quad_vao, 1, 4, GL_UNSIGNED_BYTE, GL_TRUE, 8);
  glVertexArrayAttribBinding(quad_vao, 1, 0);
}

// the wind for the plants; then the light
Status Renderer::Impl::setLight(const Scenery& scenery) {
  const Eigen::Vector2f wind = scenery.wind.head<2>().cast<float>();
  glProgramUniform2fv(plant, glGetUniformLocation(plant, "u_wind"), 1, wind.data());
  for (GLuint p : {quad, image})
    glProgramUniform2f(p, glGetUniformLocation(p, "u_screen"), float(settings.width),
                       float(settings.height));
  return applyLight();
}

// sun, sky and fog for every lit program, the dust's light and the markers' fog
Status Renderer::Impl::applyLight() {
  const SceneLight& light = settings.light;
  const Eigen::Vector3f sun = light.sun_direction.normalized().cast<float>();
  const Eigen::Vector3f sun_colour = toVector(light.sun_colour);
  const Eigen::Vector3f sky_colour = toVector(light.sky_colour);
  const Eigen::Vector3f fog = toVector(light.fog_colour);
  // exp(-(d k)^2) = 2 % at the fog distance
  const float density = 1.978f / float(std::max(1.0, light.fog_distance));
  for (GLuint p : {lit, plant, sky}) {
    glProgramUniform3fv(p, glGetUniformLocation(p, "u_sun_dir"), 1, sun.data());
    glProgramUniform3fv(p, glGetUniformLocation(p, "u_sun_color"), 1, sun_colour.data());
    glProgramUniform3fv(p, glGetUniformLocation(p, "u_sky_color"), 1, sky_colour.data());
    glProgramUniform3fv(p, glGetUniformLocation(p, "u_fog_color"), 1, fog.data());
    glProgramUniform1f(p, glGetUniformLocation(p, "u_fog_density"), density);
  }
  // dust scatters: lit like an upward surface half turned to the sun, plus the sky
  const Eigen::Vector3f dust_light =
      sun_colour * (0.5f + 0.5f * std::max(sun.z(), 0.0f)) + sky_colour * 0.7f;
  auto made = render::DustRenderer::create(dust_light, fog, density);
  if (!made) return made.errors();
  dust = std::move(made.value());
  return markers.build(density);
}

ViewCamera Renderer::Impl::cameraFor(int view, const SimSnapshot& snap, int w, int h,
                                     bool small) const {
  const ViewPose pose =
      free_camera && !small
          ? *free_camera
          : viewPose(view, snap.vehicle.chassis, vehicle.cameras, settings.views, operator_ground);
  const float far_plane = small ? float(settings.small_view_far) : 400.0f;
  return ViewCamera::look(toVector(pose.eye), toVector(pose.forward), toVector(pose.up),
                          float(pose.fov_deg), float(w) / float(h), float(pose.near_plane),
                          far_plane, h);
}

void Renderer::Impl::placeScene(const SimSnapshot& snap) {
  batch->clear();
  placeVehicle(snap.vehicle);
  placeOperator(toVector(snap.vehicle.chassis.position));
  for (const BodySnapshot& body : snap.bodies) placeBody(body);
  for (const RopeSnapshot& rope : snap.ropes) placeRope(rope);
  batch->upload();
}

void Renderer::Impl::placeVehicle(const VehicleSnapshot& v) {
  const Eigen::Matrix3f chassis_r = toMatrix(v.chassis.orientation);
  const Eigen::Vector3f chassis_t = toVector(v.chassis.position);
  auto onChassis = [&](const ModelPart* mesh, const Eigen::Vector3f& centre,
                       const Eigen::Vector3f& size, uint32_t color) {
    batch->add({mesh, chassis_r, chassis_r * centre + chassis_t, size, color});
  };
  if (vehicle_parts.empty()) {
    const TrackedVehicleSettings& s = vehicle;
    onChassis(&cube, {0, 0, float(s.hull_bottom + 0.5 * s.hull_size.z())}, toVector(s.hull_size),
              rgba(168, 150, 62));
    const float length = float(s.contactLength() + 2 * (s.idler_offset + s.idler_radius));
    const float height =
        float(std::max(2 * s.road_wheel_radius, s.idler_lift + 2 * s.idler_radius));
    for (int side = 0; side < 2; ++side) {
      Placement track{
          &cube, chassis_r, {}, {length, float(s.track_width), height}, rgba(52, 50, 46)};
      track.translation = chassis_r * Eigen::Vector3f(0, float((side ? -0.5 : 0.5) * s.track_gauge),
                                                      0.5f * height) +
                          chassis_t;
      track.belt = true;
      track.belt_offset = -(side ? belt_right : belt_left);
      batch->add(track);
    }
    for (const CameraMount& m : s.cameras)
      onChassis(&cube, toVector(m.position), Eigen::Vector3f::Constant(0.14f), rgba(25, 25, 28));
    return;
  }
  for (const BoundPart& b : vehicle_parts) {
    Placement p{&b.part, chassis_r, chassis_t};
    if (b.binding == Binding::Wheel) {
      // the snapshot lists per side: front idler, road wheels front to back, rear idler
      const int per_side = int(v.wheels.size() / 2);
      const bool idlers = per_side == vehicle.road_wheels_per_side + 2;
      const int index = b.side * per_side + b.road + (idlers ? 1 : 0);
      if (b.road >= (idlers ? -1 : 0) && index < (b.side + 1) * per_side) {
        p.rotation = toMatrix(v.wheels[index].orientation);
        p.translation = toVector(v.wheels[index].position);
      } else {
        p.translation += chassis_r * b.part.origin.cast<float>();
      }
    }
    p.belt = b.binding == Binding::LeftBelt || b.binding == Binding::RightBelt;
    // the belt's u grows the way the belt moves when driving forwards: shade u - travel
    p.belt_offset = -(b.binding == Binding::LeftBelt ? belt_left : belt_right);
    batch->add(p);
  }
}

// the operator stands still and turns to face the vehicle
void Renderer::Impl::placeOperator(const Eigen::Vector3f& vehicle_at) {
  const Eigen::Vector3f to_vehicle = vehicle_at - operator_feet;
  const Eigen::Matrix3f facing =
      Eigen::AngleAxisf(std::atan2(to_vehicle.y(), to_vehicle.x()), Eigen::Vector3f::UnitZ())
          .toRotationMatrix();
  if (operator_model) {
    for (const ModelPart& part : operator_model->parts) batch->add({&part, facing, operator_feet});
    return;
  }
  const uint32_t vest = rgba(240, 110, 20), trousers = rgba(40, 48, 70);
  batch->add({&cube,
              facing,
              operator_feet + Eigen::Vector3f(0, 0, 0.43f),
              {0.22f, 0.34f, 0.86f},
              trousers});
  batch->add(
      {&cube, facing, operator_feet + Eigen::Vector3f(0, 0, 1.16f), {0.26f, 0.42f, 0.6f}, vest});
  batch->add({&sphere, facing, operator_feet + Eigen::Vector3f(0, 0, 1.6f),
              Eigen::Vector3f::Constant(0.12f), rgba(220, 180, 150)});
}

const ModelPart& Renderer::Impl::hullMesh(ShapeId id) {
  if (hulls.size() < model.shapes.size()) hulls.resize(model.shapes.size());
  std::optional<ModelPart>& hull = hulls[id.index];
  if (!hull) {
    std::vector<Eigen::Vector3f> points;
    for (const Vec3& q : model.shape(id).hull_points) points.push_back(toVector(q));
    hull = render::makeConvexHull(points);
  }
  return *hull;
}

void Renderer::Impl::placeBody(const BodySnapshot& body) {
  if (!body.shape.valid() || body.shape.index >= model.shapes.size()) return;
  uint32_t color = rgba(150, 146, 138);  // concrete
  if (body.role == BodyRole::Debris) {
    const int shade = 100 + int(body.id.index * 2654435761u >> 27);  // 100 .. 131, stable per body
    color = rgba(shade + 12, shade + 4, shade - 6);
  } else if (body.role == BodyRole::Prop) {
    if (placeProp(body)) return;
    color = rgba(140, 100, 60);
  } else if (body.role == BodyRole::Fragment) {
    // the snapshot has no material: a pale, stable shade per piece tells them apart
    const int shade = 150 + int(body.id.index * 2246822519u >> 27);  // 150 .. 181
    color = rgba(shade + 14, shade, shade - 22);
  } else if (body.role != BodyRole::Obstacle) {
    return;  // terrain and the vehicle's own bodies are drawn from their own data
  }
  Placement p{nullptr, toMatrix(body.pose.orientation), toVector(body.pose.position)};
  p.rgba = color;
  const ShapeInfo& shape = model.shape(body.shape);
  if (shape.kind == ShapeKind::Box) {
    p.mesh = &cube;
    p.scale = 2.0f * toVector(shape.half_extents);
  } else if (shape.kind == ShapeKind::Sphere) {
    p.mesh = &sphere;
    p.scale = Eigen::Vector3f::Constant(float(shape.radius));
  } else if (shape.kind == ShapeKind::ConvexHull) {
    p.mesh = &hullMesh(body.shape);
  } else {
    return;
  }
  batch->add(p);
}

const Renderer::Impl::PropModel* Renderer::Impl::propModel(MeshId mesh) {
  const std::string* path = model.mesh(mesh);
  if (!path || path->empty()) return nullptr;
  if (prop_models.size() < model.meshes.size()) {
    prop_models.resize(model.meshes.size());
    prop_model_tried.resize(model.meshes.size(), false);
  }
  if (!prop_model_tried[mesh.index]) {
    prop_model_tried[mesh.index] = true;
    auto loaded = loadModel(*path);
    if (loaded) {
      PropModel m{std::move(loaded.value())};
      for (const ModelPart& part : m.model.parts)
        for (const Eigen::Vector3f& q : part.positions) {
          m.min = m.min.cwiseMin(q);
          m.max = m.max.cwiseMax(q);
        }
      prop_models[mesh.index] = std::move(m);
    } else {
      logWarning("prop model " + *path +
                 " not loaded, drawing its box: " + loaded.describeErrors());
    }
  }
  return prop_models[mesh.index] ? &*prop_models[mesh.index] : nullptr;
}

// A prop's body is a box of the prop's size centred on its pose; the model's origin is its
// footprint centre on the ground. Its own bounds scale it to the box, axis by axis.
bool Renderer::Impl::placeProp(const BodySnapshot& body) {
  const ShapeInfo& shape = model.shape(body.shape);
  if (settings.assets_dir.empty() || shape.kind != ShapeKind::Box) return false;
  const PropModel* prop = propModel(body.mesh);
  if (!prop) return false;
  const Eigen::Vector3f size = 2.0f * toVector(shape.half_extents);
  const Eigen::Vector3f extent = prop->max - prop->min;
  Eigen::Vector3f scale;
  for (int i = 0; i < 3; ++i) scale[i] = extent[i] > 1e-6f ? size[i] / extent[i] : 1.0f;
  const Eigen::Matrix3f rotation = toMatrix(body.pose.orientation);
  // the lowest point of the model rests on the bottom of the box
  const Eigen::Vector3f offset(0, 0, -0.5f * size.z() - scale.z() * prop->min.z());
  const Eigen::Vector3f translation = toVector(body.pose.position) + rotation * offset;
  for (const ModelPart& part : prop->model.parts) batch->add({&part, rotation, translation, scale});
  return true;
}

// A taut rope is straight. A slack one hangs as a parabola whose length is about the rope's:
// sag = sqrt(3/16 (L^2 - d^2)), which is sqrt(3 d (L - d) / 8) for small slack.
void Renderer::Impl::placeRope(const RopeSnapshot& rope) {
  constexpr int kSegments = 16;
  constexpr float kThickness = 0.05f;  // m
  const Eigen::Vector3f a = toVector(rope.anchor_vehicle), b = toVector(rope.anchor_load);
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
    batch->add(
        {&cube, r, 0.5f * (p0 + p1), {len + kThickness, kThickness, kThickness}, kRopeColor});
  }
}

void Renderer::Impl::drawView(const ViewCamera& camera, bool small, const Rect& viewport,
                              const std::vector<int>& keep, render::DrawCounters& counters) {
  glViewport(viewport.x, viewport.y, viewport.w, viewport.h);
  glEnable(GL_SCISSOR_TEST);
  glScissor(viewport.x, viewport.y, viewport.w, viewport.h);
  glDepthMask(GL_TRUE);
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT);  // the sky covers every pixel the geometry leaves
  // slots already holding a camera image get depth 0, so this view draws around them
  glClearDepth(0.0);
  for (int v : keep) {
    const Rect r = glRect(layout.slots[v]);
    glScissor(r.x, r.y, r.w, r.h);
    glClear(GL_DEPTH_BUFFER_BIT);
  }
  glDisable(GL_SCISSOR_TEST);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);
  glDisable(GL_BLEND);

  glUseProgram(lit);
  glUniformMatrix4fv(glGetUniformLocation(lit, "u_view_proj"), 1, GL_FALSE,
                     camera.view_proj.data());
  glUniform3fv(glGetUniformLocation(lit, "u_eye"), 1, camera.eye.data());
  batch->draw(camera, counters);  // the vehicle first: it hides much of the ground behind it

  glUseProgram(plant);
  glUniformMatrix4fv(glGetUniformLocation(plant, "u_view_proj"), 1, GL_FALSE,
                     camera.view_proj.data());
  glUniform3fv(glGetUniformLocation(plant, "u_eye"), 1, camera.eye.data());
  glUniform1f(glGetUniformLocation(plant, "u_time"), float(last_time));
  vegetation->draw(camera, small, counters);

  glUseProgram(lit);
  terrain->draw(camera, float(settings.terrain_pixel_error), counters);

  glUseProgram(sky);
  const Eigen::Matrix4f inverse = camera.view_proj.inverse();
  glUniformMatrix4fv(glGetUniformLocation(sky, "u_inverse_view_proj"), 1, GL_FALSE, inverse.data());
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  glBindVertexArray(empty_vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  counters.draw_calls += 1;
  counters.triangles += 1;

  // translucent last: depth-tested against the scene (and the kept slots' depth 0), no writes
  markers.draw(camera, float(settings.terrain_pixel_error), counters);  // over the sky too
  dust.draw(camera, viewport.w, viewport.h, float(settings.dust_overdraw), counters);
}

namespace {

void pushQuad(std::vector<QuadVertex>& out, const HudQuad& q) {
  for (const auto& [x, y] : {std::pair{q.x0, q.y0},
                             {q.x1, q.y0},
                             {q.x1, q.y1},
                             {q.x0, q.y0},
                             {q.x1, q.y1},
                             {q.x0, q.y1}})
    out.push_back({x, y, q.rgba});
}

// The scenario's objectives, top left below the camera row, and the outcome once the run ends.
}  // namespace

std::vector<int> Renderer::Impl::composeSlots(const HudState& hud, bool linked,
                                              render::DrawCounters& counters) {
  const int shown = int((frame + 1) % 2);  // the atlas the previous frame drew
  std::vector<int> views;
  std::vector<int> sources;  // the atlas each slot's image comes from
  std::vector<QuadVertex> vertices;
  const auto add = [&](int v, int atlas_index) {
    const Rect& r = layout.slots[v];
    views.push_back(v);
    sources.push_back(atlas_index);
    pushQuad(vertices, {float(r.x), float(r.y), float(r.x + r.w), float(r.y + r.h), 0});
  };
  for (int v = 0; v < int(layout.slots.size()); ++v) {
    // a view that was active last frame has no fresh image yet: its slot shows the main view;
    // on a radio link the cameras' slots show what the link delivered instead
    if (linked && v < cameras) continue;
    if (hasSlot(hud, v) && rendered_frame[shown][v] == frame - 1) add(v, shown);
  }
  if (views.empty()) return views;
  glNamedBufferData(quad_vbo, GLsizeiptr(vertices.size() * sizeof(QuadVertex)), vertices.data(),
                    GL_STREAM_DRAW);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glViewport(0, 0, settings.width, settings.height);
  glBindVertexArray(quad_vao);
  glUseProgram(image);
  const GLint offset = glGetUniformLocation(image, "u_offset");
  for (size_t i = 0; i < views.size(); ++i) {
    glBindTextureUnit(0, atlas[sources[i]].color);
    const Rect slot = glRect(layout.slots[views[i]]);
    const Rect region = atlasRegion(views[i]);
    glUniform2i(offset, region.x - slot.x, region.y - slot.y);
    glDrawArrays(GL_TRIANGLES, GLint(i * 6), 6);
  }
  counters.draw_calls += int(views.size());
  counters.triangles += int64_t(views.size() * 2);
  return views;
}

bool Renderer::Impl::startLink() {
  if (feeds) return true;
  if (feeds_failed) return false;
  Result<std::unique_ptr<render::FeedScreen>> made = render::FeedScreen::create(cameras, feed);
  if (!made) {
    logWarning("the video link cannot start, so the feeds are shown as rendered: " +
               made.describeErrors());
    feeds_failed = true;
    return false;
  }
  feeds = std::move(made).value();
  const int w = std::max(16, settings.feed_width);
  main_capture = makeTarget(w, std::max(9, w * settings.height / settings.width));
  slot_pending.assign(size_t(cameras), -1.0);
  return true;
}

// last frame's camera images are rasterised by now: they go on the link, and what has arrived
// by this frame's time is shown
void Renderer::Impl::sendCaptures(const SimSnapshot& snap, int active_feed) {
  VideoLink& link = feeds->link();
  if (main_pending.feed >= 0)
    link.send(main_pending.feed,
              readTexture(main_capture.color, main_capture.width, main_capture.height),
              main_pending.time, snap.link, active_feed);
  main_pending = {};
  const Target& last = atlas[size_t((frame + 1) % 2)];
  if (std::any_of(slot_pending.begin(), slot_pending.end(), [](double t) { return t >= 0; })) {
    const Image all = readTexture(last.color, last.width, last.height);
    for (int v = 0; v < cameras; ++v) {
      if (slot_pending[size_t(v)] < 0) continue;
      link.send(v, atlasSlot(all, v), slot_pending[size_t(v)], snap.link, active_feed);
      slot_pending[size_t(v)] = -1.0;
    }
  }
  feeds->update(snap.time, snap.link, active_feed);
}

// the frame time, and the track belts moved on by the simulated time since the last frame
void Renderer::Impl::advanceClocks(const SimSnapshot& snap, Clock::time_point start) {
  if (last_start) frame_ms = std::chrono::duration<double, std::milli>(start - *last_start).count();
  last_start = start;
  const double dt = std::isnan(last_time) ? 0.0 : std::clamp(snap.time - last_time, 0.0, 0.25);
  last_time = snap.time;
  belt_left += float(snap.vehicle.left_track_speed * dt);
  belt_right += float(snap.vehicle.right_track_speed * dt);
}

// the active feed's slot shows this frame's main view in miniature (the overlay dims it and says
// so), from a blit of the part below the camera row instead of another pass
void Renderer::Impl::miniatureOfMainView(const HudState& hud) {
  const Rect slot = glRect(layout.slots[hud.active_view]);
  const int top = cameras > 0 ? layout.slots[0].h : 0;
  const int height = settings.height - top;
  const int width = std::min(settings.width, height * slot.w / std::max(1, slot.h));
  const int x0 = (settings.width - width) / 2;
  glBlitNamedFramebuffer(screen.fbo, screen.fbo, x0, 0, x0 + width, height, slot.x, slot.y,
                         slot.x + slot.w, slot.y + slot.h, GL_COLOR_BUFFER_BIT, GL_LINEAR);
}

// whether camera `feed` sends a picture taken now (the active one from the main capture, the
// others from the atlas); a due one is read back and sent next frame
bool Renderer::Impl::captureDue(int feed, const SimSnapshot& snap, int active_feed) {
  if (!feeds->link().due(feed, snap.time, snap.link, active_feed)) return false;
  if (feed == active_feed)
    main_pending = {feed, snap.time};
  else
    slot_pending[size_t(feed)] = snap.time;
  return true;
}

// the cameras' small windows from the link; black until a first picture arrives
void Renderer::Impl::drawFeedSlots(const HudState& hud) {
  for (int v = 0; v < cameras; ++v) {
    if (!hasSlot(hud, v)) continue;
    const Rect r = glRect(layout.slots[v]);
    if (feeds->draw(v, r)) continue;
    // no picture has come yet: black. The scissor is for this clear alone; left on, the last
    // view's rectangle clipped the feeds away and the slots showed the main view's sky.
    glEnable(GL_SCISSOR_TEST);
    glScissor(r.x, r.y, r.w, r.h);
    const float black[4] = {0, 0, 0, 1};
    glClearBufferfv(GL_COLOR, 0, black);
    glDisable(GL_SCISSOR_TEST);
  }
}

void Renderer::Impl::drawOverlay(const HudState& hud, const SimSnapshot& snap,
                                 render::DrawCounters& counters) {
  const HudReadout readout{snap.time, snap.vehicle.ground_speed, snap.vehicle.gear,
                           snap.vehicle.handbrake, frame_ms};
  std::vector<QuadVertex> vertices;
  std::vector<HudQuad> quads = buildHudOverlay(layout, hud, names, readout);
  if (feeds && snap.link.settings.kind != LinkKind::Off)
    appendFeedBadges(quads, layout, hud, feeds->badges());
  for (const HudQuad& q : quads) pushQuad(vertices, q);
  // respecifying orphans the slot quads' storage, which their queued draws keep using
  glNamedBufferData(quad_vbo, GLsizeiptr(vertices.size() * sizeof(QuadVertex)), vertices.data(),
                    GL_STREAM_DRAW);
  glViewport(0, 0, settings.width, settings.height);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glBindVertexArray(quad_vao);
  glUseProgram(quad);
  glDrawArrays(GL_TRIANGLES, 0, GLsizei(vertices.size()));
  counters.draw_calls += 1;
  counters.triangles += int64_t(vertices.size() / 3);
}

FrameStats Renderer::render(const SimSnapshot& snap, const HudState& hud_in, UiLayer* ui) {
  Impl& m = *impl_;
  const Clock::time_point start = Clock::now();
  m.advanceClocks(snap, start);

  HudState hud = hud_in;
  hud.active_view = cycleView(hud.active_view, 0, viewCount(m.cameras));
  m.placeScene(snap);
  m.dust.setSprites(snap.dust);
  m.markers.setObjectives(snap.objectives);

  FrameStats stats;
  render::DrawCounters hud_counters;
  auto pass = [&](int view, bool main, const Rect& viewport, const std::vector<int>& keep) {
    const Clock::time_point t0 = Clock::now();
    render::DrawCounters c;
    m.drawView(m.cameraFor(view, snap, viewport.w, viewport.h, !main), !main, viewport, keep, c);
    stats.views.push_back({view, main, c.draw_calls, c.triangles, msSince(t0)});
    stats.passes += 1;
    stats.draw_calls += c.draw_calls;
    stats.triangles += c.triangles;
  };
  // on a radio link the operator sees the cameras only as the link delivers them (a review's
  // free camera looks at the world itself)
  const bool linked =
      m.cameras > 0 && snap.link.settings.kind != LinkKind::Off && !m.free_camera && m.startLink();
  const int active_feed = hud.active_view < m.cameras ? hud.active_view : -1;
  if (linked) m.sendCaptures(snap, active_feed);

  // Screen first: the previous frame's camera images, then the main view around them, then
  // the overlay. Its rasterisation then overlaps the binning of the small views.
  glBindFramebuffer(GL_FRAMEBUFFER, m.screen.fbo);
  const Rect full{0, 0, m.settings.width, m.settings.height};
  if (linked && active_feed >= 0) {
    const float black[4] = {0, 0, 0, 1};
    glClearBufferfv(GL_COLOR, 0, black);
    m.feeds->draw(active_feed, full);
    m.composeSlots(hud, linked, hud_counters);
  } else {
    const std::vector<int> shown = m.composeSlots(hud, linked, hud_counters);
    pass(hud.active_view, true, full, shown);
  }
  if (linked) m.drawFeedSlots(hud);
  if (m.activeSlotShown(hud)) m.miniatureOfMainView(hud);
  const int current = int(m.frame % 2);
  m.drawOverlay(hud, snap, hud_counters);
  stats.draw_calls += hud_counters.draw_calls;
  stats.triangles += hud_counters.triangles;

  // the small views for the next frame; on a link only the cameras whose next frame is due
  glBindFramebuffer(GL_FRAMEBUFFER, m.atlas[current].fbo);
  for (int v = 0; v < int(m.layout.slots.size()); ++v) {
    if (!m.hasSlot(hud, v) || (linked && v < m.cameras && !m.captureDue(v, snap, active_feed)))
      continue;
    pass(v, false, m.atlasRegion(v), {});
    m.rendered_frame[current][v] = m.frame;
  }
  if (linked && active_feed >= 0 && m.captureDue(active_feed, snap, active_feed)) {
    glBindFramebuffer(GL_FRAMEBUFFER, m.main_capture.fbo);
    pass(active_feed, true, {0, 0, m.main_capture.width, m.main_capture.height}, {});
  }
  // the training layer last, over everything, so screenshots show what the trainee saw
  if (ui && ui->frameOpen()) {
    glBindFramebuffer(GL_FRAMEBUFFER, m.screen.fbo);
    glViewport(0, 0, m.settings.width, m.settings.height);
    ui->draw();
  }
  if (m.context->hasWindow()) {
    int w = 0, h = 0;
    m.context->drawableSize(w, h);
    glBlitNamedFramebuffer(m.screen.fbo, 0, 0, 0, m.settings.width, m.settings.height, 0, 0, w, h,
                           GL_COLOR_BUFFER_BIT, GL_LINEAR);
    m.context->swapBuffers();
  }
  ++m.frame;
  stats.submit_ms = msSince(start);
  return stats;
}

void Renderer::finish() {
  glFinish();
}

Status Renderer::setLight(const SceneLight& light) {
  impl_->settings.light = light;
  return impl_->applyLight();
}

void Renderer::setFreeCamera(std::optional<ViewPose> pose) {
  impl_->free_camera = std::move(pose);
}

Image Renderer::readFramebuffer() {
  return readTexture(impl_->screen.color, impl_->settings.width, impl_->settings.height);
}

Image Renderer::readFramebuffer(int max_width) {
  Impl& m = *impl_;
  const int w = m.settings.width, h = m.settings.height;
  if (w <= max_width) return readFramebuffer();
  // scaled by the rasteriser, so that a quarter of the pixels is read and copied
  const int small_h = std::max(1, max_width * h / w);
  if (m.preview.width != max_width || m.preview.height != small_h) {
    if (m.preview.fbo) destroyTarget(m.preview);
    m.preview = makeTarget(max_width, small_h);
  }
  glBlitNamedFramebuffer(m.screen.fbo, m.preview.fbo, 0, 0, w, h, 0, 0, max_width, small_h,
                         GL_COLOR_BUFFER_BIT, GL_LINEAR);
  return readTexture(m.preview.color, max_width, small_h);
}

Image Renderer::readSlotImage(int view) {
  return readSlotImages({&view, 1}).front();
}

std::vector<Image> Renderer::readSlotImages(std::span<const int> views) {
  const Impl& m = *impl_;
  const Target& atlas = m.atlas[m.frame % 2];  // the one the last frame showed
  const Image all = readTexture(atlas.color, atlas.width, atlas.height);
  std::vector<Image> out;
  for (int view : views) out.push_back(m.atlasSlot(all, cycleView(view, 0, viewCount(m.cameras))));
  return out;
}

const VideoLink* Renderer::videoLink() const {
  return impl_->feeds ? &impl_->feeds->link() : nullptr;
}

const std::vector<std::string>& Renderer::viewNames() const {
  return impl_->names;
}
const HudLayout& Renderer::layout() const {
  return impl_->layout;
}

std::optional<RenderQuality> renderQualityOf(const std::string& name) {
  for (RenderQuality q : {RenderQuality::Low, RenderQuality::Medium, RenderQuality::High})
    if (name == renderQualityName(q)) return q;
  return std::nullopt;
}

const char* renderQualityName(RenderQuality quality) {
  switch (quality) {
    case RenderQuality::Low:
      return "low";
    case RenderQuality::Medium:
      return "medium";
    case RenderQuality::High:
      return "high";
  }
  return "high";
}

void applyQuality(RendererSettings& settings, RenderQuality quality) {
  // the three costs that grow with the scene: the terrain's triangles (its LOD follows the
  // error allowed on screen), the dust's blended fragments, and what the five small windows
  // draw out to their far plane; by Low, Medium, High
  struct Level {
    double pixel_error, dust_share, small_view_far_m;
  };
  constexpr Level kLevels[] = {{4.0, 1.0 / 3.0, 40.0}, {2.0, 2.0 / 3.0, 60.0}, {1.0, 1.0, 80.0}};
  const Level& level = kLevels[static_cast<int>(quality)];
  settings.terrain_pixel_error = level.pixel_error;
  settings.dust_overdraw = RendererSettings{}.dust_overdraw * level.dust_share;
  settings.small_view_far = level.small_view_far_m;
}

}  // namespace rcvsim
