// Draws every view of the simulation and composes the operator's HUD. Reads only snapshots and
// the static terrain; never touches the physics.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "rcvsim/core/heightfield.h"
#include "rcvsim/core/math.h"
#include "rcvsim/core/result.h"
#include "rcvsim/core/shape.h"
#include "rcvsim/core/snapshot.h"
#include "rcvsim/hud/hud.h"
#include "rcvsim/render/gl_context.h"
#include "rcvsim/render/image.h"
#include "rcvsim/render/render_quality.h"
#include "rcvsim/render/ui_layer.h"
#include "rcvsim/render/video_link.h"
#include "rcvsim/render/view_pose.h"
#include "rcvsim/vehicle/vehicle_settings.h"
#include "rcvsim/world/surface.h"
#include "rcvsim/world/vegetation.h"

namespace rcvsim {

/// The light and fog of a time of day.
struct SceneLight {
  Vec3 sun_direction{0.45, 0.35, 0.82};  ///< towards the sun (world frame, normalised on use)
  Vec3 sun_colour{0.80, 0.76, 0.68};     ///< light of the sun on a surface facing it
  Vec3 sky_colour{0.56, 0.60, 0.68};     ///< light of the sky on a surface facing up
  Vec3 fog_colour{0.72, 0.78, 0.84};     ///< colour of fog and of the horizon
  double fog_distance = 150.0;           ///< distance at which fog hides 98 % of a surface (m)
};

/// How the renderer looks and how much it may spend.
struct RendererSettings {
  int width = 1280;                  ///< HUD frame width (px)
  int height = 720;                  ///< HUD frame height (px)
  int camera_width = 0;              ///< small-window width (px); 0 = width / 5
  int camera_height = 0;             ///< small-window height (px); 0 = screen aspect
  std::string assets_dir;            ///< folder with vehicle.gltf, operator.gltf; empty = boxes
  SceneLight light;                  ///< the sun, the sky and the fog
  double terrain_pixel_error = 1.0;  ///< terrain height error allowed on screen (px), sets LOD
  double small_view_far = 80.0;      ///< far plane of the small windows (m); their pixels are big
  double main_view_far = 400.0;      ///< far plane of the main view (m); the editor looks farther
  /// Dust fragments blended per view, in viewport areas: a denser cloud is drawn with fewer,
  /// more opaque sprites (blending costs about 4 ms per million fragments on llvmpipe); 0 draws
  /// no dust.
  double dust_overdraw = 3.0;
  ViewRig views;  ///< where the third-person view and the operator stand
  /// Width (px) the active camera is captured at for a radio link (the HUD's aspect); the link
  /// may send it smaller still when its budget is short.
  int feed_width = 640;
  /// Times each pass on the GPU too where the driver has timer queries (FrameStats, F3);
  /// llvmpipe's span the whole frame and are not used.
  bool gpu_timers = true;
  /// Finishes each pass before the next starts, so that a pass's CPU time includes its
  /// rasterisation on llvmpipe (profiling only: it removes the overlap between passes).
  bool serial_pass_timing = false;
};

/// Sets the settings' terrain detail, dust and small windows' reach for `quality`.
void applyQuality(RendererSettings& settings, RenderQuality quality);

/// What stands still for a whole run: the shapes and models bodies are drawn with, how the
/// ground is painted and what grows on it.
struct Scenery {
  SceneModel model;                    ///< every shape and model a snapshot's bodies name
  std::vector<SurfaceLayer> surfaces;  ///< ground layers (see surface.h); none: grassland
  std::vector<Plant> plants;           ///< grass, bushes, trees and rocks
  Vec3 wind = Vec3::Zero();            ///< wind the plants sway in (m/s, the way it blows)
};

/// Cost of one render pass.
struct ViewStats {
  int view = 0;            ///< view index (see hud.h)
  bool main = false;       ///< true for the full-screen pass
  int draw_calls = 0;      ///< GL draw calls
  int64_t triangles = 0;   ///< triangles submitted after culling and LOD
  double submit_ms = 0.0;  ///< wall time to submit the pass (llvmpipe bins on this thread)
};

/// Cost of one frame.
struct FrameStats {
  int passes = 0;                ///< view render passes (the HUD composition is not counted)
  int draw_calls = 0;            ///< all GL draw calls, HUD included
  int64_t triangles = 0;         ///< all triangles, HUD included
  double submit_ms = 0.0;        ///< wall time of render() (without waiting for the rasteriser)
  std::vector<ViewStats> views;  ///< one entry per view drawn, the main view first
  /// The frame's passes (scene, feeds, slots, main view, overlay, cameras, ui, present: those
  /// that ran) with their CPU and GPU times
  std::vector<PassTime> pass_times;
};

/// The renderer. Create it with a current context; one per context.
class Renderer {
 public:
  /// Builds GPU resources; fails with a message naming the file if an asset is bad.
  static Result<std::unique_ptr<Renderer>> create(GlContext& context,
                                                  const RendererSettings& settings,
                                                  const Heightfield& terrain,
                                                  const TrackedVehicleSettings& vehicle,
                                                  const Scenery& scenery = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Draws one HUD frame. Small windows show the images their cameras took in the previous
  /// frame (like a video feed), so the rasteriser never stalls the next pass. A UI frame open
  /// in `ui` is drawn over it. A window context is presented.
  FrameStats render(const SimSnapshot& snapshot, const HudState& hud, UiLayer* ui = nullptr);
  /// Blocks until every submitted pass is rasterised (for timing).
  void finish();
  /// The last HUD frame.
  Image readFramebuffer();
  /// The last HUD frame, scaled down to `max_width` when it is wider (a station's view of it).
  Image readFramebuffer(int max_width);
  /// The image the HUD currently shows in `view`'s small window: on a radio link a camera's
  /// is the picture the link delivered, at the window's size.
  Image readSlotImage(int view);
  /// The images of several small windows, read back together (one read of their atlas).
  std::vector<Image> readSlotImages(std::span<const int> views);
  /// Display name of every view, index as in hud.h.
  const std::vector<std::string>& viewNames() const;
  /// Where each view appears on screen.
  const HudLayout& layout() const;
  /// Makes the main view look from `pose` instead of the active view's camera (a free camera,
  /// for reviewing a run); none goes back to the active view.
  void setFreeCamera(std::optional<ViewPose> pose);
  /// Changes the light and the fog from the next frame on (an instructor's weather).
  Status setLight(const SceneLight& light);
  /// The video link the cameras' feeds cross; null until a snapshot with a link was drawn.
  const VideoLink* videoLink() const;

 private:
  struct Impl;
  explicit Renderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace rcvsim
