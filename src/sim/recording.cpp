#include "rcvsim/sim/recording.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <string_view>
#include <vector>

#include "rcvsim/core/event.h"
#include "rcvsim/core/files.h"
#include "rcvsim/core/hash.h"
#include "rcvsim/core/quote.h"
#include "rcvsim/sim/assessment.h"

namespace rcvsim {

namespace {

namespace fs = std::filesystem;

constexpr std::string_view kMagic = "rcvsim-recording 2";
// farthest a path's sample may lie from the origin: no terrain is wider (m)
constexpr double kFarthestPathPoint = 1e6;
// step rates the simulation accepts (validateSimulationDef)
constexpr double kMinStepHz = 30, kMaxStepHz = 2000;
// the header's lines are in a fixed order: the magic, seed, step_hz, frames, scenario, folder
constexpr int kFolderLine = 6;
// the longest file name Linux allows
constexpr size_t kMaxFileName = 255;

uint64_t checksum(std::string_view text) {
  StateHasher hasher;
  hasher.addBytes(text.data(), text.size());
  return hasher.value();
}

// %.9g prints a float that reads back to the same bits
std::string formatChange(const ControlChange& c) {
  char line[128];
  std::snprintf(line, sizeof line, "%llu %.9g %.9g %d %d %u\n",
                static_cast<unsigned long long>(c.step), double(c.frame.throttle),
                double(c.frame.steering), int(c.frame.gear), int(c.frame.handbrake),
                c.frame.buttons);
  return line;
}

// settings and faults as numbers only, %.17g so they read back to the same bits
std::string formatLinkCommand(unsigned long long step, const LinkCommand& c) {
  char line[512];
  std::string out;
  if (const auto& s = c.settings) {
    std::snprintf(line, sizeof line,
                  "link %llu %d %.17g %.17g %.17g %.17g %.17g %.17g %.17g %d %.17g %.17g\n", step,
                  int(s->kind), s->latency_ms, s->jitter_ms, s->frame_rate, s->bandwidth_bps,
                  s->loss, s->range_m, s->control_timeout_s, int(s->single_feed),
                  s->key_frame_interval_s, s->no_signal_timeout_s);
    out.append(line);
  }
  if (const auto& f = c.fault) {
    std::snprintf(line, sizeof line, "fault %llu %d %.17g %d %.17g %.17g\n", step, int(f->kind),
                  f->duration_s, f->camera, f->bandwidth_bps, f->level);
    out.append(line);
  }
  return out;
}

// a line per command; a message or a note is its byte count and then its text on a line
std::string formatCommand(const RecordedCommand& c) {
  const auto step = static_cast<unsigned long long>(c.step);
  char line[256];
  return std::visit(Overloaded{
                        [&](const LinkCommand& l) { return formatLinkCommand(step, l); },
                        [&](const VehicleFault& f) {
                          std::snprintf(line, sizeof line, "vfault %llu %d %d %.17g %.17g\n", step,
                                        int(f.kind), f.side, f.fraction, f.duration_s);
                          return std::string(line);
                        },
                        [&](const WeatherChange& w) {
                          std::snprintf(line, sizeof line, "weather %llu %.17g %.17g\n", step,
                                        w.fog_density, w.time_of_day_h);
                          return std::string(line);
                        },
                        [&](InstructorOrder o) {
                          std::snprintf(line, sizeof line, "order %llu %d\n", step, int(o));
                          return std::string(line);
                        },
                        [&](const InstructorText& t) {
                          return std::string(t.note ? "note " : "message ") + std::to_string(step) +
                                 " " + std::to_string(t.text.size()) + "\n" + t.text + "\n";
                        },
                    },
                    c.command);
}

void appendBlock(std::string& out, const char* key, const std::string& bytes) {
  out += std::string(key) + " " + std::to_string(bytes.size()) + "\n" + bytes + "\n";
}

template <typename T>
bool parseNumber(std::string_view text, T& out) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return !text.empty() && ec == std::errc() && end == text.data() + text.size();
}

// The fields of a line, between single spaces: "1  2" has an empty field, which no number is.
std::vector<std::string_view> fieldsOf(std::string_view line) {
  std::vector<std::string_view> fields;
  for (size_t at = 0;;) {
    const size_t space = line.find(' ', at);
    fields.push_back(line.substr(at, space == std::string_view::npos ? space : space - at));
    if (space == std::string_view::npos) return fields;
    at = space + 1;
  }
}

// Each field as the number type of its out-pointer, strictly: a whole field, in the type's
// range (an unsigned field takes no sign), and exactly as many fields as there are numbers.
template <typename... T>
bool parseFields(const std::vector<std::string_view>& fields, size_t first, T*... out) {
  if (fields.size() != first + sizeof...(T)) return false;
  size_t i = first;
  return (parseNumber(fields[i++], *out) && ...);
}

// why a scenario line is not a file name (or nothing: a recording made in code), or empty
std::string fileNameProblem(std::string_view name) {
  if (name.size() > kMaxFileName)
    return "a name of " + std::to_string(name.size()) + " bytes is no file name (at most " +
           std::to_string(kMaxFileName) + ")";
  const bool plain = std::none_of(name.begin(), name.end(), [](char c) {
    return c == '/' || static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
  });
  return plain ? "" : quote(name) + " is no file name (it has a '/' or a control character)";
}

// why a folder line cannot be the scenario's folder, or empty: it must stay inside the
// recording's folder (or the assets)
std::string folderProblem(std::string_view folder) {
  if (folder.empty()) return "expected \"folder PATH\", relative to the recording";
  const fs::path path(folder);
  if (path.is_absolute() || path.has_root_name() || path.has_root_directory())
    return "the folder " + quote(folder) +
           " is absolute; a recording names its scenario's folder relative to itself (a "
           "recording made before this rule: record it again)";
  for (const fs::path& part : path)
    if (part == "..") return "the folder " + quote(folder) + " leads out of the recording's folder";
  return "";
}

// walks the text line by line; errors carry the line they are on
class Cursor {
 public:
  Cursor(std::string_view text, const std::string& name) : text_(text), name_(name) {}

