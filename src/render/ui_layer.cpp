#include "rcvsim/render/ui_layer.h"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <filesystem>

#include "gl.h"
#include "rcvsim/core/log.h"

namespace rcvsim {

namespace {

// the characters the fonts carry: Latin-1 and Latin Extended-A, so that a trainee's name
// (Kovač, Šimić, Łukasz) reads as typed and not as question marks; then the degree sign and
// the typographic dashes and quotes the briefings use
constexpr ImWchar kGlyphRanges[] = {0x0020, 0x017F, 0x2010, 0x2027, 0};

// font sizes at a 720-px frame, in UiFont order
constexpr float kFontPixels[kUiFontCount] = {17.0f, 24.0f, 56.0f};

void addFonts(const UiLayerSettings& settings) {
  ImGuiIO& io = ImGui::GetIO();
  const float scale = float(settings.height) / 720.0f;
  std::error_code ec;
  const bool have_ttf = std::filesystem::exists(settings.body_font, ec) &&
                        std::filesystem::exists(settings.heading_font, ec);
  if (!have_ttf)
    logWarning("font " + settings.body_font +
               " not found (Debian package fonts-dejavu-core): the UI uses ImGui's pixel font");
  for (int i = 0; i < kUiFontCount; ++i) {
    const float pixels = std::max(8.0f, std::round(kFontPixels[i] * scale));
    if (have_ttf) {
      const std::string& file = i == int(UiFont::Body) ? settings.body_font : settings.heading_font;
      io.Fonts->AddFontFromFileTTF(file.c_str(), pixels, nullptr, kGlyphRanges);
    } else {
      ImFontConfig config;
      config.SizePixels =
          std::round(pixels / 13.0f) * 13.0f;  // the pixel font scales by whole steps
      io.Fonts->AddFontDefault(&config);
    }
  }
}

}  // namespace

Result<std::unique_ptr<UiLayer>> UiLayer::create(const UiLayerSettings& settings) {
  if (ImGui::GetCurrentContext() != nullptr)
    return Error{"", 0, 0, "ui", "a UI layer exists already; there is one per process"};
  std::unique_ptr<UiLayer> layer(new UiLayer());
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // window positions are the HUD's to set, and no file is written
  io.LogFilename = nullptr;
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 6.0f;
  style.FrameRounding = 4.0f;
  style.ScaleAllSizes(float(settings.height) / 720.0f);
  addFonts(settings);
  if (!ImGui_ImplOpenGL3_Init("#version 450"))
    return Error{"", 0, 0, "ui", "Dear ImGui's OpenGL 3 back end did not start"};
  layer->backend_ready_ = true;
  return layer;
}

UiLayer::~UiLayer() {
  if (backend_ready_) ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext();
}

void UiLayer::beginFrame(int width, int height, double dt, const UiInput& input) {
  if (frame_open_) ImGui::EndFrame();
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(float(width), float(height));
  io.DeltaTime = float(std::max(dt, 1e-4));
  io.MousePos =
      input.pointer_x < 0 ? ImVec2(-FLT_MAX, -FLT_MAX) : ImVec2(input.pointer_x, input.pointer_y);
  io.MouseDown[0] = input.pointer_down;
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  frame_open_ = true;
}

void UiLayer::draw() {
  if (!frame_open_) return;
  frame_open_ = false;
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

void UiLayer::present(GlContext& context) {
  if (!frame_open_) return;
  if (!context.hasWindow()) {
    frame_open_ = false;
    ImGui::EndFrame();
    return;
  }
  int w = 0, h = 0;
  context.drawableSize(w, h);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, w, h);
  glClearColor(0.08f, 0.09f, 0.10f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  draw();
  context.swapBuffers();
}

}  // namespace rcvsim
