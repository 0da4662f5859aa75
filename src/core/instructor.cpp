#include "rcvsim/core/instructor.h"

#include <array>

#include "rcvsim/core/event.h"

namespace rcvsim {

namespace {

// the length of the UTF-8 sequence `lead` starts, 0 when it starts none
int sequenceLength(unsigned char lead) {
  if (lead < 0x80) return 1;
  if (lead >= 0xc2 && lead <= 0xdf) return 2;
  if (lead >= 0xe0 && lead <= 0xef) return 3;
  if (lead >= 0xf0 && lead <= 0xf4) return 4;
  return 0;
}

std::string linkCommandProblem(const LinkCommand& c) {
  if (!c.settings && !c.fault) return "a link command changes the settings or starts a fault";
  if (c.settings)
    if (std::string problem = linkSettingsProblem(*c.settings); !problem.empty()) return problem;
  if (c.fault) return linkFaultProblem(*c.fault);
  return "";
}

std::string vehicleFaultProblem(const VehicleFault& f) {
  if (std::string problem = outsideBounds("duration_s", f.duration_s, kLinkBounds.fault_time_s);
      !problem.empty())
    return problem;
  if (f.kind == VehicleFaultKind::TrackDrive && f.side != 0 && f.side != 1)
    return "side must be left or right";
  if (f.kind == VehicleFaultKind::Power) return outsideBounds("fraction", f.fraction, {0, 1});
  return "";
}

std::string weatherProblem(const WeatherChange& w) {
  if (std::string problem = outsideBounds("fog_density", w.fog_density, kFogDensityBounds);
      !problem.empty())
    return problem;
  return outsideBounds("time_of_day_h", w.time_of_day_h, kTimeOfDayBounds);
}

}  // namespace

std::string instructorTextProblem(std::string_view text) {
  if (text.empty()) return "text is empty";
  if (text.size() > kMaxInstructorTextBytes)
    return "text has " + std::to_string(text.size()) + " bytes; at most " +
           std::to_string(kMaxInstructorTextBytes);
  for (size_t i = 0; i < text.size();) {
    const auto lead = static_cast<unsigned char>(text[i]);
    const int length = sequenceLength(lead);
    if (length == 0 || i + size_t(length) > text.size()) return "text is not UTF-8";
    for (int k = 1; k < length; ++k)
      if ((static_cast<unsigned char>(text[i + size_t(k)]) & 0xc0) != 0x80)
        return "text is not UTF-8";
    // a line break or a control character would break the banner and the recording's lines
    if (lead < 0x20 || lead == 0x7f) return "text has a control character (one paragraph only)";
    i += size_t(length);
  }
  return "";
}

std::string instructorCommandProblem(const InstructorCommand& command) {
  return std::visit(Overloaded{
                        [](const LinkCommand& c) { return linkCommandProblem(c); },
                        [](const VehicleFault& f) { return vehicleFaultProblem(f); },
                        [](const WeatherChange& w) { return weatherProblem(w); },
                        [](InstructorOrder order) {
                          return int(order) < kInstructorOrderCount ? std::string()
                                                                    : std::string("unknown order");
                        },
                        [](const InstructorText& t) { return instructorTextProblem(t.text); },
                    },
                    command);
}

const char* vehicleFaultKindName(VehicleFaultKind kind) {
  return kind == VehicleFaultKind::TrackDrive ? "track_drive" : "power";
}

const char* instructorOrderName(InstructorOrder order) {
  static constexpr std::array<const char*, kInstructorOrderCount> kNames = {
      "pause", "resume", "reset_vehicle", "restart", "end"};
  const auto index = size_t(order);
  return index < kNames.size() ? kNames[index] : "unknown";
}

}  // namespace rcvsim
