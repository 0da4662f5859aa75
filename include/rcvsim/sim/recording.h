// A run's control stream with the scenario it ran, written so that replaying it anywhere
// reproduces the run bit for bit. Recordings are untrusted input: sizes and the checksum are
// checked before anything is built from them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rcvsim/core/control_frame.h"
#include "rcvsim/core/instructor.h"
#include "rcvsim/core/math.h"
#include "rcvsim/core/result.h"
#include "rcvsim/sim/autopilot.h"

namespace rcvsim {

/// A control frame that differs from the one before it (or presses a button).
struct ControlChange {
  uint64_t step = 0;   ///< the step it applies from
  ControlFrame frame;  ///< the frame; buttons are pressed in this step only
  bool operator==(const ControlChange&) const = default;
};

/// An instructor's command and the step it applies from.
struct RecordedCommand {
  uint64_t step = 0;          ///< the step it applies from
  InstructorCommand command;  ///< what was commanded
};

/// Everything needed to replay a run, plus the hash it ended with.
struct Recording {
  uint64_t seed = 1;          ///< the run's seed
  double step_hz = 240.0;     ///< fixed step rate
  uint64_t frame_count = 0;   ///< steps recorded
  std::string scenario_name;  ///< the scenario's file name when recorded (for messages)
  /// where the scenario's own files (a heightmap, models) are looked for: a folder relative to
  /// the recording, inside its folder or the assets (recordingScenarioFolder); writeRecording
  /// takes an absolute folder here and writes it relative to where the recording goes
  std::string scenario_folder;
  std::string scenario_text;              ///< the scenario file, as it was
  std::string vehicle_text;               ///< the vehicle file the run used, as it was
  std::vector<ControlChange> changes;     ///< the control stream, one entry per change
  std::vector<RecordedCommand> commands;  ///< the instructor's commands, in order
  /// The chassis on the ground (x, y in m), sampled as the assessment samples it (RunSeries):
  /// a report compares a trainee's path with an expert's from these, without replaying it.
  std::vector<Eigen::Vector2d> path;
  uint64_t final_hash = 0;  ///< state hash after the last step

  /// Adds the next step's frame (stored only where it differs from the last or has buttons).
  void append(const ControlFrame& frame);
};

/// Limits past which a recording is refused before it is read further.
struct RecordingLimits {
  size_t max_file_bytes = 256u << 20;    ///< the whole file
  size_t max_embedded_bytes = 4u << 20;  ///< the scenario or the vehicle file inside it
  double max_hours = 24.0;               ///< frames may cover at most this much simulated time
  /// the instructor's commands: one per click in the panel or the station (a day of one a
  /// second is 86 400); each takes some 200 bytes parsed, from a line of some 40 (a message's
  /// text at most kMaxInstructorTextBytes more)
  size_t max_commands = 100000;
};

/// The text writeRecording writes: a header, the scenario and vehicle files, the changes, and an
/// end line with the final hash and a checksum of everything before it.
std::string formatRecording(const Recording& recording);
/// Writes a recording (to a temporary file beside it, then renamed into place), with its
/// scenario folder relative to `path`'s folder, or "." where it lies outside it (the scenario's
/// own files must then be beside the recording for it to replay).
Status writeRecording(const std::string& path, const Recording& recording);
/// Parses recording text; `source_name` names it in errors. The checksum is checked before the
/// body is read; every count is checked against the limits and the file's own size.
Result<Recording> parseRecording(const std::string& text, const std::string& source_name,
                                 const RecordingLimits& limits = {});
/// The folder a recording's scenario reads its own files from: its folder line inside the
/// recording's folder, else inside `assets`, with links resolved (a link out of both is an error
/// at the folder line); a folder that is not there is the recording's own folder.
Result<std::string> recordingScenarioFolder(const Recording& recording,
                                            const std::string& recording_path,
                                            const std::string& assets);
/// Reads a recording file (its size checked before it is read).
Result<Recording> readRecording(const std::string& path, const RecordingLimits& limits = {});

/// Plays a recording's control stream, step by step.
class ReplayAutopilot : public Autopilot {
 public:
  /// Plays `recording`, which must outlive it.
  explicit ReplayAutopilot(const Recording& recording) : recording_(recording) {}
  ControlFrame next(double time) override;
  std::span<const InstructorCommand> commands() const override { return commands_; }

 private:
  const Recording& recording_;
  uint64_t step_ = 0;
  size_t next_change_ = 0;
  size_t next_command_ = 0;
  std::vector<InstructorCommand> commands_;
  ControlFrame held_;
};

}  // namespace rcvsim
