#include "rcvsim/render/gl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <SDL.h>

#include "gl.h"

namespace rcvsim {

std::string GlContext::rendererName() const {
  const GLubyte* name = glGetString(GL_RENDERER);
  return name ? reinterpret_cast<const char*>(name) : "";
}

namespace {

Error contextError(const std::string& message) {
  return Error{"", 0, 0, "gl_context", message};
}

bool hasExtension(const char* list, const std::string& name) {
  if (!list) return false;
  const std::string all = std::string(" ") + list + " ";
  return all.find(" " + name + " ") != std::string::npos;
}

class EglContext final : public GlContext {
 public:
  EglContext(EGLDisplay display, EGLContext context) : display_(display), context_(context) {}
  ~EglContext() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    eglTerminate(display_);
  }
  bool hasWindow() const override { return false; }
  void drawableSize(int& w, int& h) const override { w = h = 0; }
  void swapBuffers() override {}

 private:
  EGLDisplay display_;
  EGLContext context_;
};

// eglGetDisplay(EGL_DEFAULT_DISPLAY) needs an X server; these two platforms need nothing.
EGLDisplay openHeadlessDisplay() {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_display) return EGL_NO_DISPLAY;
  EGLint major = 0, minor = 0;
  if (hasExtension(client, "EGL_MESA_platform_surfaceless")) {
    EGLDisplay d = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (d != EGL_NO_DISPLAY && eglInitialize(d, &major, &minor)) return d;
  }
  if (hasExtension(client, "EGL_EXT_platform_device")) {
    auto query_devices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    EGLDeviceEXT devices[8];
    EGLint count = 0;
    if (query_devices && query_devices(8, devices, &count)) {
      for (EGLint i = 0; i < count; ++i) {
        EGLDisplay d = get_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
        if (d != EGL_NO_DISPLAY && eglInitialize(d, &major, &minor)) return d;
      }
    }
  }
  return EGL_NO_DISPLAY;
}

}  // namespace

Result<std::unique_ptr<GlContext>> createHeadlessContext() {
  EGLDisplay display = openHeadlessDisplay();
  if (display == EGL_NO_DISPLAY)
    return contextError(
        "no headless EGL display (need EGL_MESA_platform_surfaceless or "
        "EGL_EXT_platform_device)");
  if (!eglBindAPI(EGL_OPENGL_API)) {
    eglTerminate(display);
    return contextError("EGL cannot bind the desktop OpenGL API");
  }
  const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configs = 0;
  const bool no_config =
      hasExtension(eglQueryString(display, EGL_EXTENSIONS), "EGL_KHR_no_config_context");
  if (!no_config &&
      (!eglChooseConfig(display, config_attribs, &config, 1, &configs) || configs == 0)) {
    eglTerminate(display);
    return contextError("no EGL config with OpenGL");
  }
  const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                    4,
                                    EGL_CONTEXT_MINOR_VERSION,
                                    5,
                                    EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                    EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                    EGL_NONE};
  EGLContext context = eglCreateContext(display, no_config ? EGL_NO_CONFIG_KHR : config,
                                        EGL_NO_CONTEXT, context_attribs);
  if (context == EGL_NO_CONTEXT) {
    eglTerminate(display);
    return contextError("EGL could not create an OpenGL 4.5 core context");
  }
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    eglDestroyContext(display, context);
    eglTerminate(display);
    return contextError("EGL context cannot be made current without a surface");
  }
  return std::unique_ptr<GlContext>(new EglContext(display, context));
}

namespace {

class SdlContext final : public GlContext {
 public:
  SdlContext(SDL_Window* window, SDL_GLContext context) : window_(window), context_(context) {}
  ~SdlContext() override {
    SDL_GL_DeleteContext(context_);
    SDL_DestroyWindow(window_);
    SDL_QuitSubSystem(SDL_INIT_VIDEO);
  }
  bool hasWindow() const override { return true; }
  void drawableSize(int& w, int& h) const override { SDL_GL_GetDrawableSize(window_, &w, &h); }
  void swapBuffers() override { SDL_GL_SwapWindow(window_); }

 private:
  SDL_Window* window_;
  SDL_GLContext context_;
};

}  // namespace

Result<std::unique_ptr<GlContext>> createWindowContext(const std::string& title, int w, int h,
                                                       bool vsync) {
  if (SDL_InitSubSystem(SDL_INIT_VIDEO) != 0)
    return contextError(std::string("SDL video: ") + SDL_GetError());
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 4);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 5);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
  SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
  SDL_GL_SetAttribute(SDL_GL_DEPTH_SIZE, 0);  // the renderer draws into its own framebuffers
  SDL_Window* window =
      SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, w, h,
                       SDL_WINDOW_OPENGL | SDL_WINDOW_ALLOW_HIGHDPI);
  if (!window) {
    const std::string why = SDL_GetError();
    SDL_QuitSubSystem(SDL_INIT_VIDEO);
    return contextError("SDL window: " + why);
  }
  SDL_GLContext context = SDL_GL_CreateContext(window);
  if (!context) {
    const std::string why = SDL_GetError();
    SDL_DestroyWindow(window);
    SDL_QuitSubSystem(SDL_INIT_VIDEO);
    return contextError("SDL OpenGL 4.5 core context: " + why);
  }
  SDL_GL_SetSwapInterval(vsync ? 1 : 0);
  return std::unique_ptr<GlContext>(new SdlContext(window, context));
}

}  // namespace rcvsim