  Error fail(const std::string& field, const std::string& message) const {
    return Error{name_, line_, 0, field, message};
  }
  bool atEnd() const { return offset_ >= text_.size(); }
  // the text not read yet
  std::string_view rest() const { return text_.substr(std::min(offset_, text_.size())); }
  std::string_view line() {
    ++line_;
    const size_t end = text_.find('\n', offset_);
    const size_t stop = end == std::string_view::npos ? text_.size() : end;
    const std::string_view line = text_.substr(offset_, stop - offset_);
    offset_ = stop + 1;
    return line;
  }
  // "key value"; false when the line is something else
  bool header(std::string_view key, std::string_view& value) {
    const std::string_view l = line();
    if (l.size() <= key.size() || !l.starts_with(key) || l[key.size()] != ' ') return false;
    value = l.substr(key.size() + 1);
    return true;
  }
  // `count` raw bytes and the newline after them; checked against what is left first
  bool bytes(size_t count, std::string& out) {
    if (offset_ >= text_.size() || count >= text_.size() - offset_ ||
        text_[offset_ + count] != '\n')
      return false;
    out.assign(text_.substr(offset_, count));
    for (char c : out) line_ += c == '\n';
    offset_ += count + 1;
    ++line_;
    return true;
  }

 private:
  std::string_view text_;
  const std::string& name_;
  size_t offset_ = 0;
  int line_ = 0;
};

Status parseHeader(Cursor& in, Recording& r, const RecordingLimits& limits) {
  std::string_view seed, hz, frames, scenario, folder;
  if (!in.header("seed", seed) || !parseNumber(seed, r.seed))
    return in.fail("seed", "expected \"seed N\" with a non-negative integer");
  if (!in.header("step_hz", hz) || !parseNumber(hz, r.step_hz))
    return in.fail("step_hz", "expected \"step_hz HZ\"");
  if (!(r.step_hz >= kMinStepHz && r.step_hz <= kMaxStepHz))
    return in.fail("step_hz", "out of the simulator's range [30, 2000] Hz");
  if (!in.header("frames", frames) || !parseNumber(frames, r.frame_count))
    return in.fail("frames", "expected \"frames N\"");
  if (double(r.frame_count) > limits.max_hours * 3600.0 * r.step_hz)
    return in.fail("frames", "more frames than " + std::to_string(int(limits.max_hours)) +
                                 " hours of simulated time");
  if (!in.header("scenario", scenario)) return in.fail("scenario", "expected \"scenario NAME\"");
  if (const std::string problem = fileNameProblem(scenario); !problem.empty())
    return in.fail("scenario", problem);
  r.scenario_name = std::string(scenario);
  if (!in.header("folder", folder)) return in.fail("folder", "expected \"folder PATH\"");
  if (const std::string problem = folderProblem(folder); !problem.empty())
    return in.fail("folder", problem);
  r.scenario_folder = std::string(folder);
  for (const auto& [key, out] : {std::pair{"scenario_bytes", &r.scenario_text},
                                 std::pair{"vehicle_bytes", &r.vehicle_text}}) {
    std::string_view count_text;
    size_t count = 0;
    if (!in.header(key, count_text) || !parseNumber(count_text, count))
      return in.fail(key, std::string("expected \"") + key + " N\"");
    if (count > limits.max_embedded_bytes)
      return in.fail(key, "an embedded file over " + std::to_string(limits.max_embedded_bytes) +
                              " bytes; not a recording this simulator writes");
    if (!in.bytes(count, *out))
      return in.fail(key, "the embedded file is cut short or not followed by a new line");
  }
  return Ok{};
}

Status parseChange(Cursor& in, std::string_view line, Recording& r) {
  uint64_t step = 0, buttons = 0;
  double throttle = 0, steering = 0;
  unsigned gear = 0, handbrake = 0;
  if (!parseFields(fieldsOf(line), 0, &step, &throttle, &steering, &gear, &handbrake, &buttons))
    return in.fail("frame",
                   "expected \"step throttle steering gear handbrake buttons\", each a number "
                   "in its range");
  const uint64_t first_free = r.changes.empty() ? 0 : r.changes.back().step + 1;
  if (step < first_free || step >= r.frame_count)
    return in.fail("frame", "step " + std::to_string(step) + " is out of order or beyond frames");
  if (!(throttle >= -1 && throttle <= 1 && steering >= -1 && steering <= 1) || gear > 1 ||
      handbrake > 1)
    return in.fail("frame", "value out of range");
  if (buttons & ~uint64_t(kAllButtons))
    return in.fail("frame", "buttons " + std::to_string(buttons) +
                                " names a button there is none of (the buttons are 0 to " +
                                std::to_string(kAllButtons) + ", a bit each)");
  r.changes.push_back({step, ControlFrame{float(throttle), float(steering), Gear(gear),
                                          handbrake != 0, uint32_t(buttons)}});
  return Ok{};
}

// the step of a command's line: in order, within the frames, and within the number allowed
Status commandStep(Cursor& in, const char* field, uint64_t step, const Recording& r,
                   const RecordingLimits& limits) {
  const uint64_t first = r.commands.empty() ? 0 : r.commands.back().step;
  if (step < first || step >= r.frame_count)
    return in.fail(field, "step " + std::to_string(step) + " is out of order or beyond frames");
  if (r.commands.size() >= limits.max_commands)
    return in.fail(field, "more than " + std::to_string(limits.max_commands) +
                              " instructor's commands; not a recording this simulator writes");
  return Ok{};
}

// a command checked as a live one is, then kept at its step
Status keepCommand(Cursor& in, const char* field, uint64_t step, InstructorCommand command,
                   Recording& r, const RecordingLimits& limits) {
  if (const std::string problem = instructorCommandProblem(command); !problem.empty())
    return in.fail(field, problem);
  if (Status ordered = commandStep(in, field, step, r, limits); !ordered) return ordered;
  r.commands.push_back({step, std::move(command)});
  return Ok{};
}

Status parseLinkSettings(Cursor& in, std::string_view line, Recording& r,
                         const RecordingLimits& limits) {
  uint64_t step = 0;
  unsigned kind = 0, single = 0;
  LinkSettings s;
  if (!parseFields(fieldsOf(line), 1, &step, &kind, &s.latency_ms, &s.jitter_ms, &s.frame_rate,
                   &s.bandwidth_bps, &s.loss, &s.range_m, &s.control_timeout_s, &single,
                   &s.key_frame_interval_s, &s.no_signal_timeout_s))
    return in.fail("link",
                   "expected \"link step kind latency jitter fps bandwidth loss range "
                   "timeout single key_frame no_signal\"");
  if (kind > unsigned(LinkKind::Analogue) || single > 1)
    return in.fail("link", "value out of range");
  s.kind = LinkKind(kind);
  s.single_feed = single != 0;
  return keepCommand(in, "link", step, LinkCommand{s, std::nullopt}, r, limits);
}

Status parseLinkFault(Cursor& in, std::string_view line, Recording& r,
                      const RecordingLimits& limits) {
  uint64_t step = 0;
  unsigned kind = 0;
  LinkFault f;
  if (!parseFields(fieldsOf(line), 1, &step, &kind, &f.duration_s, &f.camera, &f.bandwidth_bps,
                   &f.level))
    return in.fail("fault", "expected \"fault step kind duration camera bandwidth level\"");
  if (kind > unsigned(LinkFaultKind::DustStorm)) return in.fail("fault", "unknown kind");
  f.kind = LinkFaultKind(kind);
  return keepCommand(in, "fault", step, LinkCommand{std::nullopt, f}, r, limits);
}

Status parseVehicleFault(Cursor& in, std::string_view line, Recording& r,
                         const RecordingLimits& limits) {
  uint64_t step = 0;
  unsigned kind = 0;
  VehicleFault f;
  if (!parseFields(fieldsOf(line), 1, &step, &kind, &f.side, &f.fraction, &f.duration_s))
    return in.fail("vfault", "expected \"vfault step kind side fraction duration\"");
  if (kind > unsigned(VehicleFaultKind::Power)) return in.fail("vfault", "unknown kind");
  f.kind = VehicleFaultKind(kind);
  return keepCommand(in, "vfault", step, f, r, limits);
}

Status parseWeather(Cursor& in, std::string_view line, Recording& r,
                    const RecordingLimits& limits) {
  uint64_t step = 0;
  WeatherChange w;
  if (!parseFields(fieldsOf(line), 1, &step, &w.fog_density, &w.time_of_day_h))
    return in.fail("weather", "expected \"weather step fog_density time_of_day_h\"");
  return keepCommand(in, "weather", step, w, r, limits);
}

Status parseOrder(Cursor& in, std::string_view line, Recording& r, const RecordingLimits& limits) {
  uint64_t step = 0;
  unsigned order = 0;
  if (!parseFields(fieldsOf(line), 1, &step, &order) || order >= unsigned(kInstructorOrderCount))
    return in.fail("order", "expected \"order step N\" with N an order (0 to " +
                                std::to_string(kInstructorOrderCount - 1) + ")");
  return keepCommand(in, "order", step, InstructorOrder(order), r, limits);
}

// "message step bytes" or "note step bytes", then the text on a line of its own
Status parseWords(Cursor& in, std::string_view line, bool note, Recording& r,
                  const RecordingLimits& limits) {
  const char* field = note ? "note" : "message";
  uint64_t step = 0;
  size_t bytes = 0;
  if (!parseFields(fieldsOf(line), 1, &step, &bytes) || bytes > kMaxInstructorTextBytes)
    return in.fail(field, std::string("expected \"") + field + " step bytes\" with at most " +
                              std::to_string(kMaxInstructorTextBytes) + " bytes");
  InstructorText text{note, {}};
  if (!in.bytes(bytes, text.text))
    return in.fail(field, "the text is cut short or not followed by a new line");
  return keepCommand(in, field, step, std::move(text), r, limits);
}

// "path x y": a sample of the chassis' path, at most one per sampling interval of the frames
Status parsePathPoint(Cursor& in, std::string_view line, Recording& r) {
  Eigen::Vector2d p;
  if (!parseFields(fieldsOf(line), 1, &p.x(), &p.y()) || !p.allFinite() ||
      p.cwiseAbs().maxCoeff() > kFarthestPathPoint)
    return in.fail("path", "expected \"path x y\", two finite numbers within " +
                               std::to_string(int(kFarthestPathPoint)) + " m");
  const double samples = double(r.frame_count) / (r.step_hz * RunSeries{}.dt_s) + 1;
  if (double(r.path.size()) >= samples)
    return in.fail("path", "more samples than " + std::to_string(r.frame_count) +
                               " frames give at one each " + std::to_string(RunSeries{}.dt_s) +
                               " s");
  r.path.push_back(p);
  return Ok{};
}

// Allocates the frames and the link commands once, at the size the body's lines ask for (a
// control frame's line starts with its step, a link command's with "link" or "fault"): a vector
// grown by doubling would hold up to twice that, and three times while it moves.
void reserveEntries(std::string_view body, Recording& r, const RecordingLimits& limits) {
  size_t frames = 0, commands = 0;
  for (size_t at = 0; at < body.size();) {
    frames += body[at] >= '0' && body[at] <= '9';
    commands += body[at] >= 'a' && body[at] <= 'z' && !body.substr(at).starts_with("path ");
    const size_t end = body.find('\n', at);
    if (end == std::string_view::npos) break;
    at = end + 1;
  }
  r.changes.reserve(size_t(std::min<uint64_t>(frames, r.frame_count)));
  r.commands.reserve(std::min(commands, limits.max_commands));
}

// The scenario folder as a recording at `path` records it: relative to the recording's folder
// when it lies inside it; "." (the scenario's own files beside the recording) when it does not.
std::string folderLine(const std::string& scenario_folder, const std::string& path) {
  std::error_code ec;
  const fs::path recording_folder = fs::weakly_canonical(fs::absolute(path, ec).parent_path(), ec);
  const fs::path folder =
      fs::weakly_canonical(fs::absolute(scenario_folder.empty() ? "." : scenario_folder, ec), ec);
  const fs::path relative = folder.lexically_relative(recording_folder);
  if (ec || relative.empty() || *relative.begin() == "..") return ".";
  return relative.string();
}

// whether `path` lies inside `root` (both canonical)
bool inside(const fs::path& path, const fs::path& root) {
  const fs::path relative = path.lexically_relative(root);
  return !relative.empty() && *relative.begin() != "..";
}

}  // namespace

