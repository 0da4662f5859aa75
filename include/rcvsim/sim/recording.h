// A run's control-frame stream, written so that replaying it reproduces the run bit for bit.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rcvsim/core/control_frame.h"
#include "rcvsim/core/result.h"

namespace rcvsim {

/// Everything needed to replay a run, plus the hash it ended with.
struct Recording {
  uint64_t seed = 1;                 ///< the run's seed
  double step_hz = 240.0;            ///< fixed step rate
  std::string world = "default";     ///< which world the run drove in
  std::string vehicle;               ///< vehicle file, empty for the built-in defaults
  std::vector<ControlFrame> frames;  ///< one frame per step
  uint64_t final_hash = 0;           ///< state hash after the last step
};

/// Writes a recording as text (frames only where they change), ending in a checksum line.
Status writeRecording(const std::string& path, const Recording& recording);
/// Reads a recording; a truncated or altered file is an error naming the file and line.
Result<Recording> readRecording(const std::string& path);
/// Parses recording text; `source_name` names it in errors.
Result<Recording> parseRecording(const std::string& text, const std::string& source_name);
/// The text writeRecording writes.
std::string formatRecording(const Recording& recording);

}  // namespace rcvsim
