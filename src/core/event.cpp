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

}  // namespace

const char* eventKindName(EventKind kind) {
  static constexpr std::array<const char*, 19> kNames = {
      "stability_reset", "body_removed",      "gear_changed",  "handbrake_changed", "impact",
      "break",           "fragments_expired", "attach",        "release",           "rope_taut",
      "objective_done",  "objective_failed",  "run_finished",  "action_refused",    "vehicle_reset",
      "link_lost",       "link_restored",     "failsafe_stop", "link_fault"};
  static_assert(kNames.size() == size_t(EventKind::LinkFaultStarted) + 1);
  return nameOf(kNames, kind);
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

}  // namespace rcvsim