void Recording::append(const ControlFrame& frame) {
  // steps between changes repeat the last frame without its one-shot buttons
  ControlFrame held = changes.empty() ? ControlFrame{} : changes.back().frame;
  held.buttons = 0;
  if (changes.empty() || !(frame == held)) changes.push_back({frame_count, frame});
  ++frame_count;
}

std::string formatRecording(const Recording& r) {
  std::string body = std::string(kMagic) + "\n";
  body += "seed " + std::to_string(r.seed) + "\n";
  char hz[32];
  std::snprintf(hz, sizeof hz, "%.17g", r.step_hz);
  body += std::string("step_hz ") + hz + "\n";
  body += "frames " + std::to_string(r.frame_count) + "\n";
  body += "scenario " + r.scenario_name + "\n";
  body += "folder " + (r.scenario_folder.empty() ? "." : r.scenario_folder) + "\n";
  appendBlock(body, "scenario_bytes", r.scenario_text);
  appendBlock(body, "vehicle_bytes", r.vehicle_text);
  body += "# step throttle steering gear handbrake buttons (a line only where the frame changes)\n";
  for (const ControlChange& c : r.changes) body += formatChange(c);
  if (!r.commands.empty())
    body += "# the instructor's commands (link, fault, vfault, weather, order, message, note)\n";
  for (const RecordedCommand& c : r.commands) body += formatCommand(c);
  if (!r.path.empty()) body += "# the chassis' path: x y (m), a line per sample\n";
  for (const Eigen::Vector2d& p : r.path) {
    // a tenth of a millimetre, far finer than a path is compared at, for 20 bytes a sample
    char line[64];
    std::snprintf(line, sizeof line, "path %.4f %.4f\n", p.x(), p.y());
    body += line;
  }
  body += "end " + hashToHex(r.final_hash) + " " + hashToHex(checksum(body)) + "\n";
  return body;
}

