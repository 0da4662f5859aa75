// The core's own pieces: checked programmer errors, the log hook, names of typed events, the
// heightfield grid and the one "did you mean".
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "rcvsim/core/assert.h"
#include "rcvsim/core/event.h"
#include "rcvsim/core/heightfield.h"
#include "rcvsim/core/log.h"
#include "rcvsim/core/result.h"
#include "rcvsim/core/shape.h"
#include "rcvsim/core/suggest.h"
#include "rcvsim/core/tilt.h"

namespace rcvsim {
namespace {

// the checks exist in debug and sanitizer builds (CI runs both); a release build has none
#ifdef RCVSIM_ENABLE_ASSERTS
std::string g_failed;  // the last failed check's message

// a test handler throws, so the checked code never goes on past the failed check
struct CheckFailed : std::runtime_error {
  using std::runtime_error::runtime_error;
};
void recordFailure(const char*, const char* message, const char*, int) {
  g_failed = message;
  throw CheckFailed(message);
}

class AssertCapture : public ::testing::Test {
 protected:
  void SetUp() override {
    g_failed.clear();
    previous_ = setAssertHandler(recordFailure);
  }
  void TearDown() override { setAssertHandler(previous_); }

 private:
  AssertHandler previous_ = nullptr;
};

TEST_F(AssertCapture, ReadingAFailedResultIsCaughtWhereChecksAreOn) {
  Result<int> failed(Error{"f.toml", 1, 2, "x", "bad"});
  (void)failed.ok();
  EXPECT_TRUE(g_failed.empty());
  EXPECT_THROW((void)failed.value(), CheckFailed);
  EXPECT_NE(g_failed.find("failed result"), std::string::npos) << g_failed;
  const Result<int> good(7);
  EXPECT_EQ(good.value(), 7);
}

TEST_F(AssertCapture, AnUnregisteredShapeIdIsCaught) {
  SceneModel model;
  model.shapes.push_back(ShapeInfo{});
  (void)model.shape(ShapeId{0});
  EXPECT_TRUE(g_failed.empty());
  EXPECT_THROW((void)model.shape(ShapeId{1}), CheckFailed);
  g_failed.clear();
  EXPECT_EQ(model.mesh(MeshId{}), nullptr);  // an invalid mesh id is "no model", not an error
  EXPECT_TRUE(g_failed.empty());
  model.meshes.push_back("crate.gltf");
  EXPECT_EQ(*model.mesh(MeshId{0}), "crate.gltf");
}

#endif  // RCVSIM_ENABLE_ASSERTS

std::string g_logged;
void recordLog(LogLevel level, const std::string& message) {
  g_logged = (level == LogLevel::Warning ? "warning: " : "info: ") + message;
}

TEST(Log, MessagesGoToTheInstalledHandlerOnly) {
  const LogHandler previous = setLogHandler(recordLog);
  logWarning("model not loaded");
  EXPECT_EQ(g_logged, "warning: model not loaded");
  log(LogLevel::Info, "hello");
  EXPECT_EQ(g_logged, "info: hello");
  setLogHandler(previous);
  g_logged.clear();
  logWarning("after");  // the previous handler (the default: nothing printed) is back
  EXPECT_TRUE(g_logged.empty());
}

TEST(Event, NamesForLogsAndReports) {
  EXPECT_STREQ(eventKindName(EventKind::RopeTaut), "rope_taut");
  EXPECT_STREQ(eventKindName(EventKind::RunFinished), "run_finished");
  EXPECT_STREQ(eventKindName(EventKind::ActionRefused), "action_refused");
  EXPECT_STREQ(eventKindName(EventKind::VehicleReset), "vehicle_reset");
  EXPECT_STREQ(eventKindName(static_cast<EventKind>(200)), "unknown");
  EXPECT_STREQ(materialName(Material::Concrete), "concrete");
  EXPECT_STREQ(vehiclePartName(VehiclePart::Spike), "spike");
  EXPECT_STREQ(bodyRoleName(BodyRole::Plant), "plant");
  EXPECT_STREQ(runStateName(RunState::TimeOut), "time-out");
}

TEST(Heightfield, BilinearBetweenSamplesAndClampedOutside) {
  Heightfield field;
  field.columns = 3;
  field.rows = 2;
  field.spacing = 2.0;
  field.heights = {0, 1, 2, 2, 3, 4};  // rises 0.5 per metre along x, 1 per metre along y
  EXPECT_DOUBLE_EQ(field.heightAt(0, -1), 1.0);
  EXPECT_DOUBLE_EQ(field.heightAt(1, 0), 2.5);  // 1 + 0.5 * 3 + 1 * 1
  EXPECT_DOUBLE_EQ(field.heightAt(50, 50), 4.0);
  EXPECT_TRUE(field.contains(-2, 1));
  EXPECT_FALSE(field.contains(-2.1, 0));
  EXPECT_EQ(field.range(), std::make_pair(0.0, 4.0));
}

Pose turned(double yaw_deg, double pitch_deg, double roll_deg) {
  constexpr double kRadians = M_PI / 180;
  Pose pose;
  // yaw about z, then pitch about y (nose down is positive about y), then roll about x
  pose.orientation = Quat(Eigen::AngleAxisd(yaw_deg * kRadians, Vec3::UnitZ()) *
                          Eigen::AngleAxisd(-pitch_deg * kRadians, Vec3::UnitY()) *
                          Eigen::AngleAxisd(roll_deg * kRadians, Vec3::UnitX()));
  return pose;
}

// The tilt is read from the whole rotation: a vehicle on its roof reads 180 degrees of roll and
// far past its tip-over angle, on its side 90 (asin of the left axis' height read the roof as
// level).
TEST(Tilt, UpsideDownReadsOneHundredAndEightyAndOnItsSideNinety) {
  const Tilt roof = tiltOf(turned(30, 0, 180), 60, 60);
  EXPECT_NEAR(std::abs(roof.roll_deg), 180, 1e-6);
  EXPECT_NEAR(roof.pitch_deg, 0, 1e-6);
  EXPECT_NEAR(roof.risk, 3.0, 1e-6);
  EXPECT_GE(roof.risk, kTiltDanger) << "the HUD's tilt gauge shows danger, not green";
  // flipped end over end is as upside down as rolled over
  const Tilt flipped = tiltOf(turned(0, 180, 0), 60, 60);
  EXPECT_NEAR(std::abs(flipped.roll_deg), 180, 1e-6);
  EXPECT_NEAR(flipped.pitch_deg, 0, 1e-6);
  const Tilt side = tiltOf(turned(-45, 0, 90), 60, 60);
  EXPECT_NEAR(side.roll_deg, 90, 1e-6);  // right side down is +
  EXPECT_NEAR(tiltOf(turned(0, 0, -90), 60, 60).roll_deg, -90, 1e-6);
  // past 90 degrees of roll the reading goes on rising rather than falling back
  EXPECT_NEAR(tiltOf(turned(10, 0, 120), 60, 60).roll_deg, 120, 1e-6);
  EXPECT_NEAR(tiltOf(turned(10, 0, 120), 60, 60).risk, 2.0, 1e-6);
  // an ordinary lean reads as before
  const Tilt lean = tiltOf(turned(70, 20, -10), 45, 40);
  EXPECT_NEAR(lean.pitch_deg, 20, 1e-6);
  EXPECT_NEAR(lean.roll_deg, -10, 1e-6);
  EXPECT_NEAR(lean.risk, 0.5, 1e-6);
}

TEST(Suggest, OneDidYouMeanForEveryLoader) {
  EXPECT_EQ(closestMatch("barel", {"barrel", "crate", "wall"}), "barrel");
  EXPECT_EQ(closestMatch("Escpae", {"Escape", "Space"}), "Escape");  // swapped letters, any case
  EXPECT_EQ(closestMatch("zzzzzz", {"barrel", "crate"}), "");
  EXPECT_EQ(didYouMean("tow2", {"tow", "carry"}), " (did you mean `tow`?)");
  EXPECT_EQ(didYouMean("xyz", {"tow", "carry"}), "");
}

}  // namespace
}  // namespace rcvsim
