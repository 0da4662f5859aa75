#include "rcvsim/render/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "camera_atlas.h"
#include "feed_pipeline.h"
#include "hud_compositor.h"
#include "pass_timer.h"
#include "rcvsim/core/log.h"
#include "render_target.h"
#include "scene_extractor.h"
#include "view_pass.h"

namespace rcvsim {

using render::CameraAtlas;
using render::DrawCounters;
using render::HudCompositor;
using render::Pass;
using render::RenderTarget;
using render::ViewCamera;
using Clock = std::chrono::steady_clock;

namespace {

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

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
  check(s.main_view_far > 1 && std::isfinite(s.main_view_far), "renderer.main_view_far",
        "must be finite and over 1 m");
  check(s.dust_overdraw >= 0 && std::isfinite(s.dust_overdraw), "renderer.dust_overdraw",
        "must be finite and not negative");
  check(s.views.third_person_offset.allFinite() && s.views.operator_position.allFinite() &&
            std::isfinite(s.views.operator_eye_height),
        "renderer.views", "must be finite");
  return errors;
}

}  // namespace

// A frame is a list of passes (see pass_timer.h), each a part of its own: the scene extractor
// makes the snapshot a draw list, the view pass draws a camera, the feed pipeline carries the
// cameras over the radio link, the HUD compositor puts the pictures and the overlay together.
struct Renderer::Impl {
  GlContext* context = nullptr;
  RendererSettings settings;
  TrackedVehicleSettings vehicle;
  int cameras = 0;
  std::vector<std::string> names;
  HudLayout layout;
  double operator_ground = 0.0;

  std::optional<render::SceneExtractor> extractor;
  render::DrawList scene;  // this frame's, kept for its capacity
  std::unique_ptr<render::ViewPass> view_pass;
  std::unique_ptr<HudCompositor> compositor;
  std::optional<render::PassTimer> timer;
  RenderTarget screen;
  RenderTarget preview;  // the HUD frame made smaller for a reader that wants less (a station)
  CameraAtlas atlas;
  int64_t frame = 0;

  // the radio link's video side, made on the first frame a snapshot has a link
  std::unique_ptr<render::FeedPipeline> feeds;
  bool feeds_failed = false;

  std::optional<Clock::time_point> last_start;
  double frame_ms = 0.0;
  std::vector<PassTime> pass_times;  // the last frame's, for the readout
  bool last_linked = false;          // the last frame showed the cameras as the link delivered them
  std::optional<ViewPose> free_camera;  // the main view's camera while reviewing

  void buildLayout();
  ViewCamera cameraFor(int view, const SimSnapshot& snap, int w, int h, bool small) const;
  /// GL rectangle (lower-left origin) of a top-left-origin screen rectangle.
  Rect glRect(const Rect& r) const { return {r.x, settings.height - r.y - r.h, r.w, r.h}; }
  bool hasSlot(const HudState& hud, int view) const {
    return view != hud.active_view && !layout.slots[view].empty() && (hud.slot_mask & (1u << view));
  }
  bool activeSlotShown(const HudState& hud) const {
    const int v = hud.active_view;
    return v < int(layout.slots.size()) && !layout.slots[v].empty() && (hud.slot_mask & (1u << v));
  }
  bool startLink();
  void drawView(int view, bool main, const Rect& viewport, const SimSnapshot& snap,
                FrameStats& stats);
  std::vector<HudCompositor::Copy> slotPictures(const HudState& hud, bool linked) const;
  void composeOverlay(const HudState& hud, const SimSnapshot& snap, bool linked,
                      DrawCounters& counters);
  void drawCameras(const HudState& hud, const SimSnapshot& snap, bool linked, int active_feed,
                   FrameStats& stats);
};

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::~Renderer() {
  // none of its programs stays bound: one deleted while bound lives on as the current program,
  // and the UI layer, which puts back the program it found, then binds a name that is gone
  // (GL_INVALID_VALUE, seen as a failed renderer build in the editor's window)
  glUseProgram(0);
  glBindVertexArray(0);
}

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
  Impl& m = *impl;
  m.context = &context;
  m.settings = settings;
  m.vehicle = vehicle;
  m.cameras = int(vehicle.cameras.size());
  const Vec3& op = settings.views.operator_position;
  m.operator_ground = render::nearestSampleHeight(terrain, op.x(), op.y());
  auto extractor = render::SceneExtractor::create(
      {settings.assets_dir, vehicle, scenery.model,
       Eigen::Vector3f(float(op.x()), float(op.y()), float(m.operator_ground))});
  if (!extractor) return extractor.errors();
  m.extractor.emplace(std::move(extractor).value());
  auto view_pass = render::ViewPass::create(settings, terrain, scenery);
  if (!view_pass) return view_pass.errors();
  m.view_pass = std::move(view_pass).value();
  auto compositor = HudCompositor::create(settings.width, settings.height);
  if (!compositor) return compositor.errors();
  m.compositor = std::move(compositor).value();
  m.buildLayout();
  m.timer.emplace(settings.gpu_timers, settings.serial_pass_timing);
  if (glGetError() != GL_NO_ERROR)
    return Error{"", 0, 0, "renderer", "OpenGL error while creating GPU resources"};
  return std::unique_ptr<Renderer>(new Renderer(std::move(impl)));
}