Status writeRecording(const std::string& path, const Recording& recording) {
  Recording relative = recording;
  relative.scenario_folder = folderLine(recording.scenario_folder, path);
  return writeFileAtomically(path, formatRecording(relative));
}

Result<Recording> parseRecording(const std::string& text, const std::string& name,
                                 const RecordingLimits& limits) {
  if (text.size() > limits.max_file_bytes)
    return Error{name, 0, 0, "",
                 "larger than " + std::to_string(limits.max_file_bytes) +
                     " bytes; not a recording this simulator writes"};
  if (std::string_view(text).starts_with(std::string(kMagic) + "\r\n"))
    return Error{name, 1, 19, "",
                 "the recording has Windows line endings (CR LF), which its checksum does not "
                 "cover: convert it back (dos2unix) and keep recordings out of line-ending "
                 "conversion (.gitattributes: *.rec -text)"};
  if (!std::string_view(text).starts_with(std::string(kMagic) + "\n")) {
    const bool old = std::string_view(text).starts_with("rcvsim-recording 1\n");
    return Error{name, 1, 1, "",
                 old ? "a recording of format 1, which did not keep its scenario; record it again"
                     : "not an rcvsim recording (expected \"" + std::string(kMagic) + "\")"};
  }
  // the checksum first: nothing is built from a file that was altered or cut short
  const size_t end = text.rfind("\nend ");
  if (end == std::string::npos)
    return Error{name, 0, 0, "end", "recording is truncated: it has no end line"};
  char hash_text[17] = {}, sum_text[17] = {};
  if (std::sscanf(text.c_str() + end + 1, "end %16s %16s", hash_text, sum_text) != 2)
    return Error{name, 0, 0, "end", "malformed end line"};
  if (std::strtoull(sum_text, nullptr, 16) != checksum(std::string_view(text).substr(0, end + 1)))
    return Error{name, 0, 0, "end", "checksum mismatch: the recording was altered or corrupted"};

  Recording r;
  r.final_hash = std::strtoull(hash_text, nullptr, 16);
  Cursor in(std::string_view(text).substr(0, end + 1), name);
  in.line();  // the magic line
  if (Status header = parseHeader(in, r, limits); !header) return header.errors();
  reserveEntries(in.rest(), r, limits);
  while (!in.atEnd()) {
    const std::string_view line = in.line();
    if (line.empty() || line.front() == '#') continue;
    const Status parsed = line.starts_with("link ")      ? parseLinkSettings(in, line, r, limits)
                          : line.starts_with("fault ")   ? parseLinkFault(in, line, r, limits)
                          : line.starts_with("vfault ")  ? parseVehicleFault(in, line, r, limits)
                          : line.starts_with("weather ") ? parseWeather(in, line, r, limits)
                          : line.starts_with("order ")   ? parseOrder(in, line, r, limits)
                          : line.starts_with("message ") ? parseWords(in, line, false, r, limits)
                          : line.starts_with("note ")    ? parseWords(in, line, true, r, limits)
                          : line.starts_with("path ")    ? parsePathPoint(in, line, r)
                          : !r.path.empty()              ? in.fail("path", "a line after the path")
                          : !r.commands.empty()
                              ? in.fail("frame", "a control frame after the instructor's commands")
                              : parseChange(in, line, r);
    if (!parsed) return parsed.errors();
  }
  return r;
}

