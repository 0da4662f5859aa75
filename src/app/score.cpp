#include "score.h"

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "attempt.h"
#include "csv.h"
#include "expert.h"
#include "options.h"
#include "rcvsim/core/files.h"
#include "report.h"
#include "session.h"

namespace rcvsim {

namespace {

namespace fs = std::filesystem;

struct ScoreOptions {
  std::string prefix = "scores";
  int jobs = 0;
  std::vector<std::string> files;
};

// worker `w` of `jobs` scores every jobs-th file into dir/<index>.json
void work(int w, int jobs, const ScoreOptions& o, const fs::path& dir, const AppPaths& paths) {
  for (size_t i = size_t(w); i < o.files.size(); i += size_t(jobs)) {
    const std::string result = scoreRecording(o.files[i], paths).dump();
    if (Status s = writeFileAtomically((dir / (std::to_string(i) + ".json")).string(), result); !s)
      std::fprintf(stderr, "rcvsim: %s\n", s.errors()[0].describe().c_str());
  }
}

// a worker's result is a summary of a few kilobytes: criteria, metrics and objectives
constexpr size_t kMaxResultBytes = size_t(16) << 20;

Json readResult(const fs::path& file, const std::string& recording) {
  Result<std::string> text = readFileLimited(file.string(), kMaxResultBytes, "score");
  Json parsed = text ? Json::parse(text.value(), nullptr, false) : Json(nullptr);
  if (!parsed.is_object()) return {{"file", recording}, {"error", "its scoring process failed"}};
  return parsed;
}

}  // namespace

std::string scoresCsv(const Json& runs) {
  std::string out =
      "file,scenario,result,total,safety,precision,time,camera,time_s,distance_m,"
      "impacts,resets,objectives_met_pct,replay_matches,error\n";
  const auto at = [](const Json& j, const char* key) {
    return j.is_object() && j.contains(key) ? j[key] : Json();
  };
  for (const Json& r : runs) {
    const Json score = at(r, "score"), metrics = at(r, "metrics"), skills = at(score, "skills");
    std::vector<Json> row = {at(r, "file"), at(at(r, "scenario"), "name"), at(r, "result"),
                             at(score, "total")};
    for (const char* skill : {"safety", "precision", "time", "camera"})
      row.push_back(at(skills, skill));
    for (const char* key : {"time_s", "distance_m", "impacts", "resets", "objectives_met_pct"})
      row.push_back(at(metrics, key));
    row.push_back(at(r, "replay_matches"));
    row.push_back(at(r, "error"));
    out += csvRow(row);
  }
  return out;
}

namespace {

std::optional<ScoreOptions> parseScoreOptions(const std::vector<std::string>& args) {
  ScoreOptions o;
  for (size_t i = 0; i < args.size(); ++i) {
    const bool has_value = i + 1 < args.size();
    if (args[i] == "--out" && has_value) {
      o.prefix = args[++i];
    } else if (args[i] == "--jobs" && has_value) {
      o.jobs = std::atoi(args[++i].c_str());
      if (o.jobs < 1 || o.jobs > 256) return std::nullopt;
    } else if (args[i].rfind("--", 0) == 0) {
      return std::nullopt;
    } else {
      o.files.push_back(args[i]);
    }
  }
  if (o.files.empty()) return std::nullopt;
  if (o.jobs == 0) o.jobs = int(std::max(1u, std::thread::hardware_concurrency()));
  o.jobs = std::min<int>(o.jobs, int(o.files.size()));
  return o;
}

}  // namespace

// the recording replayed as an attempt, with no window, views or sound
Json scoreRecording(const std::string& file, const AppPaths& paths) {
  const auto failed = [&](std::string errors) {
    if (!errors.empty() && errors.back() == '\n') errors.pop_back();  // the last line's end
    return Json{{"file", file}, {"error", errors}};
  };
  Result<Recording> recording = readRecording(file);
  if (!recording) return failed(recording.describeErrors());
  Result<Scenario> scenario = replayScenario(recording.value(), file, paths);
  if (!scenario) return failed(scenario.describeErrors());
  AttemptPlan plan;
  plan.scenario = &scenario.value();
  plan.replay = &recording.value();
  plan.header = recording.value();
  plan.steps = recording->frame_count;
  plan.expert_time_s = expertTime(scenario.value());
  Result<std::unique_ptr<Attempt>> made = Attempt::create(plan, 1);
  if (!made) return failed(made.describeErrors());
  Attempt& attempt = *made.value();
  HudState hud;
  hud.active_view = startView(scenario.value());
  while (!attempt.spent()) attempt.stepDriven(hud);
  Json summary = {{"file", file}};
  summary.update(scoreSummary(reportJson(attempt)));
  summary["replay_matches"] = attempt.simulation().stateHash() == recording->final_hash;
  return summary;
}

const char* scoreUsage() {
  return "usage: rcvsim score [--out PREFIX] [--jobs N] FILE.rec...\n"
         "  re-scores recordings exactly as their live runs were scored, N processes at once\n"
         "  (default: one per core), into PREFIX.csv and PREFIX.json (default: scores)\n";
}

int scoreRecordings(const std::vector<std::string>& args, const AppPaths& paths) {
  const std::optional<ScoreOptions> o = parseScoreOptions(args);
  if (!o) {
    std::fputs(scoreUsage(), stderr);
    return kExitBadInput;
  }
  const auto start = std::chrono::steady_clock::now();
  // the workers' results go to a folder of this process's own, gone on every way out
  Result<TemporaryFolder> folder = TemporaryFolder::create("rcvsim-score-");
  if (!folder) {
    std::fprintf(stderr, "rcvsim: %s\n", folder.errors()[0].describe().c_str());
    return kExitError;
  }
  const fs::path dir = folder->path();
  std::fflush(stdout);
  std::vector<pid_t> workers;
  for (int w = 0; w < o->jobs; ++w) {
    const pid_t pid = fork();
    if (pid == 0) {
      work(w, o->jobs, *o, dir, paths);
      std::fflush(stdout);
      _exit(0);
    }
    if (pid > 0) workers.push_back(pid);
  }
  for (pid_t pid : workers) waitpid(pid, nullptr, 0);
  Json runs = Json::array();
  int bad = 0;
  for (size_t i = 0; i < o->files.size(); ++i) {
    runs.push_back(readResult(dir / (std::to_string(i) + ".json"), o->files[i]));
    bad += runs.back().contains("error");
    if (runs.back().contains("error"))
      std::fprintf(stderr, "rcvsim: %s\n", runs.back()["error"].get<std::string>().c_str());
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const Json all = {{"schema", "rcvsim-scores"}, {"version", 1}, {"runs", runs}};
  for (const auto& [suffix, text] :
       {std::pair{".json", all.dump(2) + "\n"}, {".csv", scoresCsv(runs)}})
    if (Status s = writeFileAtomically(o->prefix + suffix, text); !s) {
      std::fprintf(stderr, "rcvsim: %s\n", s.describeErrors().c_str());
      return kExitError;
    }
  std::printf("scored       %zu recordings with %d processes in %.2f s: %s.csv, %s.json\n",
              o->files.size(), o->jobs, wall, o->prefix.c_str(), o->prefix.c_str());
  for (const Json& r : runs)
    if (!r.contains("error"))
      std::printf("  %5.1f  %-8s %s\n",
                  r["score"]["total"].is_number() ? r["score"]["total"].get<double>() : 0.0,
                  r["result"].get<std::string>().c_str(), r["file"].get<std::string>().c_str());
  return bad ? kExitBadInput : kExitSuccess;
}

}  // namespace rcvsim
