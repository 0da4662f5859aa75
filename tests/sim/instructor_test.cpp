// The instructor's commands in the simulation: each makes its event with the instructor as
// source; a track that lost its drive turns the vehicle, a power cut slows it; an instructor's
// reset is not the trainee's; every kind of command survives the recording's text and replays
// to the same state hash; bad command lines are refused naming their field.
#include <gtest/gtest.h>

#include <cmath>

#include "rcvsim/core/hash.h"
#include "rcvsim/sim/recording.h"
#include "rcvsim/vehicle/tracked_vehicle.h"
#include "simulation_fixture.h"

namespace rcvsim {
namespace {

using test::buildSimulation;
using test::levelFieldScenario;
using test::throttleFrame;

// drives straight at full throttle for `seconds`, giving `commands` at `at_step`
std::unique_ptr<Simulation> drive(double seconds, const std::vector<InstructorCommand>& commands,
                                  uint64_t at_step = 0, Recording* recording = nullptr) {
  std::optional<Scenario> scenario = levelFieldScenario("");
  if (!scenario) return nullptr;
  auto sim = buildSimulation(*scenario);
  if (!sim) return nullptr;
  if (recording) {
    recording->seed = scenario->sim.seed;
    recording->step_hz = scenario->sim.step_hz;
    recording->scenario_name = "level_field.toml";
  }
  const auto steps = uint64_t(seconds * scenario->sim.step_hz);
  for (uint64_t i = 0; i < steps; ++i) {
    if (i == at_step)
      for (const InstructorCommand& c : commands) {
        sim->command(c);
        if (recording) recording->commands.push_back(RecordedCommand{recording->frame_count, c});
      }
    const ControlFrame frame = throttleFrame(1.0);
    if (recording) recording->append(frame);
    sim->step(frame);
  }
  if (recording) recording->final_hash = sim->stateHash();
  return sim;
}

double headingDeg(const Simulation& sim) {
  const Vec3 forward = sim.vehicle().chassisPose().orientation * Vec3::UnitX();
  return std::atan2(forward.y(), forward.x()) * 180.0 / M_PI;
}

TEST(InstructorCommands, ATrackWithoutDriveTurnsTheVehicleTowardsItsSide) {
  auto straight = drive(3.0, {});
  auto dead_left = drive(3.0, {VehicleFault{VehicleFaultKind::TrackDrive, 0, 1.0, 0.0}});
  auto dead_right = drive(3.0, {VehicleFault{VehicleFaultKind::TrackDrive, 1, 1.0, 0.0}});
  ASSERT_TRUE(straight && dead_left && dead_right);
  // while it gathers speed the other track pushes alone: the vehicle swings towards the dead one
  // (once at speed a track pushes only against rolling resistance, too little to skid it round)
  EXPECT_GT(headingDeg(*dead_left) - headingDeg(*straight), 1.5);
  EXPECT_LT(headingDeg(*dead_right) - headingDeg(*straight), -1.5);
  EXPECT_LT(dead_left->distanceTravelled(), straight->distanceTravelled());
}

TEST(InstructorCommands, APowerCutSlowsTheVehicleAndEndsWithItsDuration) {
  const VehicleFault weak{VehicleFaultKind::Power, 0, 0.05, 1.0};
  auto full = drive(1.0, {});
  auto cut = drive(1.0, {weak});
  ASSERT_TRUE(full && cut);
  EXPECT_LT(cut->distanceTravelled(), 0.5 * full->distanceTravelled());
  // after its second the fault is over: the vehicle gathers speed again
  auto later = drive(3.0, {weak});
  ASSERT_TRUE(later);
  EXPECT_GT(later->vehicle().forwardSpeed(), 0.8 * full->vehicle().forwardSpeed());
}

TEST(InstructorCommands, EachCommandMakesItsEventOfTheInstructor) {
  std::optional<Scenario> scenario = levelFieldScenario("");
  ASSERT_TRUE(scenario);
  auto sim = buildSimulation(*scenario);
  ASSERT_TRUE(sim);
  for (int i = 0; i < 240; ++i) sim->step(throttleFrame(1.0));  // a safe pose to go back to
  const std::vector<std::pair<InstructorCommand, EventKind>> cases = {
      {VehicleFault{VehicleFaultKind::Power, 0, 0.5, 2.0}, EventKind::VehicleFaultStarted},
      {WeatherChange{0.02, 18.0}, EventKind::WeatherChanged},
      {InstructorOrder::Pause, EventKind::InstructorOrderGiven},
      {InstructorOrder::ResetVehicle, EventKind::VehicleReset},
      {InstructorText{false, "Slow down"}, EventKind::InstructorMessage},
      {InstructorText{true, "Good line"}, EventKind::InstructorNote},
  };
  for (const auto& [command, kind] : cases) {
    sim->command(command);
    sim->step(throttleFrame(1.0));
    ASSERT_FALSE(sim->events().empty()) << eventKindName(kind);
    EXPECT_EQ(sim->events().front().kind(), kind);
    EXPECT_EQ(sim->events().front().source, EventSource::Instructor) << eventKindName(kind);
  }
  EXPECT_EQ(sim->operatorResets(), 0) << "the instructor's reset is not the trainee's";
  const std::string said = describeEvent(sim->events().front(), sim->def());
  EXPECT_NE(said.find("Good line"), std::string::npos) << said;
}

TEST(InstructorCommands, EveryKindSurvivesTheRecordingAndReplaysToTheSameHash) {
  LinkFault dropout;
  dropout.kind = LinkFaultKind::Dropout;
  dropout.duration_s = 1.0;
  const std::vector<InstructorCommand> commands = {
      LinkCommand{std::nullopt, dropout},
      VehicleFault{VehicleFaultKind::TrackDrive, 1, 1.0, 0.5},
      VehicleFault{VehicleFaultKind::Power, 0, 0.3, 0.0},
      WeatherChange{0.05, 7.5},
      InstructorOrder::ResetVehicle,
      InstructorOrder::End,
      InstructorText{false, "Stop at the gate, then back up: «ça va»"},
      InstructorText{true, "Note two"},
  };
  Recording recording;
  auto live = drive(2.0, commands, 300, &recording);
  ASSERT_TRUE(live);
  Result<Recording> parsed = parseRecording(formatRecording(recording), "commands.rec");
  ASSERT_TRUE(parsed.ok()) << parsed.describeErrors();
  ASSERT_EQ(parsed->commands.size(), commands.size());
  for (size_t i = 0; i < commands.size(); ++i) {
    EXPECT_EQ(parsed->commands[i].step, 300u);
    EXPECT_EQ(parsed->commands[i].command.index(), commands[i].index()) << i;
  }
  const auto* words = std::get_if<InstructorText>(&parsed->commands[6].command);
  ASSERT_TRUE(words);
  EXPECT_EQ(words->text, "Stop at the gate, then back up: «ça va»");

  std::optional<Scenario> scenario = levelFieldScenario("");
  ASSERT_TRUE(scenario);
  auto sim = buildSimulation(*scenario);
  ASSERT_TRUE(sim);
  EXPECT_EQ(test::replayThrough(*sim, parsed.value()), recording.final_hash);
}

TEST(InstructorCommands, BadCommandLinesAreRefusedNamingTheirField) {
  Recording recording;
  auto live = drive(0.5, {}, 0, &recording);
  ASSERT_TRUE(live);
  const std::string text = formatRecording(recording);
  const struct {
    std::string line;
    std::string field;
    std::string says;
  } cases[] = {
      {"vfault 0 7 0 0.5 0\n", "vfault", "unknown kind"},
      {"vfault 0 1 0 1.5 0\n", "vfault", "fraction must lie in [0, 1]"},
      {"vfault 0 0 2 1 0\n", "vfault", "side must be left or right"},
      {"weather 0 0.9 12\n", "weather", "fog_density must lie in [0, 0.5]"},
      {"order 0 9\n", "order", "an order (0 to 4)"},
      {"message 0 600\n", "message", "at most 500 bytes"},
      {"note 0 5\nab\ncd\n", "note", "control character"},
      {"message 0 40\nshort\n", "message", "cut short"},
  };
  for (const auto& c : cases) {
    // the line goes before the end line, and the checksum is made again over it
    std::string body = text.substr(0, text.rfind("\nend ") + 1) + c.line;
    StateHasher hasher;
    hasher.addBytes(body.data(), body.size());
    body += "end " + hashToHex(recording.final_hash) + " " + hashToHex(hasher.value()) + "\n";
    Result<Recording> parsed = parseRecording(body, "bad.rec");
    ASSERT_FALSE(parsed.ok()) << c.line;
    EXPECT_EQ(parsed.errors()[0].field, c.field) << c.line;
    EXPECT_NE(parsed.errors()[0].message.find(c.says), std::string::npos)
        << c.line << parsed.describeErrors();
    EXPECT_GT(parsed.errors()[0].line, 0) << c.line;
  }
}

}  // namespace
}  // namespace rcvsim