// the HUD's layout and the framebuffers: the screen and the small views' atlases
void Renderer::Impl::buildLayout() {
  const int cam_w =
      settings.camera_width > 0 ? settings.camera_width : settings.width / kCameraSlotsAcross;
  const int cam_h = settings.camera_height > 0 ? settings.camera_height
                                               : cam_w * settings.height / settings.width;
  layout = layoutHud(settings.width, settings.height, cam_w, cam_h, cameras);
  for (const CameraMount& m : vehicle.cameras) names.push_back(m.name);
  names.push_back("third_person");
  names.push_back("operator");
  screen = RenderTarget(settings.width, settings.height);
  atlas = CameraAtlas(viewCount(cameras), cam_w, cam_h);
}

ViewCamera Renderer::Impl::cameraFor(int view, const SimSnapshot& snap, int w, int h,
                                     bool small) const {
  const ViewPose pose =
      free_camera && !small
          ? *free_camera
          : viewPose(view, snap.vehicle.chassis, vehicle.cameras, settings.views, operator_ground);
  const float far_plane = float(small ? settings.small_view_far : settings.main_view_far);
  return ViewCamera::look(render::toFloat(pose.eye), render::toFloat(pose.forward),
                          render::toFloat(pose.up), float(pose.fov_deg), float(w) / float(h),
                          float(pose.near_plane), far_plane, h);
}

void Renderer::Impl::drawView(int view, bool main, const Rect& viewport, const SimSnapshot& snap,
                              FrameStats& stats) {
  const Clock::time_point t0 = Clock::now();
  DrawCounters c;
  view_pass->draw(cameraFor(view, snap, viewport.w, viewport.h, !main), !main, viewport, c);
  stats.views.push_back({view, main, c.draw_calls, c.triangles, msSince(t0)});
  stats.passes += 1;
  stats.draw_calls += c.draw_calls;
  stats.triangles += c.triangles;
}

// The pictures last frame drew into its atlas, for their slots. A view that was active last
// frame has none yet: its slot shows the main view. On a radio link the cameras' slots show
// what the link delivered instead.
std::vector<HudCompositor::Copy> Renderer::Impl::slotPictures(const HudState& hud,
                                                              bool linked) const {
  std::vector<HudCompositor::Copy> copies;
  const RenderTarget& last = atlas.drawnIn(frame - 1);
  for (int v = 0; v < int(layout.slots.size()); ++v) {
    if (linked && v < cameras) continue;
    if (hasSlot(hud, v) && atlas.wasDrawn(frame - 1, v))
      copies.push_back({last.colour(), atlas.region(v), glRect(layout.slots[v])});
  }
  return copies;
}

bool Renderer::Impl::startLink() {
  if (feeds) return true;
  if (feeds_failed) return false;
  auto made =
      render::FeedPipeline::create(cameras, settings.feed_width, settings.width, settings.height);
  if (!made) {
    logWarning("the video link cannot start, so the feeds are shown as rendered: " +
               made.describeErrors());
    feeds_failed = true;
    return false;
  }
  feeds = std::move(made).value();
  return true;
}

