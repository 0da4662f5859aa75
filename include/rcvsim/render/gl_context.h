// An OpenGL 4.5 core context, either headless (EGL, no display at all) or in an SDL2 window.
#pragma once

#include <memory>
#include <string>

#include "rcvsim/core/result.h"

namespace rcvsim {

/// A current OpenGL 4.5 core context. The renderer draws into its own framebuffer objects, so
/// both kinds behave the same; a window additionally shows each finished frame.
class GlContext {
 public:
  virtual ~GlContext() = default;
  /// True when frames are shown in a window (false for headless).
  virtual bool hasWindow() const = 0;
  /// Drawable size of the window in pixels (0, 0 headless).
  virtual void drawableSize(int& w, int& h) const = 0;
  /// Shows the back buffer (window) or does nothing (headless).
  virtual void swapBuffers() = 0;
  /// GL_RENDERER string, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  std::string rendererName() const;
};

/// Headless context through EGL_MESA_platform_surfaceless, else EGL_EXT_platform_device.
Result<std::unique_ptr<GlContext>> createHeadlessContext();
/// SDL2 window of w x h pixels with a GL 4.5 core context; vsync on or off.
Result<std::unique_ptr<GlContext>> createWindowContext(const std::string& title, int w, int h,
                                                       bool vsync);

}  // namespace rcvsim
