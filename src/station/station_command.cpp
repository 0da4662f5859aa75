// A station client's command, read strictly: every field checked, an unknown one refused, and
// the error naming the field, so an instructor's script learns what it got wrong.
#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "rcvsim/core/quote.h"
#include "rcvsim/station/station_server.h"

namespace rcvsim {

namespace {

using Json = nlohmann::json;

Error fieldError(const std::string& field, const std::string& message) {
  return Error{"command", 0, 0, field, message};
}

// reads the fields of one command object, remembering which were read
class Fields {
 public:
  explicit Fields(const Json& object) : object_(object) {}

  Result<double> number(const std::string& key, std::optional<double> fallback = std::nullopt) {
    read_.insert(key);
    const auto it = object_.find(key);
    if (it == object_.end()) {
      if (fallback) return *fallback;
      return fieldError(key, "is missing");
    }
    if (!it->is_number()) return fieldError(key, "must be a number");
    return it->get<double>();
  }
  Result<std::string> text(const std::string& key) {
    read_.insert(key);
    const auto it = object_.find(key);
    if (it == object_.end()) return fieldError(key, "is missing");
    if (!it->is_string()) return fieldError(key, "must be a string");
    return it->get<std::string>();
  }
  // an unread field is a mistake: a typo would otherwise be ignored
  Status rest() const {
    for (const auto& [key, value] : object_.items())
      if (!read_.contains(key))
        return fieldError(key, "is not a field of the command " + quote(command()));
    return Ok{};
  }
  std::string command() const { return object_.value("command", std::string()); }

 private:
  const Json& object_;
  std::set<std::string> read_ = {"command"};
};

Result<InstructorCommand> linkFault(Fields& f, const std::vector<std::string>& cameras) {
  static const std::map<std::string, LinkFaultKind> kKinds = {
      {"dropout", LinkFaultKind::Dropout},
      {"camera_fail", LinkFaultKind::CameraFail},
      {"bandwidth", LinkFaultKind::Bandwidth},
      {"dust_storm", LinkFaultKind::DustStorm}};
  Result<std::string> kind = f.text("kind");
  if (!kind) return kind.errors();
  const auto it = kKinds.find(kind.value());
  if (it == kKinds.end())
    return fieldError(
        "kind",
        quote(kind.value()) + " is no fault kind (dropout, camera_fail, bandwidth, dust_storm)");
  LinkFault fault;
  fault.kind = it->second;
  Result<double> duration = f.number("duration_s", 5.0);
  if (!duration) return duration.errors();
  fault.duration_s = duration.value();
  if (fault.kind == LinkFaultKind::CameraFail) {
    Result<std::string> camera = f.text("camera");
    if (!camera) return camera.errors();
    const auto found = std::find(cameras.begin(), cameras.end(), camera.value());
    if (found == cameras.end())
      return fieldError("camera", quote(camera.value()) + " is not one of the vehicle's cameras");
    fault.camera = int(found - cameras.begin());
  }
  if (fault.kind == LinkFaultKind::Bandwidth) {
    Result<double> kbps = f.number("bandwidth_kbps");
    if (!kbps) return kbps.errors();
    fault.bandwidth_bps = kbps.value() * 1000;
  }
  if (fault.kind == LinkFaultKind::DustStorm) {
    Result<double> level = f.number("level", 0.7);
    if (!level) return level.errors();
    fault.level = level.value();
  }
  return InstructorCommand(LinkCommand{std::nullopt, fault});
}

Result<InstructorCommand> vehicleFault(Fields& f) {
  Result<std::string> kind = f.text("kind");
  if (!kind) return kind.errors();
  VehicleFault fault;
  if (kind.value() == "track_drive") {
    fault.kind = VehicleFaultKind::TrackDrive;
    Result<std::string> side = f.text("side");
    if (!side) return side.errors();
    if (side.value() != "left" && side.value() != "right")
      return fieldError("side", "must be \"left\" or \"right\"");
    fault.side = side.value() == "left" ? 0 : 1;
  } else if (kind.value() == "power") {
    fault.kind = VehicleFaultKind::Power;
    Result<double> fraction = f.number("fraction");
    if (!fraction) return fraction.errors();
    fault.fraction = fraction.value();
  } else {
    return fieldError("kind", quote(kind.value()) + " is no vehicle fault (track_drive, power)");
  }
  Result<double> duration = f.number("duration_s", 0.0);
  if (!duration) return duration.errors();
  fault.duration_s = duration.value();
  return InstructorCommand(fault);
}

Result<InstructorCommand> weather(Fields& f) {
  Result<double> fog = f.number("fog_density");
  if (!fog) return fog.errors();
  Result<double> hour = f.number("time_of_day_h");
  if (!hour) return hour.errors();
  return InstructorCommand(WeatherChange{fog.value(), hour.value()});
}

Result<InstructorCommand> words(Fields& f, bool note) {
  Result<std::string> text = f.text("text");
  if (!text) return text.errors();
  return InstructorCommand(InstructorText{note, text.value()});
}

// the field a problem of instructorCommandProblem names: its first word
std::string problemField(const std::string& problem) {
  return problem.substr(0, problem.find(' '));
}

}  // namespace

Result<InstructorCommand> parseStationCommand(const std::string& text,
                                              const std::vector<std::string>& cameras) {
  const Json json = Json::parse(text, nullptr, false);
  if (json.is_discarded()) return fieldError("", "the body is not JSON");
  if (!json.is_object()) return fieldError("", "the body must be a JSON object");
  const auto name = json.find("command");
  if (name == json.end()) return fieldError("command", "is missing");
  if (!name->is_string()) return fieldError("command", "must be a string");
  static const std::map<std::string, InstructorOrder> kOrders = {
      {"pause", InstructorOrder::Pause},
      {"resume", InstructorOrder::Resume},
      {"reset", InstructorOrder::ResetVehicle},
      {"restart", InstructorOrder::Restart},
      {"end", InstructorOrder::End}};
  Fields f(json);
  const std::string command = name->get<std::string>();
  Result<InstructorCommand> made = fieldError("", "");
  if (const auto order = kOrders.find(command); order != kOrders.end())
    made = InstructorCommand(order->second);
  else if (command == "fault")
    made = linkFault(f, cameras);
  else if (command == "vehicle_fault")
    made = vehicleFault(f);
  else if (command == "weather")
    made = weather(f);
  else if (command == "message" || command == "note")
    made = words(f, command == "note");
  else
    return fieldError("command", quote(command) +
                                     " is no command (pause, resume, reset, restart, end, fault, "
                                     "vehicle_fault, weather, message, note)");
  if (!made) return made;
  if (Status rest = f.rest(); !rest) return rest.errors();
  if (const std::string problem = instructorCommandProblem(made.value()); !problem.empty())
    return fieldError(problemField(problem), problem);
  return made;
}

}  // namespace rcvsim