// the cameras' slots from the link, the active view's miniature, then the overlay's quads
void Renderer::Impl::composeOverlay(const HudState& hud, const SimSnapshot& snap, bool linked,
                                    DrawCounters& counters) {
  if (linked) {
    std::vector<std::pair<int, Rect>> slots;
    for (int v = 0; v < cameras; ++v)
      if (hasSlot(hud, v)) slots.emplace_back(v, glRect(layout.slots[v]));
    feeds->drawSlots(slots);
  }
  if (activeSlotShown(hud)) {
    // the active feed's slot shows this frame's main view in miniature (the overlay dims it and
    // says so), from a blit of the part below the camera row instead of another pass
    const Rect slot = glRect(layout.slots[hud.active_view]);
    const int top = cameras > 0 ? layout.slots[0].h : 0;
    const int height = settings.height - top;
    const int width = std::min(settings.width, height * slot.w / std::max(1, slot.h));
    compositor->miniature(screen.framebuffer(), {(settings.width - width) / 2, 0, width, height},
                          slot);
  }
  HudReadout readout{snap.time,         snap.vehicle.ground_speed,
                     snap.vehicle.gear, snap.vehicle.handbrake,
                     frame_ms,          {}};
  if (hud.show_frame_time) readout.passes = pass_times;
  std::vector<HudQuad> quads = buildHudOverlay(layout, hud, names, readout);
  if (feeds && snap.link.settings.kind != LinkKind::Off)
    appendFeedBadges(quads, layout, hud, feeds->badges());
  compositor->overlay(quads, counters);
}

// the small views for the next frame; on a link only the cameras whose next frame is due, and
// the active camera at the link's capture size when it is
void Renderer::Impl::drawCameras(const HudState& hud, const SimSnapshot& snap, bool linked,
                                 int active_feed, FrameStats& stats) {
  const RenderTarget& target = atlas.drawnIn(frame);
  glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer());
  // one clear of the whole atlas, which llvmpipe does tile by tile as it rasterises (a region at
  // a time went through a drawn quad each); a region not drawn this frame is never read: on a
  // link a camera's window shows, and readSlotImages gives, what the link delivered
  view_pass->clear({0, 0, target.width(), target.height()});
  for (int v = 0; v < int(layout.slots.size()); ++v) {
    if (!hasSlot(hud, v) || (linked && v < cameras && !feeds->captureDue(v, snap, active_feed)))
      continue;
    drawView(v, false, atlas.region(v), snap, stats);
    atlas.markDrawn(frame, v);
  }
  if (linked && active_feed >= 0 && feeds->captureDue(active_feed, snap, active_feed)) {
    const RenderTarget& capture = feeds->mainCapture();
    glBindFramebuffer(GL_FRAMEBUFFER, capture.framebuffer());
    const Rect all{0, 0, capture.width(), capture.height()};
    view_pass->clear(all);
    drawView(active_feed, true, all, snap, stats);
  }
}

FrameStats Renderer::render(const SimSnapshot& snap, const HudState& hud_in, UiLayer* ui) {
  Impl& m = *impl_;
  const Clock::time_point start = Clock::now();
  if (m.last_start)
    m.frame_ms = std::chrono::duration<double, std::milli>(start - *m.last_start).count();
  m.last_start = start;
  HudState hud = hud_in;
  hud.active_view = cycleView(hud.active_view, 0, viewCount(m.cameras));
  FrameStats stats;
  DrawCounters hud_counters;
  render::PassTimer& timer = *m.timer;
  timer.beginFrame();

  timer.start(Pass::Scene);
  m.extractor->extract(snap, m.scene);
  m.view_pass->prepare(m.scene, snap, m.extractor->time());

  // on a radio link the operator sees the cameras only as the link delivers them (a review's
  // free camera looks at the world itself)
  const bool linked =
      m.cameras > 0 && snap.link.settings.kind != LinkKind::Off && !m.free_camera && m.startLink();
  const int active_feed = hud.active_view < m.cameras ? hud.active_view : -1;
  m.last_linked = linked;
  if (linked) {
    timer.start(Pass::Feeds);  // last frame's captures are rasterised by now
    m.feeds->exchange(snap, active_feed, m.atlas, m.atlas.drawnIn(m.frame - 1));
  }

  // Screen first: the previous frame's pictures in their slots and the main view around them.
  glBindFramebuffer(GL_FRAMEBUFFER, m.screen.framebuffer());
  const Rect full{0, 0, m.settings.width, m.settings.height};
  const std::vector<HudCompositor::Copy> pictures = m.slotPictures(hud, linked);
  if (linked && active_feed >= 0) {
    timer.start(Pass::MainView);
    m.feeds->drawMain(active_feed, full);
    timer.start(Pass::Slots);
    m.compositor->copyPictures(pictures, hud_counters);
  } else {
    timer.start(Pass::Slots);
    m.view_pass->clear(full);
    m.compositor->copyPictures(pictures, hud_counters);  // at depth 0: the main view skips them
    timer.start(Pass::MainView);
    m.drawView(hud.active_view, true, full, snap, stats);
  }
  // The small views for the next frame before the overlay: binding their atlas sends the screen
  // to the rasteriser, which draws it while they are binned. The miniature's blit reads the
  // screen and waits for it; before the cameras, it stalled their binning for the main view's
  // whole rasterisation (3 ms of 24 at 1920x1080 with 5 cameras and the third person).
  timer.start(Pass::Cameras);
  m.drawCameras(hud, snap, linked, active_feed, stats);
  timer.start(Pass::Overlay);
  glBindFramebuffer(GL_FRAMEBUFFER, m.screen.framebuffer());
  m.composeOverlay(hud, snap, linked, hud_counters);
  stats.draw_calls += hud_counters.draw_calls;
  stats.triangles += hud_counters.triangles;
  // the training layer last, over everything, so screenshots show what the trainee saw
  if (ui && ui->frameOpen()) {
    timer.start(Pass::Ui);
    glBindFramebuffer(GL_FRAMEBUFFER, m.screen.framebuffer());
    glViewport(0, 0, m.settings.width, m.settings.height);
    ui->draw();
  }
  if (m.context->hasWindow()) {
    timer.start(Pass::Present);
    int w = 0, h = 0;
    m.context->drawableSize(w, h);
    glBlitNamedFramebuffer(m.screen.framebuffer(), 0, 0, 0, m.settings.width, m.settings.height, 0,
                           0, w, h, GL_COLOR_BUFFER_BIT, GL_LINEAR);
    m.context->swapBuffers();
  }
  timer.endFrame();
  ++m.frame;
  m.pass_times = timer.times();
  stats.pass_times = m.pass_times;
  stats.submit_ms = msSince(start);
  return stats;
}

