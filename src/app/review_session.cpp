#include <chrono>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "interrupt.h"
#include "rcvsim/core/files.h"
#include "review.h"
#include "summary.h"

namespace rcvsim {

namespace {

// the instructor's notes in the report.json beside a recording, as a report folder has them
std::string notesBeside(const std::string& recording) {
  const std::filesystem::path report =
      std::filesystem::path(recording).parent_path() / "report.json";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(report, ec)) return "";
  Result<std::string> text = readFileLimited(report.string(), size_t(64) << 20, "report");
  if (!text) return "";
  const nlohmann::json parsed = nlohmann::json::parse(text.value(), nullptr, false);
  return parsed.is_object() && parsed.value("notes", nlohmann::json()).is_string()
             ? parsed["notes"].get<std::string>()
             : "";
}

}  // namespace

Result<std::unique_ptr<ReviewSession>> ReviewSession::create(const AppOptions& options,
                                                             const AppPaths& paths) {
  Result<Recording> recording = readRecording(*options.replay_path);
  if (!recording) return recording.errors();
  Result<Scenario> scenario = replayScenario(recording.value(), *options.replay_path, paths);
  if (!scenario) return scenario.errors();
  std::unique_ptr<ReviewSession> session(
      new ReviewSession(options, std::move(recording).value(), std::move(scenario).value()));
  ReviewSession& s = *session;
  const bool windowed = !options.headless;
  Result<std::optional<InputConfig>> bindings = windowBindings(options, paths, windowed);
  if (!bindings) return bindings.errors();
  if (!options.quiet)
    std::printf("scenario     %s (%s)\n", s.scenario_.name.c_str(),
                s.scenario_.source_path.c_str());
  Result<std::unique_ptr<Screens>> screens =
      Screens::open(options, paths, s.scenario_, windowed, bindings.value(), "review");
  if (!screens) return screens.errors();
  s.screens_ = std::move(screens).value();
  const std::string title =
      s.scenario_.name + "  " + std::filesystem::path(*options.replay_path).filename().string();
  const std::optional<double> frame_dt =
      options.frames_dir ? std::optional(1.0 / options.fps) : std::nullopt;
  Result<std::unique_ptr<Review>> review =
      Review::create(*s.screens_, s.scenario_, s.recording_, title, frame_dt);
  if (!review) return review.errors();
  s.review_ = std::move(review).value();
  s.review_->setNotes(notesBeside(*options.replay_path));
  // the views draw the replayed simulation's world: its terrain, shapes and plants are fixed
  if (Status views = s.screens_->openViews(paths, s.review_->attempt().simulation()); !views)
    return views.errors();
  return session;
}

void ReviewSession::run() {
  const auto start = std::chrono::steady_clock::now();
  if (options_.frames_dir) {
    if (Status written = review_->writeFrames(*options_.frames_dir); !written)
      for (const Error& e : written.errors())
        std::fprintf(stderr, "rcvsim: warning: %s\n", e.describe().c_str());
  } else {
    while (frame()) {
    }
  }
  screens_->timings().wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

int ReviewSession::finish(const AppPaths& /*paths*/) {
  const Attempt& replayed = review_->attempt();
  printSummary(replayed, screens_->timings(), options_);
  if (stopRequested()) return kExitStopped;  // the replay was cut short: nothing to compare
  return replayMatches(replayed) ? kExitSuccess : kExitError;
}

}  // namespace rcvsim
