// Internal to src/sim: the control side of the radio link and the signal it rides on. Commands
// cross with the link's latency and loss; silence past the control timeout stops the vehicle
// until the link is back and the operator has let go. The signal follows the distance to the
// station and what stands between.
#pragma once

#include <array>
#include <deque>
#include <vector>

#include "rcvsim/core/control_frame.h"
#include "rcvsim/core/event.h"
#include "rcvsim/core/heightfield.h"
#include "rcvsim/core/link.h"
#include "rcvsim/physics/physics_world.h"

namespace rcvsim {

/// Loss (dB) each wall or prop between the station and the vehicle takes from the signal.
constexpr double kWallLossDb = 12.0;
/// Loss (dB) of a terrain crest in the way, plus kTerrainLossPerMetre for each metre it rises
/// above the line of sight.
constexpr double kTerrainLossDb = 10.0;
/// See kTerrainLossDb (dB/m).
constexpr double kTerrainLossPerMetre = 3.0;
/// Loss (dB) of the thickest dust storm.
constexpr double kDustLossDb = 18.0;
/// Height of the vehicle's antenna above its chassis origin (m).
constexpr double kVehicleAntennaHeight = 1.6;

/// Loss (dB) by terrain, walls and props on the line from `station` to `antenna`.
double linkObstructionDb(const Vec3& station, const Vec3& antenna, const Heightfield& terrain,
                         const PhysicsWorld& physics);

/// The link's state through a run. Deterministic: every draw comes from the seed and the step.
class RadioLink {
 public:
  /// `settings.station` holds x, y and the mast height; `station_ground` is the ground under it.
  RadioLink(const LinkSettings& settings, std::vector<LinkFault> faults, uint64_t seed,
            double station_ground);

  /// True when the link is not a perfect one (commands are delayed and can be lost).
  bool active() const { return settings_.kind != LinkKind::Off; }
  /// Applies an instructor's command from step `now` on.
  void command(const LinkCommand& command, double now, std::vector<Event>& events);
  /// Updates the signal for an antenna at `antenna` with `obstruction_db` in between.
  void updateSignal(const Vec3& antenna, double obstruction_db, double now,
                    std::vector<Event>& events);
  /// The frame the vehicle gets this step for what the operator sent.
  ControlFrame transmit(const ControlFrame& sent, uint64_t step, double now,
                        std::vector<Event>& events);
  /// How the link stands now.
  LinkSnapshot snapshot() const;
  /// The station's antenna in the world.
  const Vec3& station() const { return station_; }

 private:
  struct Packet {
    double arrival = 0.0;
    uint64_t step = 0;
    ControlFrame frame;
    std::array<uint64_t, 32> press_steps{};  // per button: the step of the press it carries
  };
  void startFaults(double now, std::vector<Event>& events);

  LinkSettings settings_;
  std::vector<LinkFault> faults_;
  std::vector<bool> fault_started_;
  uint64_t seed_;
  Vec3 station_;
  Vec3 antenna_ = Vec3::Zero();  // where the vehicle's antenna was at the last update
  LinkSnapshot state_;
  std::deque<Packet> in_flight_;
  ControlFrame applied_;       // the newest command that arrived
  uint64_t applied_step_ = 0;  // the step it was sent in
  bool any_arrived_ = false;
  double last_arrival_ = 0.0;
  // a press is sent again with every packet until one carrying it arrives, and acted on once
  uint32_t unacknowledged_ = 0;
  std::array<uint64_t, 32> pressed_at_{};
  std::array<uint64_t, 32> delivered_press_{};
};

}  // namespace rcvsim