void Renderer::finish() {
  glFinish();
}

Status Renderer::setLight(const SceneLight& light) {
  impl_->settings.light = light;
  return impl_->view_pass->setLight(light);
}

void Renderer::setFreeCamera(std::optional<ViewPose> pose) {
  impl_->free_camera = std::move(pose);
}

Image Renderer::readFramebuffer() {
  return impl_->screen.read();
}

Image Renderer::readFramebuffer(int max_width) {
  Impl& m = *impl_;
  const int w = m.settings.width, h = m.settings.height;
  if (w <= max_width) return readFramebuffer();
  // scaled by the rasteriser, so that a quarter of the pixels is read and copied
  const int small_h = std::max(1, max_width * h / w);
  if (m.preview.width() != max_width || m.preview.height() != small_h)
    m.preview = RenderTarget(max_width, small_h);
  glBlitNamedFramebuffer(m.screen.framebuffer(), m.preview.framebuffer(), 0, 0, w, h, 0, 0,
                         max_width, small_h, GL_COLOR_BUFFER_BIT, GL_LINEAR);
  return m.preview.read();
}

Image Renderer::readSlotImage(int view) {
  return readSlotImages({&view, 1}).front();
}

namespace {

// `image` resized to `width` x `height` by nearest pixels; black where there is none yet
Image resized(const Image& image, int width, int height) {
  Image out{width, height, std::vector<uint8_t>(size_t(width) * height * 4, 0)};
  for (size_t i = 3; i < out.rgba.size(); i += 4) out.rgba[i] = 255;
  if (image.width <= 0 || image.height <= 0) return out;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      std::copy_n(
          image.at(int(int64_t(x) * image.width / width), int(int64_t(y) * image.height / height)),
          4, out.at(x, y));
  return out;
}

}  // namespace

std::vector<Image> Renderer::readSlotImages(std::span<const int> views) {
  const Impl& m = *impl_;
  // the atlas the last frame showed, which the frame before it drew
  const Image all = m.atlas.drawnIn(m.frame).read();
  std::vector<Image> out;
  for (int requested : views) {
    const int view = cycleView(requested, 0, viewCount(m.cameras));
    // over a link a camera's window shows what the link delivered, not what was drawn (a camera
    // not due was not drawn that frame)
    if (m.last_linked && m.feeds && view < m.cameras)
      out.push_back(resized(m.feeds->link().view(view).image, m.atlas.width(), m.atlas.height()));
    else
      out.push_back(m.atlas.picture(all, view));
  }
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
