// The radio link between the operator's station and the vehicle, as values: how it is set up,
// the faults an instructor plans or triggers, and how it stands in one step. The simulation
// runs the control side and the signal; the renderer runs the video side from the snapshot.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "rcvsim/core/math.h"

namespace rcvsim {

/// What carries the camera feeds.
enum class LinkKind : uint8_t {
  Off,       ///< a perfect link: feeds and commands arrive at once, as before
  Digital,   ///< motion JPEG over a shared, lossy, delayed channel
  Analogue,  ///< an analogue video transmitter: no delay, noise and snow as the signal fades
};

/// How the link is set up; a scenario's `[link]` table.
struct LinkSettings {
  LinkKind kind = LinkKind::Off;      ///< what carries the feeds
  double latency_ms = 120.0;          ///< one-way delay of video and commands (ms)
  double jitter_ms = 20.0;            ///< added delay, uniform in [0, jitter] per frame (ms)
  double frame_rate = 25.0;           ///< most frames a feed sends per second
  double bandwidth_bps = 4.0e6;       ///< video capacity shared by every feed (bit/s)
  double loss = 0.0;                  ///< packet loss with a full signal (0..1)
  Vec3 station = Vec3::Zero();        ///< the control station's antenna (world, m)
  double range_m = 2000.0;            ///< clear-sight distance at which the signal is lost (m)
  double control_timeout_s = 0.5;     ///< commands silent this long stop the vehicle (s)
  bool single_feed = false;           ///< the budget carries the active camera only
  double key_frame_interval_s = 1.0;  ///< a feed switched on shows from its next key frame (s)
  double no_signal_timeout_s = 1.0;   ///< a frozen feed shows NO SIGNAL after this (s)
};

/// What a fault does.
enum class LinkFaultKind : uint8_t {
  CameraFail,  ///< one camera sends nothing
  Dropout,     ///< the whole link is lost
  Bandwidth,   ///< the video capacity falls to `bandwidth_bps`
  DustStorm,   ///< dust scatters the signal (`level` 0..1) and hides the view
};

/// Most cameras a vehicle may carry: the link marks each failed camera by a bit of a 32-bit
/// mask (LinkSnapshot::failed_cameras).
inline constexpr int kMaxLinkCameras = 32;

/// A fault on the link, planned in the scenario (`[[faults]]`) or triggered live.
struct LinkFault {
  double time_s = 0.0;                          ///< when it starts (s)
  LinkFaultKind kind = LinkFaultKind::Dropout;  ///< what it does
  double duration_s = 0.0;                      ///< how long it lasts (s); 0: to the end of the run
  int camera = -1;                              ///< camera_fail: the camera mount's index
  double bandwidth_bps = 0.0;                   ///< bandwidth: the capacity while it lasts (bit/s)
  double level = 1.0;                           ///< dust_storm: how thick (0..1)
  /// True while the fault acts at time `t`.
  bool activeAt(double t) const {
    return t >= time_s && (duration_s <= 0 || t < time_s + duration_s);
  }
};

/// What an instructor does to the link during a run; recorded, so a replay does it too.
struct LinkCommand {
  std::optional<LinkSettings> settings;  ///< new settings (the station stays where it is)
  std::optional<LinkFault> fault;        ///< a fault starting now (its time is ignored)
};

/// How the link stands after a step; views degrade their feeds from it.
struct LinkSnapshot {
  LinkSettings settings;         ///< the settings in force (an instructor may change them)
  double distance_m = 0.0;       ///< from the station to the vehicle's antenna (m)
  double obstruction_db = 0.0;   ///< loss by terrain, walls and dust in between (dB)
  double margin_db = 99.0;       ///< signal above the receiver's threshold (dB); < 0: lost
  double quality = 1.0;          ///< 0..1: 1 at 20 dB of margin or more, 0 at the threshold
  double loss = 0.0;             ///< packet loss now (0..1)
  double bandwidth_bps = 0.0;    ///< video capacity now (bit/s)
  bool connected = true;         ///< packets get through at all
  bool control_stopped = false;  ///< the failsafe holds the vehicle
  double command_age_s = 0.0;    ///< since the last command arrived (s)
  uint32_t failed_cameras = 0;   ///< bit per camera mount that sends nothing
  double dust = 0.0;             ///< dust storm thickness (0..1)
  uint64_t seed = 1;             ///< the run's seed: every artefact is drawn from it
};

/// Name of a link kind as scenario files write it ("digital").
const char* linkKindName(LinkKind kind);
/// Name of a fault kind as scenario files write it ("camera_fail").
const char* linkFaultKindName(LinkFaultKind kind);

/// A closed range a setting must lie in.
struct Bounds {
  double lo = 0.0;  ///< least allowed
  double hi = 0.0;  ///< most allowed
};

/// The range of each link setting, by its scenario key: the scenario reader and
/// linkSettingsProblem apply these same bounds.
struct LinkBounds {
  Bounds latency_ms{0, 5000};              ///< one-way delay (ms)
  Bounds jitter_ms{0, 2000};               ///< delay spread (ms)
  Bounds frame_rate{1, 60};                ///< video frames a second
  Bounds bandwidth_kbps{16, 100000};       ///< video capacity (kbit/s)
  Bounds loss{0, 0.9};                     ///< packet loss at full signal
  Bounds range_m{10, 50000};               ///< range in clear sight (m)
  Bounds control_timeout_s{0.05, 10};      ///< failsafe after silence (s)
  Bounds key_frame_interval_s{0.1, 10};    ///< between key frames (s)
  Bounds no_signal_timeout_s{0.1, 10};     ///< "no signal" after silence (s)
  Bounds fault_time_s{0, 86400};           ///< a fault's start and duration (s)
  Bounds fault_bandwidth_kbps{1, 100000};  ///< a bandwidth fault's capacity (kbit/s)
  Bounds fault_level{0, 1};                ///< a dust storm's thickness
};
/// The bounds in force.
inline constexpr LinkBounds kLinkBounds{};

/// "name must lie in [lo, hi]" when `value` lies outside `bounds` (NaN included); else empty.
std::string outsideBounds(const char* name, double value, Bounds bounds);

/// The first problem with these settings ("latency_ms must lie in [0, 5000]"); empty: none.
/// The ranges are kLinkBounds, the scenario file's.
std::string linkSettingsProblem(const LinkSettings& settings);
/// The first problem with a fault (a negative duration, a level out of 0..1); empty: none.
std::string linkFaultProblem(const LinkFault& fault);

/// Signal margin (dB) at `distance_m` from the station with `obstruction_db` in between: free
/// space loss falls 20 dB per decade, and the margin is 0 at `range_m` in clear sight.
double linkMarginDb(const LinkSettings& settings, double distance_m, double obstruction_db);
/// 0..1 quality of a margin: 0 at or below the threshold, 1 from 20 dB on.
double linkQuality(double margin_db);
/// Packet loss at this quality: the scenario's loss at full signal, rising to all as it fades.
double linkLoss(const LinkSettings& settings, double quality);

}  // namespace rcvsim
