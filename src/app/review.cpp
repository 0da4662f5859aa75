#include "review.h"

#include <SDL.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "interrupt.h"
#include "rcvsim/core/log.h"
#include "rcvsim/core/process.h"
#include "rcvsim/render/image.h"

namespace rcvsim {

namespace {

using Clock = std::chrono::steady_clock;
using Kind = ReviewCommand::Kind;

// the nearest sample of the run's series at time t
size_t sampleAt(const RunSeries& s, double t) {
  if (s.t.empty()) return 0;
  const auto it = std::lower_bound(s.t.begin(), s.t.end(), t);
  return std::min<size_t>(size_t(it - s.t.begin()), s.t.size() - 1);
}

ReviewReadout readoutAt(const Assessment& a, double t) {
  ReviewReadout r;
  const RunSeries& s = a.series;
  if (s.t.empty()) return r;
  const size_t i = sampleAt(s, t);
  r.speed_mps = s.speed_mps[i], r.throttle = s.throttle[i], r.steering = s.steering[i];
  r.roll_deg = s.roll_deg[i], r.pitch_deg = s.pitch_deg[i];
  for (size_t k = 1; k <= i; ++k)
    r.distance_m += std::hypot(s.x[k] - s.x[k - 1], s.y[k] - s.y[k - 1]);
  for (const Collision& c : a.metrics.collisions) r.impacts += c.time <= t;
  return r;
}

// what one snapshot holds, roughly: the review keeps thousands of them
size_t snapshotBytes(const SimSnapshot& s) {
  return sizeof(SimSnapshot) + s.bodies.size() * sizeof(BodySnapshot) +
         s.dust.size() * sizeof(DustSnapshot) + s.vehicle.wheels.size() * sizeof(Pose) +
         s.objectives.size() * (sizeof(ObjectiveSnapshot) + 64) +
         s.ropes.size() * sizeof(RopeSnapshot);
}

}  // namespace

Result<std::unique_ptr<Review>> Review::create(Screens& screens, const Scenario& scenario,
                                               const Recording& recording, std::string title,
                                               std::optional<double> frame_dt,
                                               const ReviewSettings& settings) {
  std::unique_ptr<Review> review(new Review(screens, std::move(title)));
  Review& r = *review;
  r.recording_ = recording;
  r.plan_.scenario = &scenario;
  r.plan_.replay = &r.recording_;
  r.plan_.header = recording;
  r.plan_.steps = recording.frame_count;
  Result<std::unique_ptr<Attempt>> attempt = Attempt::create(r.plan_, 1);
  if (!attempt) return attempt.errors();
  r.attempt_ = std::move(attempt).value();
  const double duration = double(recording.frame_count) / scenario.sim.step_hz;
  r.build(frame_dt, settings, duration);
  return review;
}

// the recording replayed once, its snapshots kept every dt
void Review::build(std::optional<double> frame_dt, const ReviewSettings& settings,
                   double duration) {
  ReviewTrack& track = track_;
  track.dt = frame_dt                             ? *frame_dt
             : duration > settings.coarse_after_s ? settings.coarse_dt
                                                  : settings.fine_dt;
  HudState hud = screens_.hud();
  hud.active_view = startView(attempt_->scenario());
  size_t bytes = 0;
  const auto keep = [&] {
    track.frames.push_back(attempt_->simulation().snapshot());
    track.views.push_back(hud.active_view);
    bytes += snapshotBytes(track.frames.back());
  };
  // past the budget every other snapshot goes and the spacing doubles: a long run is kept
  // coarser rather than growing without end (a day's recording would take tens of gigabytes)
  const auto thin = [&] {
    size_t kept = 0;
    bytes = 0;
    for (size_t i = 0; i < track.frames.size(); i += 2, ++kept) {
      track.frames[kept] = std::move(track.frames[i]);
      track.views[kept] = track.views[i];
      bytes += snapshotBytes(track.frames[kept]);
    }
    track.frames.resize(kept);
    track.views.resize(kept);
    track.dt *= 2;
  };
  keep();
  Clock::time_point shown = Clock::now();
  const bool window = screens_.input() != nullptr;
  while (!attempt_->spent() && !stopRequested()) {
    attempt_->stepDriven(hud);
    if (attempt_->simulation().time() + 1e-9 >= double(track.frames.size()) * track.dt) keep();
    while (bytes > settings.memory_budget && track.frames.size() > 2) thin();
    if (window && Clock::now() - shown > std::chrono::milliseconds(100)) {
      screens_.drawLoading("the recorded run",
                           attempt_->simulation().time() / std::max(duration, 1e-9));
      shown = Clock::now();
    }
  }
  if (track.frames.back().step != attempt_->simulation().stepCount()) keep();
  std::printf("review       %s: %.1f s, a snapshot every %.2f s (%zu, %.0f MB)\n",
              attempt_->scenario().name.c_str(), duration, track.dt, track.frames.size(),
              double(bytes) / (1 << 20));
  track.assessment = attempt_->assessment();
  for (const Event& e : attempt_->events()) {
    const EventKindInfo& kind = eventKindInfo(e.kind());
    // the instructor's doing is said to be theirs, beside the trainee's own
    const std::string by = e.source == EventSource::Instructor ? "instructor: " : "";
    if (kind.role != EventRole::Control)
      track.marks.push_back(
          {e.time, by + describeEvent(e, attempt_->scenario().sim), kind.tone == EventTone::Bad});
    if (const auto* changed = e.get<WeatherChangedData>())
      track.weather.emplace_back(e.time, changed->weather);
  }
}

void Review::apply(const ReviewCommand& command) {
  ReviewTrack& t = track_;
  const double end = t.frames.back().time;
  const auto seek = [&](double time) { t.cursor = std::clamp(time, 0.0, end); };
  switch (command.kind) {
    case Kind::Seek:
      seek(command.time);
      break;
    case Kind::TogglePlay:
      if (t.cursor >= end) t.cursor = 0;  // play again from the start
      t.playing = !t.playing;
      break;
    case Kind::Slower:
      t.speed = t.speed > 0 ? t.speed - 1 : 0;
      break;
    case Kind::Faster:
      t.speed = std::min(t.speed + 1, reviewSpeeds().size() - 1);
      break;
    case Kind::StepBack:
      t.playing = false, seek(t.cursor - t.dt);
      break;
    case Kind::StepForward:
      t.playing = false, seek(t.cursor + t.dt);
      break;
    case Kind::PreviousEvent:
      t.playing = false, seek(neighbourMark(t.marks, t.cursor, false));
      break;
    case Kind::NextEvent:
      t.playing = false, seek(neighbourMark(t.marks, t.cursor, true));
      break;
    case Kind::NextView:
      t.free_camera = false;
      t.view = cycleView(t.view < 0 ? t.views[0] : t.view, 1,
                         viewCount(int(attempt_->scenario().sim.vehicle.cameras.size())));
      break;
    case Kind::FreeCamera:
      t.free_camera = !t.free_camera;
      break;
    case Kind::Quit:
      leave_ = true;
      break;
    case Kind::None:
      break;
  }
}

void Review::pollEvents(double wall_dt) {
  ReviewTrack& t = track_;
  SDL_Event e;
  while (SDL_PollEvent(&e)) {
    window_closed_ |= e.type == SDL_QUIT;
    if (e.type == SDL_KEYDOWN) {
      static const std::pair<SDL_Scancode, Kind> keys[] = {
          {SDL_SCANCODE_SPACE, Kind::TogglePlay},
          {SDL_SCANCODE_LEFT, Kind::StepBack},
          {SDL_SCANCODE_COMMA, Kind::StepBack},
          {SDL_SCANCODE_RIGHT, Kind::StepForward},
          {SDL_SCANCODE_PERIOD, Kind::StepForward},
          {SDL_SCANCODE_LEFTBRACKET, Kind::PreviousEvent},
          {SDL_SCANCODE_PAGEUP, Kind::PreviousEvent},
          {SDL_SCANCODE_RIGHTBRACKET, Kind::NextEvent},
          {SDL_SCANCODE_PAGEDOWN, Kind::NextEvent},
          {SDL_SCANCODE_MINUS, Kind::Slower},
          {SDL_SCANCODE_KP_MINUS, Kind::Slower},
          {SDL_SCANCODE_EQUALS, Kind::Faster},
          {SDL_SCANCODE_KP_PLUS, Kind::Faster},
          {SDL_SCANCODE_C, Kind::NextView},
          {SDL_SCANCODE_F, Kind::FreeCamera},
          {SDL_SCANCODE_ESCAPE, Kind::Quit},
          {SDL_SCANCODE_Q, Kind::Quit}};
      for (const auto& [code, kind] : keys)
        if (e.key.keysym.scancode == code) apply({kind, 0.0});
      if (e.key.keysym.scancode == SDL_SCANCODE_HOME) apply({Kind::Seek, 0.0});
      if (e.key.keysym.scancode == SDL_SCANCODE_END) apply({Kind::Seek, 1e12});
    }
    // the pointer for the controls; a drag above them turns the free camera, the wheel zooms
    screens_.trackPointer(e);
    if (e.type == SDL_MOUSEMOTION && t.free_camera && (e.motion.state & SDL_BUTTON_LMASK) &&
        e.motion.y < 0.75 * screens_.height()) {
      t.orbit_yaw -= 0.01 * e.motion.xrel;
      t.orbit_pitch = std::clamp(t.orbit_pitch + 0.01 * e.motion.yrel, 0.05, 1.45);
    }
    if (e.type == SDL_MOUSEWHEEL)
      t.orbit_distance = std::clamp(t.orbit_distance * std::pow(0.9, e.wheel.y), 3.0, 120.0);
  }
  if (!t.playing) return;
  const double end = t.frames.back().time;
  t.cursor = std::min(end, t.cursor + wall_dt * reviewSpeeds()[t.speed]);
  if (t.cursor >= end) t.playing = false;
}

// the frame at the cursor, with the trainee's HUD and, in a window, the review's controls
void Review::present(bool with_controls) {
  ReviewTrack& t = track_;
  const size_t i = std::min(t.frames.size() - 1, size_t(std::llround(t.cursor / t.dt)));
  const SimSnapshot& snap = t.frames[i];
  HudState hud = screens_.hud();
  hud.active_view = t.view >= 0 ? t.view : t.views[i];
  std::optional<ViewPose> free;
  if (t.free_camera) {
    const Vec3 target = snap.vehicle.chassis.position + Vec3(0, 0, 1.0);
    ViewPose pose;
    pose.eye = target + t.orbit_distance * Vec3(std::cos(t.orbit_pitch) * std::cos(t.orbit_yaw),
                                                std::cos(t.orbit_pitch) * std::sin(t.orbit_yaw),
                                                std::sin(t.orbit_pitch));
    pose.forward = (target - pose.eye).normalized();
    free = pose;
  }
  // the weather the instructor had set by then
  std::optional<WeatherChange> weather;
  for (const auto& [time, change] : t.weather)
    if (time <= snap.time) weather = change;
  screens_.showWeather(weather);
  Renderer& renderer = *screens_.renderer();
  renderer.setFreeCamera(free);
  UiInput& input = screens_.uiInput();
  screens_.ui()->beginFrame(screens_.width(), screens_.height(), 1.0 / 60, input);
  pointerFramed(input);
  (void)screens_.training()->draw(SessionPhase::Driving, snap, renderer.layout(), input);
  ReviewCommand command;
  if (with_controls) {
    ReviewState state;
    state.time = t.cursor;
    state.duration = t.frames.back().time;
    state.speed = reviewSpeeds()[t.speed];
    state.playing = t.playing;
    state.view = t.free_camera ? "free camera" : renderer.viewNames()[size_t(hud.active_view)];
    state.marks = t.marks;
    state.readout = readoutAt(t.assessment, t.cursor);
    state.title = title_;
    state.notes = notes_;
    command = drawReviewControls(state, renderer.layout());
  }
  renderer.render(snap, hud, screens_.ui());
  input.up = input.down = input.confirm = input.back = false;
  apply(command);
}

bool Review::frame() {
  const Clock::time_point now = Clock::now();
  const double wall_dt = last_frame_ == Clock::time_point{}
                             ? 0.0
                             : std::chrono::duration<double>(now - last_frame_).count();
  last_frame_ = now;
  pollEvents(std::min(wall_dt, 0.25));
  window_closed_ |= stopRequested();
  if (leave_ || window_closed_) return false;
  present(true);
  return !leave_;
}

// headless: every snapshot as a PNG, the HUD as the trainee saw it; a video where ffmpeg is
Status Review::writeFrames(const std::string& dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  ReviewTrack& t = track_;
  for (size_t i = 0; i < t.frames.size() && !stopRequested(); ++i) {
    t.cursor = double(i) * t.dt;
    present(false);
    char name[32];
    std::snprintf(name, sizeof name, "/frame_%05zu.png", i);
    if (Status s = writePng(dir + name, screens_.renderer()->readFramebuffer()); !s) return s;
  }
  std::printf("frames       %zu PNG frames at %g fps in %s\n", t.frames.size(), 1.0 / t.dt,
              dir.c_str());
  // no shell: the folder's name goes to ffmpeg as it is, whatever it holds
  const std::optional<std::string> ffmpeg = findProgram("ffmpeg");
  if (!ffmpeg) return Ok{};
  if (Status made =
          runProgram({*ffmpeg, "-loglevel", "error", "-y", "-framerate", std::to_string(1.0 / t.dt),
                      "-i", dir + "/frame_%05d.png", "-pix_fmt", "yuv420p", dir + "/run.mp4"});
      !made)
    return made;
  std::printf("video        %s/run.mp4\n", dir.c_str());
  return Ok{};
}

}  // namespace rcvsim
