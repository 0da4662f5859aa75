#include "pass_timer.h"

#include <cmath>
#include <cstring>

namespace rcvsim::render {

const char* passName(Pass pass) {
  switch (pass) {
    case Pass::Scene:
      return "scene";
    case Pass::Feeds:
      return "feeds";
    case Pass::Slots:
      return "slots";
    case Pass::MainView:
      return "main view";
    case Pass::Overlay:
      return "overlay";
    case Pass::Cameras:
      return "cameras";
    case Pass::Ui:
      return "ui";
    case Pass::Present:
      return "present";
  }
  return "?";
}

PassTimer::PassTimer(bool gpu, bool serial) : serial_(serial) {
  gpu_ms_.fill(std::nan(""));
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const bool software =
      renderer && (std::strstr(renderer, "llvmpipe") || std::strstr(renderer, "softpipe"));
  if (!gpu || software) return;
  GLint bits = 0;  // 0: the driver keeps no time for queries
  glGetQueryiv(GL_TIME_ELAPSED, GL_QUERY_COUNTER_BITS, &bits);
  gpu_ = bits > 0 && glGetError() == GL_NO_ERROR;
  if (!gpu_) return;
  for (auto& slot : queries_) glGenQueries(kPassCount, slot.data());
}

PassTimer::~PassTimer() {
  if (!gpu_) return;
  for (auto& slot : queries_) glDeleteQueries(kPassCount, slot.data());
}

void PassTimer::beginFrame() {
  ran_.fill(false);
  issued_[size_t(frame_ % kFramesInFlight)].fill(false);
}

void PassTimer::stop() {
  if (running_ < 0) return;
  if (serial_) glFinish();
  cpu_ms_[size_t(running_)] =
      std::chrono::duration<double, std::milli>(Clock::now() - started_).count();
  if (gpu_) glEndQuery(GL_TIME_ELAPSED);
  running_ = -1;
}

void PassTimer::start(Pass pass) {
  stop();
  const int p = static_cast<int>(pass);
  running_ = p;
  ran_[size_t(p)] = true;
  started_ = Clock::now();
  if (!gpu_) return;
  const size_t slot = size_t(frame_ % kFramesInFlight);
  issued_[slot][size_t(p)] = true;
  glBeginQuery(GL_TIME_ELAPSED, queries_[slot][size_t(p)]);
}

void PassTimer::endFrame() {
  stop();
  ++frame_;
  if (!gpu_ || frame_ < kFramesInFlight) return;
  // the oldest slot, about to be reused: its results if the GPU has them, never waiting
  const size_t slot = size_t(frame_ % kFramesInFlight);
  for (int p = 0; p < kPassCount; ++p) {
    if (!issued_[slot][size_t(p)]) continue;
    GLuint available = 0;
    glGetQueryObjectuiv(queries_[slot][size_t(p)], GL_QUERY_RESULT_AVAILABLE, &available);
    if (!available) continue;
    GLuint64 ns = 0;
    glGetQueryObjectui64v(queries_[slot][size_t(p)], GL_QUERY_RESULT, &ns);
    gpu_ms_[size_t(p)] = double(ns) / 1e6;
  }
}

std::vector<PassTime> PassTimer::times() const {
  std::vector<PassTime> out;
  for (int p = 0; p < kPassCount; ++p)
    if (ran_[size_t(p)])
      out.push_back({passName(static_cast<Pass>(p)), cpu_ms_[size_t(p)], gpu_ms_[size_t(p)]});
  return out;
}

}  // namespace rcvsim::render
