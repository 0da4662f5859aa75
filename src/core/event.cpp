#include "rcvsim/core/event.h"

#include <array>
#include <cstddef>

#include "rcvsim/core/snapshot.h"

namespace rcvsim {

namespace {

// names in enum order; an out-of-range value (a corrupt byte) reads as "unknown"
template <size_t N, typename Enum>
const char* nameOf(const std::array<const char*, N>& names, Enum value) {
  const auto index = static_cast<size_t>(value);
  return index < N ? names[index] : "unknown";
}

using Tone = EventTone;
using Role = EventRole;

// every kind in EventKind's order: its name, how it reads and its place in the story
constexpr std::array<EventKindInfo, kEventKindCount> kEventKinds = {{
    {"stability_reset", Tone::Bad, Role::Happening},
    {"body_removed", Tone::Neutral, Role::Happening},
    {"gear_changed", Tone::Neutral, Role::Control},
    {"handbrake_changed", Tone::Neutral, Role::Control},
    {"impact", Tone::Bad, Role::Happening},
    {"break", Tone::Neutral, Role::Happening},
    {"fragments_expired", Tone::Neutral, Role::Happening},
    {"attach", Tone::Neutral, Role::Happening},
    {"release", Tone::Neutral, Role::Happening},
    {"rope_taut", Tone::Neutral, Role::Happening},
    {"objective_done", Tone::Neutral, Role::Outcome},
    {"objective_failed", Tone::Bad, Role::Outcome},
    {"run_finished", Tone::Neutral, Role::Outcome},
    {"action_refused", Tone::Bad, Role::Happening},
    {"vehicle_reset", Tone::Bad, Role::Happening},
    {"link_lost", Tone::Bad, Role::Happening},
    {"link_restored", Tone::Neutral, Role::Happening},
    {"failsafe_stop", Tone::Bad, Role::Happening},
    {"link_fault", Tone::Neutral, Role::Happening},
    {"vehicle_fault", Tone::Neutral, Role::Happening},
    {"weather_changed", Tone::Neutral, Role::Happening},
    {"instructor_order", Tone::Neutral, Role::Happening},
    {"instructor_message", Tone::Neutral, Role::Happening},
    {"instructor_note", Tone::Neutral, Role::Happening},
}};

constexpr EventKindInfo kUnknownKind = {"unknown", Tone::Neutral, Role::Happening};

}  // namespace

const EventKindInfo& eventKindInfo(EventKind kind) {
  const auto index = static_cast<size_t>(kind);
  return index < kEventKinds.size() ? kEventKinds[index] : kUnknownKind;
}

PropId Event::prop() const {
  return std::visit(
      [](const auto& d) -> PropId {
        if constexpr (requires { d.prop; })
          return d.prop;
        else
          return {};
      },
      data);
}

const char* eventSourceName(EventSource source) {
  static constexpr std::array<const char*, kEventSourceCount> kNames = {
      "trainee", "instructor", "failsafe", "stability_guard", "scenario", "system"};
  return nameOf(kNames, source);
}

const char* materialName(Material material) {
  static constexpr std::array<const char*, 4> kNames = {"glass", "wood", "brick", "concrete"};
  return nameOf(kNames, material);
}

const char* vehiclePartName(VehiclePart part) {
  static constexpr std::array<const char*, 6> kNames = {"none",  "hull",   "guard",
                                                        "spike", "shield", "wheel"};
  return nameOf(kNames, part);
}

const char* bodyRoleName(BodyRole role) {
  static constexpr std::array<const char*, 8> kNames = {
      "terrain", "obstacle", "debris", "chassis", "wheel", "prop", "fragment", "plant"};
  return nameOf(kNames, role);
}

const char* objectiveStateName(ObjectiveState state) {
  static constexpr std::array<const char*, 4> kNames = {"pending", "current", "done", "failed"};
  return nameOf(kNames, state);
}

const char* runStateName(RunState state) {
  static constexpr std::array<const char*, 5> kNames = {"running", "success", "failure", "time-out",
                                                        "aborted"};
  return nameOf(kNames, state);
}

const char* holdName(Hold hold) {
  static constexpr std::array<const char*, 3> kNames = {"none", "tow_rope", "deck"};
  return nameOf(kNames, hold);
}

}  // namespace rcvsim
