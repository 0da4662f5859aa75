// The training layer's words and numbers, apart from drawing so that they are testable without
// a UI context: the way to the goal, tilt, clocks, prompts and event messages, menu selection.
#include <cmath>
#include <cstdio>

#include "rcvsim/hud/training_ui.h"

namespace rcvsim {

namespace {

constexpr double kDegrees = 180.0 / M_PI;

std::string propName(const SessionInfo& info, PropId prop) {
  return prop.index < info.prop_names.size() ? info.prop_names[prop.index] : "the load";
}

std::string objectiveName(const std::vector<ObjectiveSnapshot>& objectives, ObjectiveId id) {
  return id.index < objectives.size() ? objectives[id.index].description : "an objective";
}

}  // namespace

std::optional<Guidance> currentGuidance(const SimSnapshot& snap) {
  for (const ObjectiveSnapshot& o : snap.objectives) {
    if (o.state != ObjectiveState::Current) continue;
    // a prop to fetch comes first; once it is held, the zone it goes to
    const bool holding =
        o.target.valid() && (snap.hold.carried == o.target || snap.hold.towed == o.target);
    Eigen::Vector2d place;
    if (o.target.valid() && !holding)
      place = o.target_position.head<2>();
    else if (o.zone)
      place = o.zone->anchor;
    else
      return std::nullopt;
    const Pose& chassis = snap.vehicle.chassis;
    const Eigen::Vector2d to = place - chassis.position.head<2>();
    Guidance g;
    g.what = o.description;
    g.distance_m = to.norm();
    // yaw turns anticlockwise, so a place to the right has a smaller angle than the heading
    g.bearing_deg = -wrapAngle(std::atan2(to.y(), to.x()) - chassis.yaw()) * kDegrees;
    return g;
  }
  return std::nullopt;
}

std::optional<SpeedLimitReading> speedLimitReading(const SimSnapshot& snap) {
  std::optional<SpeedLimitReading> out;
  const double speed = displayedKmh(std::abs(snap.vehicle.ground_speed));
  for (const ObjectiveSnapshot& o : snap.objectives) {
    if (o.speed_limit_mps <= 0 || !(o.in_force || o.failed())) continue;
    SpeedLimitReading r;
    r.limit_kmh = displayedKmh(o.speed_limit_mps);
    r.speed_kmh = speed;
    r.broken = o.failed();
    r.warning = !r.broken && speed >= kSpeedWarning * r.limit_kmh;
    // a broken limit is the news; else the tightest one in force
    if (!out || r.broken || (!out->broken && r.limit_kmh < out->limit_kmh)) out = r;
  }
  return out;
}

std::string formatClock(double seconds) {
  const long total = std::lround(std::floor(std::max(0.0, seconds)));
  char text[32];
  if (total >= 3600)
    std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", total / 3600, total / 60 % 60, total % 60);
  else
    std::snprintf(text, sizeof text, "%02ld:%02ld", total / 60, total % 60);
  return text;
}

std::vector<std::string> holdPrompts(const HoldSnapshot& hold, const SessionInfo& info) {
  std::vector<std::string> out;
  if (hold.towed.valid())
    out.push_back(info.tow_control + "  untie the rope from " + propName(info, hold.towed));
  else if (hold.tow_in_reach.valid())
    out.push_back(info.tow_control + "  tie the rope to " + propName(info, hold.tow_in_reach));
  if (hold.carried.valid())
    out.push_back(info.carry_control + "  set " + propName(info, hold.carried) + " down");
  else if (hold.carry_in_reach.valid())
    out.push_back(info.carry_control + "  pick up " + propName(info, hold.carry_in_reach));
  return out;
}

std::string eventMessage(const Event& e, const SessionInfo& info,
                         const std::vector<ObjectiveSnapshot>& objectives) {
  return std::visit(
      Overloaded{
          [](const ActionRefusedData& d) -> std::string {
            if (d.refusal == Refusal::NoRoomToSetDown)
              return "No free ground on the right to set the load down: move to open ground";
            return d.hold == Hold::TowRope
                       ? "Nothing to tow in reach: back the tow eye up to a towable load"
                       : "Nothing to carry in reach: drive up beside the load";
          },
          [&](const AttachData& d) {
            return d.hold == Hold::TowRope ? "Rope tied to " + propName(info, d.prop)
                                           : propName(info, d.prop) + " is on the deck";
          },
          [&](const ReleaseData& d) {
            return d.hold == Hold::TowRope ? "Rope untied from " + propName(info, d.prop)
                                           : propName(info, d.prop) + " set down";
          },
          [](const VehicleResetData&) {
            return std::string("Vehicle put back where it last stood safely");
          },
          [](const LinkLostData&) {
            return std::string("Radio link lost: the vehicle stops if commands stay silent");
          },
          [](const LinkRestoredData&) { return std::string("Radio link back"); },
          [](const FailsafeStopData&) {
            return std::string(
                "Failsafe stop: release the controls to drive again once the link is back");
          },
          [](const StabilityResetData&) {
            return std::string(
                "The vehicle left the ground and was put back where it last stood safely");
          },
          [&](const ObjectiveDoneData& d) {
            return "Done: " + objectiveName(objectives, d.objective);
          },
          [&](const ObjectiveFailedData& d) {
            return "Failed: " + objectiveName(objectives, d.objective);
          },
          [&](const BreakData& d) { return propName(info, d.prop) + " broke"; },
          [](const InstructorMessageData& d) { return "Instructor: " + d.text; },
          [](const auto&) { return std::string(); },
      },
      e.data);
}

int MenuCursor::navigate(const UiInput& input, int count) {
  if (count <= 0) return -1;
  if (input.up) selected = (selected + count - 1) % count;
  if (input.down) selected = (selected + 1) % count;
  selected = std::clamp(selected, 0, count - 1);
  return input.confirm ? selected : -1;
}

}  // namespace rcvsim
