#include "radio_link.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "rcvsim/core/random.h"

namespace rcvsim {

namespace {

// below this the sticks count as let go: the failsafe releases only then, so no lurch
constexpr double kReleasedStick = 0.05;
// terrain samples along the line of sight
constexpr int kTerrainSamples = 48;
// walls and props counted along the line at most
constexpr int kMaxWalls = 6;

// one stream of draws per (seed, step, purpose), so a draw never depends on how many came before
SplitMix64 drawsFor(uint64_t seed, uint64_t step, uint64_t purpose) {
  SplitMix64 mix(seed ^ (step * 0x9E3779B97F4A7C15ull) ^ (purpose << 56));
  mix.next();
  return mix;
}

bool released(const ControlFrame& frame) {
  return std::abs(frame.throttle) < kReleasedStick && std::abs(frame.steering) < kReleasedStick;
}

}  // namespace

double linkObstructionDb(const Vec3& station, const Vec3& antenna, const Heightfield& terrain,
                         const PhysicsWorld& physics) {
  // the deepest terrain crest on the line of sight
  double crest = -1e9;
  for (int i = 1; i < kTerrainSamples; ++i) {
    const Vec3 p = station + (antenna - station) * (double(i) / kTerrainSamples);
    if (!terrain.contains(p.x(), p.y())) continue;
    crest = std::max(crest, terrain.heightAt(p.x(), p.y()) - p.z());
  }
  double loss = crest > 0 ? kTerrainLossDb + kTerrainLossPerMetre * crest : 0.0;
  // every wall, block and prop the line passes through (the terrain is counted above)
  const Vec3 direction = (antenna - station).normalized();
  Vec3 from = station;
  for (int walls = 0; walls < kMaxWalls; ++walls) {
    const RayHit hit = physics.rayCast(from, antenna, kGroupStatic | kGroupDynamic);
    if (!hit.hit) break;
    if (physics.role(hit.body) != BodyRole::Terrain) loss += kWallLossDb;
    from = hit.point + direction * 0.3;
    if ((antenna - from).dot(direction) <= 0) break;
  }
  return loss;
}

RadioLink::RadioLink(const LinkSettings& settings, std::vector<LinkFault> faults, uint64_t seed,
                     double station_ground)
    : settings_(settings),
      faults_(std::move(faults)),
      fault_started_(faults_.size(), false),
      seed_(seed),
      station_(settings.station.x(), settings.station.y(), station_ground + settings.station.z()) {
  state_.settings = settings_;
  state_.seed = seed_;
  state_.bandwidth_bps = settings_.bandwidth_bps;
  state_.loss = settings_.loss;
}

void RadioLink::command(const LinkCommand& command, double now, std::vector<Event>& events) {
  if (command.settings) {
    const Vec3 station = settings_.station;
    settings_ = *command.settings;
    settings_.station = station;
    state_.settings = settings_;
  }
  if (command.fault) {
    LinkFault fault = *command.fault;
    fault.time_s = now;
    faults_.push_back(fault);
    fault_started_.push_back(false);
  }
  startFaults(now, events);
}

void RadioLink::startFaults(double now, std::vector<Event>& events) {
  for (size_t i = 0; i < faults_.size(); ++i) {
    if (fault_started_[i] || now < faults_[i].time_s) continue;
    fault_started_[i] = true;
    Event e(EventKind::LinkFaultStarted, now, antenna_);
    e.fault = faults_[i];
    events.push_back(e);
  }
}

void RadioLink::updateSignal(const Vec3& antenna, double obstruction_db, double now,
                             std::vector<Event>& events) {
  startFaults(now, events);
  bool dropout = false;
  double bandwidth = settings_.bandwidth_bps;
  state_.failed_cameras = 0;
  state_.dust = 0.0;
  for (const LinkFault& f : faults_) {
    if (!f.activeAt(now)) continue;
    switch (f.kind) {
      case LinkFaultKind::CameraFail:
        if (f.camera >= 0 && f.camera < 32) state_.failed_cameras |= 1u << f.camera;
        break;
      case LinkFaultKind::Dropout:
        dropout = true;
        break;
      case LinkFaultKind::Bandwidth:
        bandwidth = std::min(bandwidth, f.bandwidth_bps);
        break;
      case LinkFaultKind::DustStorm:
        state_.dust = std::max(state_.dust, std::clamp(f.level, 0.0, 1.0));
        break;
    }
  }
  const bool was_connected = state_.connected;
  antenna_ = antenna;
  state_.distance_m = (antenna - station_).norm();
  state_.obstruction_db = obstruction_db + kDustLossDb * state_.dust;
  state_.margin_db = linkMarginDb(settings_, state_.distance_m, state_.obstruction_db);
  state_.connected = !dropout && state_.margin_db > 0;
  state_.quality = state_.connected ? linkQuality(state_.margin_db) : 0.0;
  state_.loss = state_.connected ? linkLoss(settings_, state_.quality) : 1.0;
  // a radio steps its modulation down as the margin falls: less capacity, still a picture
  const double capacity = std::clamp(state_.margin_db / 15.0, 0.05, 1.0);
  state_.bandwidth_bps = state_.connected ? bandwidth * capacity : 0.0;
  if (was_connected != state_.connected) {
    Event e(state_.connected ? EventKind::LinkRestored : EventKind::LinkLost, now, antenna);
    e.margin_db = state_.margin_db;
    events.push_back(e);
  }
}

ControlFrame RadioLink::transmit(const ControlFrame& sent, uint64_t step, double now,
                                 std::vector<Event>& events) {
  // send: this step's frame, with every press not yet through
  for (uint32_t bits = sent.buttons; bits; bits &= bits - 1) {
    const int bit = std::countr_zero(bits);
    pressed_at_[size_t(bit)] = step + 1;  // +1: 0 means never pressed
    unacknowledged_ |= 1u << bit;
  }
  SplitMix64 draws = drawsFor(seed_, step, 1);
  const double jitter = draws.uniform(0.0, settings_.jitter_ms);
  const bool lost = !state_.connected || draws.uniform() < state_.loss;
  if (!lost) {
    Packet packet{now + (settings_.latency_ms + jitter) / 1000.0, step, sent, pressed_at_};
    packet.frame.buttons = unacknowledged_;
    in_flight_.push_back(packet);
  }
  // receive: the newest command that has arrived; an older one arriving late is dropped
  uint32_t delivered = 0;
  while (!in_flight_.empty()) {
    const auto next =
        std::min_element(in_flight_.begin(), in_flight_.end(),
                         [](const Packet& a, const Packet& b) { return a.arrival < b.arrival; });
    if (next->arrival > now) break;
    if (!any_arrived_ || next->step > applied_step_) {
      applied_ = next->frame;
      applied_step_ = next->step;
      for (uint32_t bits = next->frame.buttons; bits; bits &= bits - 1) {
        const size_t bit = size_t(std::countr_zero(bits));
        if (next->press_steps[bit] <= delivered_press_[bit]) continue;
        delivered_press_[bit] = next->press_steps[bit];
        delivered |= 1u << bit;
        if (pressed_at_[bit] == delivered_press_[bit]) unacknowledged_ &= ~(1u << bit);
      }
    }
    any_arrived_ = true;
    last_arrival_ = now;
    in_flight_.erase(next);
  }
  state_.command_age_s = any_arrived_ ? now - last_arrival_ : now;
  // the failsafe: silence stops the vehicle; it drives again once the link is back and the
  // operator has let go, so it cannot lurch off on the command it had when the link went
  if (!state_.control_stopped && state_.command_age_s > settings_.control_timeout_s) {
    state_.control_stopped = true;
    events.push_back(Event(EventKind::FailsafeStop, now, antenna_));
  } else if (state_.control_stopped && state_.command_age_s <= settings_.control_timeout_s &&
             released(applied_)) {
    state_.control_stopped = false;
  }
  ControlFrame out = applied_;
  out.buttons = delivered;
  if (state_.control_stopped) {
    out.throttle = 0.0f;
    out.steering = 0.0f;
    out.handbrake = true;
    out.buttons = 0;
  }
  return out;
}

LinkSnapshot RadioLink::snapshot() const {
  return state_;
}

}  // namespace rcvsim
