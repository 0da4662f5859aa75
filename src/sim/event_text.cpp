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
std::string hitText(const ImpactData& e, const SimulationDef& def) {
  if (e.prop.valid()) return propName(def, e.prop);
  if (e.obstacle.valid()) {
    const size_t i = e.obstacle.index;
    const bool named = i < def.world.obstacles.size() && !def.world.obstacles[i].name.empty();
    return named ? "`" + def.world.obstacles[i].name + "`" : "obstacle " + std::to_string(i);
  }
  if (e.plant.valid()) return "a tree or rock";
  return bodyRoleName(e.hit);
}

template <typename... Values>
std::string formatted(const char* format, Values... values) {
  char text[128];
  std::snprintf(text, sizeof text, format, values...);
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

std::string vehicleFaultText(const VehicleFault& f) {
  const std::string lasting =
      f.duration_s > 0 ? formatted(" for %.0f s", f.duration_s) : std::string(" to the end");
  if (f.kind == VehicleFaultKind::TrackDrive)
    return std::string(f.side == 0 ? "left" : "right") + " track lost its drive" + lasting;
  return formatted("engine power cut to %.0f %%", 100 * f.fraction) + lasting;
}

std::string orderText(InstructorOrder order) {
  switch (order) {
    case InstructorOrder::Pause:
      return "run paused by the instructor";
    case InstructorOrder::Resume:
      return "run resumed by the instructor";
    case InstructorOrder::ResetVehicle:
      return "vehicle reset by the instructor";
    case InstructorOrder::Restart:
      return "attempt restarted by the instructor";
    case InstructorOrder::End:
      return "attempt ended by the instructor";
  }
  return "unknown order";
}

}  // namespace

std::string describeEvent(const Event& e, const SimulationDef& def) {
  return std::visit(
      Overloaded{
          [](const StabilityResetData& d) {
            return formatted("vehicle reset to its pose at t=%.3f s", d.safe_time);
          },
          [](const BodyRemovedData& d) {
            return std::string("unstable ") + bodyRoleName(d.role) + " body removed";
          },
          [](const GearChangedData& d) {
            return std::string(d.gear == Gear::Low ? "low" : "normal");
          },
          [](const HandbrakeChangedData& d) { return std::string(d.engaged ? "set" : "released"); },
          [&](const ImpactData& d) {
            return std::string(vehiclePartName(d.part)) + " hit " + hitText(d, def) +
                   formatted(" (%.0f N s)", d.impulse);
          },
          [&](const BreakData& d) {
            return std::string(materialName(d.material)) + " " + propName(def, d.prop) + " broke" +
                   formatted(" (%.0f J)", d.energy);
          },
          [&](const FragmentsExpiredData& d) {
            return "fragments of " + propName(def, d.prop) + " removed";
          },
          [&](const AttachData& d) {
            return d.hold == Hold::TowRope ? "tow rope tied to " + propName(def, d.prop)
                                           : propName(def, d.prop) + " picked up";
          },
          [&](const ReleaseData& d) {
            return d.hold == Hold::TowRope ? "tow rope released from " + propName(def, d.prop)
                                           : propName(def, d.prop) + " set down";
          },
          [&](const RopeTautData& d) { return "tow rope taut on " + propName(def, d.prop); },
          [&](const ObjectiveDoneData& d) { return objectiveText(def, d.objective); },
          [&](const ObjectiveFailedData& d) { return objectiveText(def, d.objective); },
          [](const RunFinishedData& d) { return std::string(runStateName(d.result)); },
          [](const ActionRefusedData& d) {
            return std::string(d.hold == Hold::TowRope ? "tow" : "carry") +
                   (d.refusal == Refusal::NoRoomToSetDown ? ": no free ground to set the load down"
                                                          : ": nothing in reach");
          },
          [](const VehicleResetData& d) {
            return formatted("vehicle put back to its safe pose of t=%.3f s", d.safe_time);
          },
          [](const LinkLostData& d) {
            return formatted("radio link lost (signal margin %.1f dB)", d.margin_db);
          },
          [](const LinkRestoredData& d) {
            return formatted("radio link back (signal margin %.1f dB)", d.margin_db);
          },
          [](const FailsafeStopData&) {
            return std::string(
                "no command for the control timeout: the failsafe stopped the vehicle");
          },
          [&](const LinkFaultStartedData& d) { return linkFaultText(d.fault, def); },
          [](const VehicleFaultStartedData& d) { return vehicleFaultText(d.fault); },
          [](const WeatherChangedData& d) {
            return d.weather.fog_density > 0
                       ? formatted("fog %.3f /m (%.0f m to see through), time of day %.1f h",
                                   d.weather.fog_density, 3.9 / d.weather.fog_density,
                                   d.weather.time_of_day_h)
                       : formatted("clear, time of day %.1f h", d.weather.time_of_day_h);
          },
          [](const InstructorOrderData& d) { return orderText(d.order); },
          [](const InstructorMessageData& d) { return "message to the trainee: " + d.text; },
          [](const InstructorNoteData& d) { return "note: " + d.text; },
      },
      e.data);
}

}  // namespace rcvsim
