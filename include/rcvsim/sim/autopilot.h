// Drivers without a person: the paper's benchmark flip-flop and a scripted command list.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "rcvsim/core/control_frame.h"
#include "rcvsim/core/instructor.h"
#include "rcvsim/core/math.h"
#include "rcvsim/core/result.h"

namespace rcvsim {

/// Produces a control frame for each moment of a run.
class Autopilot {
 public:
  virtual ~Autopilot() = default;
  /// The frame to apply at simulation time `time` (s); called once per step, in order.
  virtual ControlFrame next(double time) = 0;
  /// The instructor's commands that go with the step `next` last returned: a recording's; no
  /// other driver has any.
  virtual std::span<const InstructorCommand> commands() const { return {}; }
};

/// Commands nothing: the vehicle stands (for runs that show what doing nothing scores).
class IdleAutopilot : public Autopilot {
 public:
  ControlFrame next(double) override { return {}; }
};

/// Timing of the flip-flop driver.
struct FlipFlopSettings {
  double forward_seconds = 4.0;  ///< time driving straight before each turn
  double turn_seconds = 2.0;     ///< time turning right
  float throttle = 1.0f;         ///< throttle throughout
  float turn_steering = 0.9f;    ///< steering while turning; strong, so every camera sees the dust
};

/// The paper's benchmark driver: forward, then right, flipped by a delay, forever.
class FlipFlopAutopilot : public Autopilot {
 public:
  explicit FlipFlopAutopilot(const FlipFlopSettings& settings = {}) : settings_(settings) {}
  ControlFrame next(double time) override;

 private:
  FlipFlopSettings settings_;
};

/// One timed command: the fields it sets hold until a later command changes them.
struct ScriptCommand {
  double time = 0.0;              ///< when it takes effect (s)
  std::optional<float> throttle;  ///< new throttle
  std::optional<float> steering;  ///< new steering
  std::optional<Gear> gear;       ///< new gear
  std::optional<bool> handbrake;  ///< new handbrake state
  uint32_t buttons = 0;           ///< buttons pressed once, at this time
};

/// Largest autopilot script read: a recorded solution of a few minutes is some 10 KB.
inline constexpr size_t kMaxScriptBytes = size_t(4) << 20;

/// Plays a list of timed commands, sorted by time.
class ScriptedAutopilot : public Autopilot {
 public:
  explicit ScriptedAutopilot(std::vector<ScriptCommand> commands);
  ControlFrame next(double time) override;
  /// Parses a script (TOML: [[command]] tables with `at` and the fields to set).
  static Result<ScriptedAutopilot> parse(const std::string& text, const std::string& source_name);
  /// Reads a script file (at most kMaxScriptBytes).
  static Result<ScriptedAutopilot> load(const std::string& path);

 private:
  std::vector<ScriptCommand> commands_;
  size_t next_index_ = 0;
  ControlFrame held_;
};

/// How the waypoint driver steers.
struct WaypointSettings {
  double reach_m = 2.0;         ///< a waypoint is passed within this distance (m)
  double steering_gain = 1.2;   ///< steering per radian of heading error
  double pivot_error_deg = 50;  ///< past this heading error it turns on the spot
  /// after passing a waypoint it turns on the spot until within this of the next (deg; 0: no)
  double align_deg = 0;
  float throttle = 1.0f;  ///< throttle on the way
  bool loop = true;       ///< start again at the first waypoint after the last
};

/// Steering that turns a chassis at `heading` towards `bearing` (rad), `gain` per radian of
/// error: steering + turns right (clockwise), so a bearing to the left asks for negative.
float steeringTowards(double heading, double bearing, double gain);

/// A closed-loop driver: steers the chassis towards each ground point in turn (the soak's laps,
/// the proving ground's lanes).
class WaypointDriver {
 public:
  /// Drives through `waypoints` (x, y) in order.
  WaypointDriver(std::vector<Vec3> waypoints, const WaypointSettings& settings = {});
  /// The frame for a chassis at `chassis`; passes each waypoint it reaches.
  ControlFrame drive(const Pose& chassis);
  /// How many waypoints it has passed.
  uint64_t passed() const { return passed_; }
  /// Whether a driver that does not loop has passed its last waypoint.
  bool finished() const { return !settings_.loop && next_ >= waypoints_.size(); }

 private:
  std::vector<Vec3> waypoints_;
  WaypointSettings settings_;
  size_t next_ = 0;
  uint64_t passed_ = 0;
  bool aligning_ = false;  ///< turning on the spot towards the waypoint just made next
};

}  // namespace rcvsim
