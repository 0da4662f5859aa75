#include "rcvsim/core/link.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rcvsim {

const char* linkKindName(LinkKind kind) {
  switch (kind) {
    case LinkKind::Off:
      return "off";
    case LinkKind::Digital:
      return "digital";
    case LinkKind::Analogue:
      return "analogue";
  }
  return "off";
}

const char* linkFaultKindName(LinkFaultKind kind) {
  switch (kind) {
    case LinkFaultKind::CameraFail:
      return "camera_fail";
    case LinkFaultKind::Dropout:
      return "dropout";
    case LinkFaultKind::Bandwidth:
      return "bandwidth";
    case LinkFaultKind::DustStorm:
      return "dust_storm";
  }
  return "dropout";
}

std::string outsideBounds(const char* name, double value, Bounds b) {
  if (value >= b.lo && value <= b.hi) return "";
  char text[128];
  std::snprintf(text, sizeof text, "%s must lie in [%g, %g]", name, b.lo, b.hi);
  return text;
}

std::string linkSettingsProblem(const LinkSettings& s) {
  const LinkBounds& b = kLinkBounds;
  for (const std::string& problem :
       {outsideBounds("latency_ms", s.latency_ms, b.latency_ms),
        outsideBounds("jitter_ms", s.jitter_ms, b.jitter_ms),
        outsideBounds("frame_rate", s.frame_rate, b.frame_rate),
        outsideBounds("bandwidth_kbps", s.bandwidth_bps / 1000, b.bandwidth_kbps),
        outsideBounds("loss", s.loss, b.loss), outsideBounds("range_m", s.range_m, b.range_m),
        outsideBounds("control_timeout_s", s.control_timeout_s, b.control_timeout_s),
        outsideBounds("key_frame_interval_s", s.key_frame_interval_s, b.key_frame_interval_s),
        outsideBounds("no_signal_timeout_s", s.no_signal_timeout_s, b.no_signal_timeout_s)})
    if (!problem.empty()) return problem;
  if (!s.station.allFinite()) return "station must be finite";
  if (s.kind != LinkKind::Off && s.control_timeout_s <= (s.latency_ms + s.jitter_ms) / 1000)
    return "control_timeout_s must be longer than latency_ms + jitter_ms";
  return "";
}

std::string linkFaultProblem(const LinkFault& f) {
  const LinkBounds& b = kLinkBounds;
  for (const std::string& problem : {outsideBounds("at_s", f.time_s, b.fault_time_s),
                                     outsideBounds("duration_s", f.duration_s, b.fault_time_s),
                                     outsideBounds("level", f.level, b.fault_level)})
    if (!problem.empty()) return problem;
  if (f.kind == LinkFaultKind::Bandwidth)
    return outsideBounds("bandwidth_kbps", f.bandwidth_bps / 1000, b.fault_bandwidth_kbps);
  if (f.kind == LinkFaultKind::CameraFail && (f.camera < 0 || f.camera >= kMaxLinkCameras))
    return "camera must name one of the vehicle's cameras";
  return "";
}

double linkMarginDb(const LinkSettings& settings, double distance_m, double obstruction_db) {
  // within a metre the antennas are in each other's near field: no further gain
  const double d = std::max(distance_m, 1.0);
  return 20.0 * std::log10(settings.range_m / d) - obstruction_db;
}

double linkQuality(double margin_db) {
  return std::clamp(margin_db / 20.0, 0.0, 1.0);
}

double linkLoss(const LinkSettings& settings, double quality) {
  // the last 10 dB above the threshold lose packets fast, as a receiver's error rate climbs
  const double fading = std::pow(1.0 - std::clamp(quality, 0.0, 1.0), 3.0);
  return std::clamp(settings.loss + (1.0 - settings.loss) * fading, 0.0, 1.0);
}

}  // namespace rcvsim
