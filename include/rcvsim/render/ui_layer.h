// Dear ImGui over the HUD: its context, its fonts and its OpenGL 3 back end. The hud module fills
// ImGui's draw lists (rcvsim/hud/training_ui.h); this draws them over the finished HUD frame, in
// a window and headless alike.
#pragma once

#include <memory>
#include <string>

#include "rcvsim/core/result.h"
#include "rcvsim/hud/training_ui.h"
#include "rcvsim/render/gl_context.h"

namespace rcvsim {

/// How the UI layer looks.
struct UiLayerSettings {
  int height = 720;  ///< height of the frames it draws on (px); fonts are sized for it
  /// TrueType fonts for body text and for headings (Debian's fonts-dejavu-core); ImGui's own
  /// pixel font is used when they are missing
  std::string body_font = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
  std::string heading_font = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";
};

/// The ImGui context and its GL back end; create it with a current context, one per context.
class UiLayer {
 public:
  /// Builds the fonts (UiFont order) and the back end's GL objects.
  static Result<std::unique_ptr<UiLayer>> create(const UiLayerSettings& settings = {});
  ~UiLayer();
  UiLayer(const UiLayer&) = delete;
  UiLayer& operator=(const UiLayer&) = delete;

  /// Starts a UI frame of `width` x `height` pixels, `dt` seconds after the last, with this
  /// frame's pointer; ImGui calls (the hud's panels and screens) may follow until it is drawn.
  void beginFrame(int width, int height, double dt, const UiInput& input);
  /// Whether a frame was begun and not drawn yet.
  bool frameOpen() const { return frame_open_; }
  /// Ends the open frame and draws it into the framebuffer bound now.
  void draw();
  /// Ends the open frame and shows it alone in `context`'s window, over a dark background (for
  /// the loading screen, before a renderer exists); headless it is only ended.
  void present(GlContext& context);

 private:
  UiLayer() = default;
  bool frame_open_ = false;
  bool backend_ready_ = false;
};

}  // namespace rcvsim
