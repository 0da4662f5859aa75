// Text for people, made from typed events when they are printed.
#include <cstdio>

#include "rcvsim/scenario/scenario.h"
#include "rcvsim/sim/simulation.h"

namespace rcvsim {

namespace {

std::string propName(const SimulationDef& def, PropId prop) {
  return prop.index < def.props.size() ? "`" + def.props[prop.index].name + "`" : "a prop";
}

std::string objectiveText(const SimulationDef& def, ObjectiveId objective) {
  if (objective.index >= def.objectives.size()) return "objective";
  return describeObjective(def.objectives[objective.index]);
}

// what an impact hit, as specifically as the event says
std::string hitText(const Event& e, const SimulationDef& def) {
  if (e.prop.valid()) return propName(def, e.prop);
  if (e.obstacle.valid()) {
    const size_t i = e.obstacle.index;
    const bool named = i < def.world.obstacles.size() && !def.world.obstacles[i].name.empty();
    return named ? "`" + def.world.obstacles[i].name + "`" : "obstacle " + std::to_string(i);
  }
  if (e.plant.valid()) return "a tree or rock";
  return bodyRoleName(e.hit);
}

std::string formatted(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

std::string linkFaultText(const LinkFault& f, const SimulationDef& def) {
  std::string text;
  switch (f.kind) {
    case LinkFaultKind::CameraFail: {
      const auto& cameras = def.vehicle.cameras;
      const bool known = f.camera >= 0 && f.camera < int(cameras.size());
      text = "camera " + (known ? cameras[size_t(f.camera)].name : std::to_string(f.camera));
      text += " fails";
      break;
    }
    case LinkFaultKind::Dropout:
      text = "radio link drops";
      break;
    case LinkFaultKind::Bandwidth:
      text = formatted("video bandwidth falls to %.0f kbit/s", f.bandwidth_bps / 1000);
      break;
    case LinkFaultKind::DustStorm:
      text = formatted("dust storm (thickness %.2f)", f.level);
      break;
  }
  text += f.duration_s > 0 ? formatted(" for %.1f s", f.duration_s) : " for the rest of the run";
  return text;
}

}  // namespace

std::string describeEvent(const Event& e, const SimulationDef& def) {
  switch (e.kind) {
    case EventKind::StabilityReset:
      return formatted("vehicle reset to its pose at t=%.3f s", e.safe_time);
    case EventKind::BodyRemoved:
      return std::string("unstable ") + bodyRoleName(e.hit) + " body removed";
    case EventKind::GearChanged:
      return e.gear == Gear::Low ? "low" : "normal";
    case EventKind::HandbrakeChanged:
      return e.engaged ? "set" : "released";
    case EventKind::Impact:
      return std::string(vehiclePartName(e.part)) + " hit " + hitText(e, def) +
             formatted(" (%.0f N s)", e.impulse);
    case EventKind::Break:
      return std::string(materialName(e.material)) + " " + propName(def, e.prop) + " broke" +
             formatted(" (%.0f J)", e.energy);
    case EventKind::FragmentsExpired:
      return "fragments of " + propName(def, e.prop) + " removed";
    case EventKind::Attach:
      return e.hold == Hold::TowRope ? "tow rope tied to " + propName(def, e.prop)
                                     : propName(def, e.prop) + " picked up";
    case EventKind::Release:
      return e.hold == Hold::TowRope ? "tow rope released from " + propName(def, e.prop)
                                     : propName(def, e.prop) + " set down";
    case EventKind::RopeTaut:
      return "tow rope taut on " + propName(def, e.prop);
    case EventKind::ObjectiveDone:
    case EventKind::ObjectiveFailed:
      return objectiveText(def, e.objective);
    case EventKind::RunFinished:
      return runStateName(e.result);
    case EventKind::ActionRefused:
      return std::string(e.hold == Hold::TowRope ? "tow" : "carry") +
             (e.refusal == Refusal::NoRoomToSetDown ? ": no free ground to set the load down"
                                                    : ": nothing in reach");
    case EventKind::VehicleReset:
      return formatted("vehicle put back to its safe pose of t=%.3f s", e.safe_time);
    case EventKind::LinkLost:
      return formatted("radio link lost (signal margin %.1f dB)", e.margin_db);
    case EventKind::LinkRestored:
      return formatted("radio link back (signal margin %.1f dB)", e.margin_db);
    case EventKind::FailsafeStop:
      return "no command for the control timeout: the failsafe stopped the vehicle";
    case EventKind::LinkFaultStarted:
      return linkFaultText(e.fault, def);
  }
  return eventKindName(e.kind);
}

}  // namespace rcvsim
