// The control side of the radio link: latency, the failsafe, no lurch when the link returns,
// shadowing by walls, and replays that stay bit-identical with the link on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "rcvsim/core/hash.h"
#include "rcvsim/sim/recording.h"
#include "simulation_fixture.h"

namespace rcvsim {
namespace {

using test::buildSimulation;
using test::levelFieldScenario;
using test::throttleFrame;

// a digital link with the station 40 m behind the spawn and no randomness unless asked
std::string linkTable(const std::string& extra = "", int jitter_ms = 0, double loss = 0) {
  return "[link]\nkind = \"digital\"\nlatency_ms = 200\njitter_ms = " + std::to_string(jitter_ms) +
         "\nloss = " + std::to_string(loss) + "\nstation = [-40.0, 0.0, 3.0]\n" + extra;
}

std::unique_ptr<Simulation> linked(const std::string& link, const std::string& rest = "") {
  const std::optional<Scenario> scenario = levelFieldScenario(rest, link);
  return scenario ? buildSimulation(*scenario) : nullptr;
}

TEST(RadioLink, CommandsReachTheVehicleAfterTheLatency) {
  auto sim = linked(linkTable());
  ASSERT_TRUE(sim);
  int first_step_driven = -1;
  for (int i = 0; i < 120 && first_step_driven < 0; ++i) {
    sim->step(throttleFrame(1.0));
    if (sim->snapshot().vehicle.control.throttle > 0.5f) first_step_driven = i;
  }
  // 200 ms at 240 Hz: the frame sent in step 0 is applied in step 48
  EXPECT_EQ(first_step_driven, 48);
}

TEST(RadioLink, APerfectLinkChangesNothing) {
  auto plain = linked("");
  auto off = linked("[link]\nkind = \"off\"\n");
  ASSERT_TRUE(plain && off);
  for (int i = 0; i < 480; ++i) {
    plain->step(throttleFrame(1.0));
    off->step(throttleFrame(1.0));
  }
  EXPECT_EQ(plain->stateHash(), off->stateHash());
  EXPECT_TRUE(off->snapshot().link.connected);
}

// runs full throttle for `drive_s`, then `hold` until `until_s`; returns the chassis x then
struct Trace {
  double x_at_cut = 0, x_end = 0, speed_at_cut = 0, speed_end = 0;
  double stopped_at = -1;  // when the failsafe engaged
};

Trace driveThroughADropout(const std::string& link, double drive_s, double until_s) {
  auto sim = linked(link);
  Trace t;
  if (!sim) return t;
  while (sim->time() < until_s) {
    sim->step(throttleFrame(1.0));
    // a snapshot copies the whole world: every 1/48 s is close enough
    if (sim->stepCount() % 5 != 0) continue;
    const SimSnapshot snap = sim->snapshot();
    if (std::abs(sim->time() - drive_s) < 2.5 / 240) {
      t.x_at_cut = snap.vehicle.chassis.position.x();
      t.speed_at_cut = snap.vehicle.ground_speed;
    }
    if (t.stopped_at < 0 && snap.link.control_stopped) t.stopped_at = sim->time();
  }
  const SimSnapshot end = sim->snapshot();
  t.x_end = end.vehicle.chassis.position.x();
  t.speed_end = end.vehicle.ground_speed;
  return t;
}

TEST(RadioLink, ALostLinkStopsTheVehicleWithinTheTimeoutAndItsBrakingDistance) {
  // the braking distance from full speed, measured on a perfect link: release at 4 s
  auto free_run = linked("");
  ASSERT_TRUE(free_run);
  double x_release = 0, speed = 0;
  while (free_run->time() < 10.0) {
    const bool driving = free_run->time() < 4.0;
    free_run->step(throttleFrame(driving ? 1.0 : 0.0));
    if (driving && free_run->time() > 3.99) {
      x_release = free_run->snapshot().vehicle.chassis.position.x();
      speed = free_run->snapshot().vehicle.ground_speed;
    }
  }
  const double braking = free_run->snapshot().vehicle.chassis.position.x() - x_release;
  ASSERT_GT(speed, 0.5);

  // the link drops at 4 s for good; the throttle stays full
  const Trace t = driveThroughADropout(
      linkTable("control_timeout_s = 0.5\n") + "[[faults]]\nat_s = 4.0\nkind = \"dropout\"\n", 4.0,
      10.0);
  ASSERT_GT(t.stopped_at, 0) << "the failsafe never engaged";
  // commands already in flight arrive for the latency after the cut; silence counts from the last
  EXPECT_NEAR(t.stopped_at, 4.0 + 0.2 + 0.5, 0.06);
  const double allowed = t.speed_at_cut * (0.2 + 0.5) + braking + 0.05;
  EXPECT_LE(t.x_end - t.x_at_cut, allowed);
  EXPECT_LT(std::abs(t.speed_end), 0.02);
}

TEST(RadioLink, TheVehicleStaysStoppedWhenTheLinkReturnsUntilTheOperatorLetsGo) {
  auto sim = linked(linkTable() + "[[faults]]\nat_s = 3.0\nkind = \"dropout\"\nduration_s = 2.0\n");
  ASSERT_TRUE(sim);
  double max_speed_held = 0;
  bool stopped = false;
  while (sim->time() < 9.0) {
    // throttle held through the dropout and 2 s after it; let go at 7 s; throttle again at 7.5 s
    const double t = sim->time();
    sim->step(throttleFrame(t < 7.0 || t >= 7.5 ? 1.0 : 0.0));
    if (sim->stepCount() % 5 != 0) continue;
    const SimSnapshot snap = sim->snapshot();
    stopped |= snap.link.control_stopped;
    if (t > 5.5 && t < 7.0)
      max_speed_held = std::max(max_speed_held, std::abs(snap.vehicle.ground_speed));
  }
  EXPECT_TRUE(stopped);
  EXPECT_LT(max_speed_held, 0.05) << "the vehicle lurched off when the link came back";
  const SimSnapshot end = sim->snapshot();
  EXPECT_FALSE(end.link.control_stopped);
  EXPECT_GT(end.vehicle.ground_speed, 0.3) << "released and pressed again, it drives";
}

TEST(RadioLink, AWallBetweenTheVehicleAndTheStationWeakensTheSignal) {
  const std::string wall =
      "[[obstacles]]\nkind = \"block\"\nx = -20.0\ny = 0.0\nsize = [0.5, 12.0, 6.0]\n";
  auto open = linked(linkTable()), shadowed = linked(linkTable(), wall);
  ASSERT_TRUE(open && shadowed);
  for (int i = 0; i < 24; ++i) {
    open->step({});
    shadowed->step({});
  }
  const LinkSnapshot a = open->snapshot().link, b = shadowed->snapshot().link;
  EXPECT_NEAR(a.distance_m, b.distance_m, 1e-9);
  EXPECT_NEAR(a.obstruction_db, 0.0, 1e-9);
  EXPECT_GE(b.obstruction_db, 12.0 - 1e-9);
  EXPECT_LT(b.margin_db, a.margin_db - 11.9);
}

TEST(RadioLink, DistanceWeakensTheSignalTwentyDecibelsADecade) {
  auto near = linked(linkTable()), far = linked(
                                       "[link]\nkind = \"digital\"\nlatency_ms = 200\njitter_ms = "
                                       "0\nstation = [-400.0, 0.0, 3.0]\n");
  ASSERT_TRUE(near && far);
  near->step({});
  far->step({});
  const LinkSnapshot a = near->snapshot().link, b = far->snapshot().link;
  EXPECT_NEAR(a.margin_db - b.margin_db, 20.0 * std::log10(b.distance_m / a.distance_m), 1e-6);
  // out of range: no link at all
  auto beyond = linked("[link]\nkind = \"digital\"\nrange_m = 30\nstation = [-40.0, 0.0, 3.0]\n");
  ASSERT_TRUE(beyond);
  beyond->step({});
  EXPECT_FALSE(beyond->snapshot().link.connected);
}

// a run with loss, jitter and a live fault, recorded as the session records it
Recording recordLinkedRun(uint64_t seed) {
  const std::optional<Scenario> scenario =
      levelFieldScenario("", "seed = " + std::to_string(seed) + "\n" +
                                 linkTable("control_timeout_s = 0.6\n", 60, 0.3));
  Recording r;
  if (!scenario) return r;
  r.seed = scenario->sim.seed;
  auto sim = buildSimulation(*scenario);
  if (!sim) return r;
  for (int i = 0; i < 1200; ++i) {
    if (i == 500) {
      LinkFault dropout;
      dropout.kind = LinkFaultKind::Dropout;
      dropout.duration_s = 0.8;
      const InstructorCommand command = LinkCommand{std::nullopt, dropout};
      sim->command(command);
      r.commands.push_back(RecordedCommand{r.frame_count, command});
    }
    const ControlFrame frame = throttleFrame(i % 300 < 200 ? 1.0 : 0.0);
    r.append(frame);
    sim->step(frame);
  }
  r.final_hash = sim->stateHash();
  return r;
}

// the events of a run of `steps` steps of `control`, with `before_step` called before each
template <typename BeforeStep>
std::vector<Event> eventsOf(Simulation& sim, int steps, const ControlFrame& control,
                            BeforeStep before_step) {
  std::vector<Event> events;
  for (int i = 0; i < steps; ++i) {
    before_step(i);
    ControlFrame c = control;
    if (i == 0) c.buttons = 0;
    sim.step(c);
    events.insert(events.end(), sim.events().begin(), sim.events().end());
  }
  return events;
}

int countKind(const std::vector<Event>& events, EventKind kind,
              std::optional<EventSource> source = std::nullopt) {
  return int(std::count_if(events.begin(), events.end(), [&](const Event& e) {
    return e.kind() == kind && (!source || e.source == *source);
  }));
}

TEST(RadioLink, OneResetChoiceOverTheLinkResetsOnce) {
  auto sim = linked(linkTable());
  ASSERT_TRUE(sim);
  std::vector<Event> events = eventsOf(*sim, 720, throttleFrame(0.5), [](int) {});
  ControlFrame press = throttleFrame(0.5);
  press.buttons = kButtonResetVehicle;
  sim->step(press);
  events.insert(events.end(), sim->events().begin(), sim->events().end());
  // the press must not come back across the link after its latency (200 ms here) as another
  const std::vector<Event> after = eventsOf(*sim, 240, throttleFrame(0.5), [](int) {});
  events.insert(events.end(), after.begin(), after.end());
  EXPECT_EQ(countKind(events, EventKind::VehicleReset), 1);
  EXPECT_EQ(countKind(events, EventKind::VehicleReset, EventSource::Trainee), 1);
  EXPECT_EQ(sim->operatorResets(), 1);
}

TEST(RadioLink, TurningOnAHealthyLinkDuringARunLogsNothingOfTheTrainees) {
  auto sim = linked("");
  ASSERT_TRUE(sim);
  // the trainee drives in the low gear with the handbrake off; the instructor turns a healthy
  // digital link on at 3 s
  ControlFrame drive = throttleFrame(0.6);
  drive.gear = Gear::Low;
  LinkCommand on;
  on.settings = LinkSettings{};
  on.settings->kind = LinkKind::Digital;
  on.settings->latency_ms = 150;
  on.settings->jitter_ms = 0;
  const std::vector<Event> events = eventsOf(*sim, 240 * 8, drive, [&](int i) {
    if (i == 240 * 3) sim->command(on);
  });
  EXPECT_EQ(countKind(events, EventKind::FailsafeStop), 0);
  EXPECT_EQ(countKind(events, EventKind::HandbrakeChanged), 0);
  // the one gear change is the trainee's own, at the start
  EXPECT_EQ(countKind(events, EventKind::GearChanged), 1);
  EXPECT_LT(events.empty() ? 1.0 : events.front().time, 0.01);
  EXPECT_FALSE(sim->snapshot().link.control_stopped);
  EXPECT_GT(sim->snapshot().vehicle.ground_speed, 0.2) << "the vehicle stopped for the link";
}

TEST(RadioLink, TheFailsafesBrakeInAPlannedDropoutIsTheFailsafesNotTheTrainees) {
  auto sim = linked(linkTable() + "[[faults]]\nat_s = 2.0\nkind = \"dropout\"\nduration_s = 1.5\n");
  ASSERT_TRUE(sim);
  // full throttle, released after the dropout so the failsafe lets go
  std::vector<Event> events;
  while (sim->time() < 6.0) {
    sim->step(throttleFrame(sim->time() < 3.0 ? 1.0 : 0.0));
    events.insert(events.end(), sim->events().begin(), sim->events().end());
  }
  EXPECT_EQ(countKind(events, EventKind::FailsafeStop, EventSource::Failsafe), 1);
  EXPECT_EQ(countKind(events, EventKind::HandbrakeChanged, EventSource::Failsafe), 2)
      << "set when it stopped the vehicle, released when it let go";
  EXPECT_EQ(countKind(events, EventKind::HandbrakeChanged, EventSource::Trainee), 0);
  EXPECT_EQ(countKind(events, EventKind::LinkFaultStarted, EventSource::Scenario), 1);
  EXPECT_EQ(countKind(events, EventKind::LinkLost, EventSource::Scenario), 1);
  EXPECT_EQ(countKind(events, EventKind::LinkRestored, EventSource::Scenario), 1);
}

TEST(RadioLink, ManyFaultsCostWhatTheOnesInForceCost) {
  // the 1000 planned faults a scenario may have, a tenth of a second each, one after another,
  // and 24 000 given live: each update looks at the few in force. When every command and update
  // went through all the faults so far, a replay of 200 000 live faults took two minutes for a
  // 5 s run.
  std::string faults;
  for (int i = 0; i < 1000; ++i)
    faults += "[[faults]]\nat_s = " + std::to_string(0.5 + i * 0.004) +
              "\nkind = \"bandwidth\"\nbandwidth_kbps = 500\nduration_s = 0.1\n";
  auto sim = linked(linkTable() + faults);
  ASSERT_TRUE(sim);
  LinkCommand fault;
  fault.fault = LinkFault{};
  fault.fault->kind = LinkFaultKind::Bandwidth;
  fault.fault->bandwidth_bps = 800e3;
  fault.fault->duration_s = 0.05;
  std::vector<Event> events;
  double bandwidth_mid = 0;
  while (sim->time() < 5.0) {
    for (int i = 0; i < 20; ++i) sim->command(fault);
    sim->step(throttleFrame(0.5));
    events.insert(events.end(), sim->events().begin(), sim->events().end());
    if (std::abs(sim->time() - 2.5) < 0.5 / 240) bandwidth_mid = sim->snapshot().link.bandwidth_bps;
  }
  EXPECT_EQ(countKind(events, EventKind::LinkFaultStarted, EventSource::Scenario), 1000);
  EXPECT_EQ(countKind(events, EventKind::LinkFaultStarted, EventSource::Instructor), 20 * 1200);
  EXPECT_LE(bandwidth_mid, 500e3) << "the planned 500 kbit/s fault in force at 2.5 s";
  EXPECT_GT(sim->snapshot().link.bandwidth_bps, 700e3) << "only the live 800 kbit/s ones at 5 s";
}

TEST(RadioLink, ARecordedRunWithTheLinkOnReplaysBitForBit) {
  const Recording original = recordLinkedRun(7);
  ASSERT_EQ(original.commands.size(), 1u);
  Result<Recording> parsed = parseRecording(formatRecording(original), "linked.rec");
  ASSERT_TRUE(parsed.ok()) << parsed.describeErrors();
  ASSERT_EQ(parsed->commands.size(), 1u);
  EXPECT_EQ(parsed->commands[0].step, 500u);

  const std::optional<Scenario> scenario =
      levelFieldScenario("", "seed = 7\n" + linkTable("control_timeout_s = 0.6\n", 60, 0.3));
  ASSERT_TRUE(scenario);
  auto sim = buildSimulation(*scenario);
  ASSERT_TRUE(sim);
  EXPECT_EQ(test::replayThrough(*sim, parsed.value()), original.final_hash);
  // the loss draws come from the seed: another seed is another run
  EXPECT_NE(recordLinkedRun(8).final_hash, original.final_hash);
}

TEST(RadioLink, BadLinkLinesInARecordingAreErrorsNamingTheLine) {
  Recording r = recordLinkedRun(7);
  const std::string good = formatRecording(r);
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{"fault 500 1 ", "fault 500 9 "},
        {"fault 500 1 0.8", "fault 500 1 -3"},
        {"fault 500 ", "fault 99999 "}}) {
    std::string text = good;
    const size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    // the checksum is made again, so the line itself is what is refused
    const std::string body = text.substr(0, text.rfind("\nend ") + 1);
    StateHasher sum;
    sum.addBytes(body.data(), body.size());
    const std::string resealed =
        body + "end " + hashToHex(r.final_hash) + " " + hashToHex(sum.value()) + "\n";
    Result<Recording> re = parseRecording(resealed, "x.rec");
    ASSERT_FALSE(re.ok()) << to;
    EXPECT_EQ(re.errors().front().field, "fault");
    EXPECT_GT(re.errors().front().line, 0);
  }
}

}  // namespace
}  // namespace rcvsim
