// What an instructor does to a run, from the panel (F2) or the station: as values. Each command
// is applied at the start of a step, kept in the recording with that step, and makes an event
// whose source is the instructor, so a replay does it again and a report lists it apart from the
// trainee's own doing.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <variant>

#include "rcvsim/core/link.h"

namespace rcvsim {

/// What a vehicle fault does.
enum class VehicleFaultKind : uint8_t {
  TrackDrive,  ///< one track loses its drive: it rolls free
  Power,       ///< the engine gives only a fraction of its drive force to both tracks
};

/// A fault on the vehicle an instructor triggers; it starts at the step it is applied.
struct VehicleFault {
  VehicleFaultKind kind = VehicleFaultKind::Power;  ///< what it does
  int side = 0;                                     ///< track_drive: 0 the left track, 1 the right
  double fraction = 0.5;                            ///< power: the share of drive force left (0..1)
  double duration_s = 0.0;                          ///< how long it lasts (s); 0: to the end
};

/// Fog and the time of day, changed during a run (the scenario's `[environment]` keys).
struct WeatherChange {
  double fog_density = 0.0;     ///< exponential fog coefficient (1/m); 0 = clear
  double time_of_day_h = 12.0;  ///< local solar time (hours)
};

/// An order on the run itself.
enum class InstructorOrder : uint8_t {
  Pause,         ///< the run stops where it is; the trainee sees the pause screen
  Resume,        ///< the run goes on
  ResetVehicle,  ///< the vehicle is put back to its last safe pose
  Restart,       ///< the attempt ends, abandoned, and a new one starts
  End,           ///< the attempt ends, stopped by the instructor
};
/// Number of InstructorOrder values.
inline constexpr int kInstructorOrderCount = int(InstructorOrder::End) + 1;

/// Words from the instructor: a message the trainee reads on the HUD, or a note for the report.
struct InstructorText {
  bool note = false;  ///< a note on the timeline (not shown to the trainee); else a message
  std::string text;   ///< UTF-8, one paragraph
};

/// One instructor's command.
using InstructorCommand =
    std::variant<LinkCommand, VehicleFault, WeatherChange, InstructorOrder, InstructorText>;

/// Longest message or note (bytes): a few sentences, so it fits the HUD's banner.
inline constexpr size_t kMaxInstructorTextBytes = 500;
/// Ranges of the weather a command may set; the scenario reader's for `[environment]`.
inline constexpr Bounds kFogDensityBounds{0.0, 0.5};
/// See kFogDensityBounds (hours).
inline constexpr Bounds kTimeOfDayBounds{0.0, 24.0};

/// The first problem with a command ("fraction must lie in [0, 1]"), naming the field; empty:
/// none.
std::string instructorCommandProblem(const InstructorCommand& command);
/// Why `text` cannot be an instructor's message or note (empty, too long, not UTF-8, control
/// characters other than none); empty: it can.
std::string instructorTextProblem(std::string_view text);

/// Name of a vehicle fault kind ("track_drive", "power").
const char* vehicleFaultKindName(VehicleFaultKind kind);
/// Name of an order ("pause", "reset_vehicle").
const char* instructorOrderName(InstructorOrder order);

}  // namespace rcvsim
