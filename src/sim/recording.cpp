#include "rcvsim/sim/recording.h"

#include <charconv>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "rcvsim/core/hash.h"

namespace rcvsim {

namespace {

constexpr const char* kMagic = "rcvsim-recording 1";

uint64_t checksum(std::string_view text) {
  StateHasher hasher;
  hasher.addBytes(text.data(), text.size());
  return hasher.value();
}

// %.9g prints a float that reads back to the same bits
std::string formatFrame(uint64_t step, const ControlFrame& f) {
  char line[128];
  std::snprintf(line, sizeof line, "%llu %.9g %.9g %d %d %u\n",
                static_cast<unsigned long long>(step), double(f.throttle), double(f.steering),
                int(f.gear), int(f.handbrake), f.buttons);
  return line;
}

}  // namespace

std::string formatRecording(const Recording& r) {
  std::ostringstream body;
  body << kMagic << "\n";
  body << "seed " << r.seed << "\n";
  body << "step_hz " << r.step_hz << "\n";
  body << "world " << r.world << "\n";
  body << "vehicle " << (r.vehicle.empty() ? "-" : r.vehicle) << "\n";
  body << "frames " << r.frames.size() << "\n";
  body << "# step throttle steering gear handbrake buttons (a line only where the frame changes)\n";
  for (size_t i = 0; i < r.frames.size(); ++i)
    if (i == 0 || !(r.frames[i] == r.frames[i - 1]) || r.frames[i].buttons)
      body << formatFrame(i, r.frames[i]);
  std::string text = body.str();
  text += "end " + hashToHex(r.final_hash) + " " + hashToHex(checksum(text)) + "\n";
  return text;
}

Status writeRecording(const std::string& path, const Recording& recording) {
  // write beside the target and rename, so a failed write never leaves half a recording
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) return Error{path, 0, 0, "", "cannot write recording"};
    out << formatRecording(recording);
    if (!out.flush()) return Error{path, 0, 0, "", "cannot write recording"};
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0)
    return Error{path, 0, 0, "", "cannot move the recording into place"};
  return Ok{};
}

namespace {

// reads a recording line by line, keeping the line number and the bytes the checksum covers
class RecordingReader {
 public:
  RecordingReader(const std::string& text, const std::string& name)
      : text_(text), in_(text), name_(name) {}

  Error fail(const std::string& field, const std::string& message) const {
    return Error{name_, line_number_, 0, field, message};
  }
  bool next(std::string& line) {
    if (!std::getline(in_, line)) return false;
    ++line_number_;
    return true;
  }
  void covered(const std::string& line) { offset_ += line.size() + 1; }
  // "key value" on the next line
  bool header(const char* key, std::string& value) {
    std::string line;
    if (!next(line)) return false;
    covered(line);
    const std::string prefix = std::string(key) + " ";
    if (line.rfind(prefix, 0) != 0) return false;
    value = line.substr(prefix.size());
    return true;
  }
  uint64_t checksumSoFar() const { return checksum(std::string_view(text_).substr(0, offset_)); }
  int line() const { return line_number_; }
  const std::string& name() const { return name_; }

 private:
  const std::string& text_;
  std::istringstream in_;
  std::string name_;
  int line_number_ = 0;
  size_t offset_ = 0;
};

Status parseHeader(RecordingReader& in, Recording& r, size_t& frame_count) {
  std::string magic, seed, hz, frames;
  if (!in.next(magic) || magic != kMagic)
    return Error{in.name(), 1, 1, "",
                 "not an rcvsim recording (expected \"" + std::string(kMagic) + "\")"};
  in.covered(magic);
  if (!in.header("seed", seed)) return in.fail("seed", "expected \"seed N\"");
  if (!in.header("step_hz", hz)) return in.fail("step_hz", "expected \"step_hz N\"");
  if (!in.header("world", r.world)) return in.fail("world", "expected \"world NAME\"");
  if (!in.header("vehicle", r.vehicle)) return in.fail("vehicle", "expected \"vehicle PATH\"");
  if (r.vehicle == "-") r.vehicle.clear();
  if (!in.header("frames", frames)) return in.fail("frames", "expected \"frames N\"");
  try {
    r.seed = std::stoull(seed);
    r.step_hz = std::stod(hz);
    frame_count = std::stoull(frames);
  } catch (const std::exception&) {
    return in.fail("", "malformed header value");
  }
  if (!(r.step_hz >= 1 && r.step_hz <= 10000)) return in.fail("step_hz", "out of range [1, 10000]");
  if (frame_count > 100'000'000) return in.fail("frames", "implausibly many frames");
  return Ok{};
}

}  // namespace

Result<Recording> parseRecording(const std::string& text, const std::string& name) {
  Recording r;
  RecordingReader in(text, name);
  size_t frame_count = 0;
  if (Status header = parseHeader(in, r, frame_count); !header) return header.errors();
  ControlFrame current;
  size_t next_step = 0;
  std::string line;
  while (in.next(line)) {
    if (line.rfind("end ", 0) == 0) {
      char hash_text[17] = {}, sum_text[17] = {};
      if (std::sscanf(line.c_str(), "end %16s %16s", hash_text, sum_text) != 2)
        return in.fail("end", "malformed end line");
      if (std::strtoull(sum_text, nullptr, 16) != in.checksumSoFar())
        return in.fail("end", "checksum mismatch: the recording was altered or corrupted");
      r.final_hash = std::strtoull(hash_text, nullptr, 16);
      current.buttons = 0;
      r.frames.resize(frame_count, current);
      return r;
    }
    in.covered(line);
    if (line.empty() || line[0] == '#') continue;
    unsigned long long step = 0;
    double throttle = 0, steering = 0;
    int gear = 0, handbrake = 0;
    unsigned buttons = 0;
    char extra = 0;
    if (std::sscanf(line.c_str(), "%llu %lf %lf %d %d %u %c", &step, &throttle, &steering, &gear,
                    &handbrake, &buttons, &extra) != 6)
      return in.fail("frame", "expected \"step throttle steering gear handbrake buttons\"");
    if (step < next_step || step >= frame_count)
      return in.fail("frame", "step " + std::to_string(step) + " is out of order or beyond frames");
    if (!(throttle >= -1 && throttle <= 1 && steering >= -1 && steering <= 1) ||
        (gear != 0 && gear != 1) || (handbrake != 0 && handbrake != 1))
      return in.fail("frame", "value out of range");
    // steps between change lines repeat the last frame, without its one-shot buttons
    current.buttons = 0;
    r.frames.resize(step, current);
    current = ControlFrame{float(throttle), float(steering), Gear(gear), handbrake != 0, buttons};
    r.frames.push_back(current);
    next_step = step + 1;
  }
  return Error{name, in.line(), 0, "end",
               "recording is truncated: no end line after " + std::to_string(r.frames.size()) +
                   " of " + std::to_string(frame_count) + " frames"};
}

Result<Recording> readRecording(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path, 0, 0, "", "cannot open recording"};
  std::ostringstream text;
  text << in.rdbuf();
  return parseRecording(text.str(), path);
}

}  // namespace rcvsim