Result<std::string> recordingScenarioFolder(const Recording& recording,
                                            const std::string& recording_path,
                                            const std::string& assets) {
  std::error_code ec;
  const fs::path own =
      fs::weakly_canonical(fs::absolute(recording_path, ec).parent_path(), ec).lexically_normal();
  const fs::path assets_root = fs::weakly_canonical(fs::absolute(assets, ec), ec);
  for (const fs::path& root : {own, assets_root}) {
    const fs::path candidate = root / recording.scenario_folder;
    if (!fs::is_directory(candidate, ec)) continue;
    // its links resolved, so that a link inside cannot lead out
    const fs::path real = fs::canonical(candidate, ec);
    if (ec || (!inside(real, own) && !inside(real, assets_root)))
      return Error{recording_path, kFolderLine, 8, "folder",
                   "the folder " + quote(recording.scenario_folder) +
                       " leads out of the recording's folder and the assets folder; refused"};
    return real.string();
  }
  return own.string();
}

Result<Recording> readRecording(const std::string& path, const RecordingLimits& limits) {
  Result<std::string> text = readFileLimited(path, limits.max_file_bytes, "recording");
  if (!text) return text.errors();
  return parseRecording(text.value(), path, limits);
}

ControlFrame ReplayAutopilot::next(double) {
  commands_.clear();
  const std::vector<RecordedCommand>& commands = recording_.commands;
  for (; next_command_ < commands.size() && commands[next_command_].step <= step_; ++next_command_)
    if (commands[next_command_].step == step_) commands_.push_back(commands[next_command_].command);
  ControlFrame frame = held_;
  const std::vector<ControlChange>& changes = recording_.changes;
  if (next_change_ < changes.size() && changes[next_change_].step == step_) {
    frame = changes[next_change_++].frame;
    held_ = frame;
    held_.buttons = 0;
  }
  ++step_;
  return frame;
}

}  // namespace rcvsim
