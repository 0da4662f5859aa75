// The editor's model without a window: every edit is written into the text, read back by the
// loader, and undone, redone and saved as an instructor expects.
#include "rcvsim/editor/editor_model.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "rcvsim/core/files.h"
#include "rcvsim/editor/toml_text.h"

namespace rcvsim {
namespace {

namespace fs = std::filesystem;

const std::string kSource = RCVSIM_SOURCE_DIR;
const std::string kAssets = kSource + "/assets";

std::string readAll(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

class EditorModelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    Result<TemporaryFolder> dir = TemporaryFolder::create("rcvsim-editor-");
    ASSERT_TRUE(dir) << dir.describeErrors();
    dir_.emplace(std::move(dir).value());
    path_ = dir_->path() + "/drill.toml";
    Result<std::string> text = scenarioFromTemplate(ScenarioTemplate::EmptyYard, "", path_);
    ASSERT_TRUE(text);
    ASSERT_TRUE(writeFileAtomically(path_, text.value()));
  }
  EditorModel open() {
    Result<EditorModel> model = EditorModel::open(path_, kAssets);
    EXPECT_TRUE(model) << model.describeErrors();
    return std::move(model).value();
  }
  std::optional<TemporaryFolder> dir_;
  std::string path_;
};

TEST_F(EditorModelTest, APropAddedMovedUndoneAndSavedLoadsAsLeft) {
  EditorModel model = open();
  Result<EntityId> crate = model.addProp("crate", {4.0, 2.0});
  ASSERT_TRUE(crate) << crate.describeErrors();
  EXPECT_EQ(crate->kind, EntityKind::Prop);
  ASSERT_EQ(model.scenario().sim.props.size(), 1u);
  EXPECT_EQ(model.scenario().sim.props[0].name, "crate_1");
  ASSERT_TRUE(model.move(crate.value(), {6.5, -1.0}));
  EXPECT_DOUBLE_EQ(model.scenario().sim.props[0].pose.position.x(), 6.5);
  EXPECT_EQ(model.undoName(), "move props[0]");
  ASSERT_TRUE(model.undo());
  EXPECT_DOUBLE_EQ(model.scenario().sim.props[0].pose.position.x(), 4.0);
  ASSERT_TRUE(model.redo());
  ASSERT_TRUE(model.turn(crate.value(), 450.0));  // written within ±180
  EXPECT_EQ(model.valueOf("props[0].yaw_deg"), "90.0");
  ASSERT_TRUE(model.resize(crate.value(), {2.0, 1.5}));
  EXPECT_EQ(model.valueOf("props[0].size"), "[2.0, 1.5, 1.0]");
  EXPECT_TRUE(model.dirty());
  ASSERT_TRUE(model.save());
  EXPECT_FALSE(model.dirty());
  Result<Scenario> saved = loadScenario(path_, kAssets);
  ASSERT_TRUE(saved) << saved.describeErrors();
  ASSERT_EQ(saved->sim.props.size(), 1u);
  EXPECT_DOUBLE_EQ(saved->sim.props[0].pose.position.x(), 6.5);
  EXPECT_DOUBLE_EQ(saved->sim.props[0].pose.position.y(), -1.0);
  EXPECT_DOUBLE_EQ(saved->sim.props[0].size.x(), 2.0);
  // a stacked crate moved with the ground snap comes down; without it, it stays lifted
  ASSERT_TRUE(model.edit("stack", {{"props[0].z", "1.0"}}));
  ASSERT_TRUE(model.move(crate.value(), {6.5, 0.0}));
  EXPECT_EQ(model.valueOf("props[0].z"), "1.0");
  ASSERT_TRUE(model.move(crate.value(), {6.5, -1.0}, true));
  EXPECT_EQ(model.valueOf("props[0].z"), std::nullopt);
  // picking finds it where it now stands, not where it was
  EXPECT_EQ(model.pick({6.5, -1.0}), crate.value());
  EXPECT_NE(model.pick({4.0, 2.0}), crate.value());
}

TEST_F(EditorModelTest, ABadValueShowsTheLoadersMessageAndIsNotMadeOrSaved) {
  EditorModel model = open();
  ASSERT_TRUE(model.addProp("barrel", {3.0, 3.0}));
  ASSERT_TRUE(model.save());
  const std::string before = model.text();
  Status refused = model.edit("set props[0].mass", {{"props[0].mass", "-5"}});
  ASSERT_FALSE(refused);
  // the loader's own words, naming the file, the line and the field
  EXPECT_NE(refused.describeErrors().find("props[0].mass: value -5 is out of range"),
            std::string::npos)
      << refused.describeErrors();
  EXPECT_NE(refused.describeErrors().find("drill.toml:"), std::string::npos);
  EXPECT_EQ(model.text(), before);
  EXPECT_FALSE(model.dirty());
  EXPECT_EQ(readAll(path_), before);
  // a prop an objective needs cannot go; a tow objective needs a towable target
  ASSERT_TRUE(model.addObjective("break_through", {0, 0}, "barrel_1").errors().size() > 0);
  ASSERT_TRUE(model.edit("breakable", {{"props[0].breakable.material", "\"wood\""}}));
  Result<size_t> objective = model.addObjective("break_through", {0, 0}, "barrel_1");
  ASSERT_TRUE(objective) << objective.describeErrors();
  Status removed = model.remove({EntityKind::Prop, 0});
  ASSERT_FALSE(removed);
  EXPECT_NE(removed.describeErrors().find("no prop named \"barrel_1\""), std::string::npos)
      << removed.describeErrors();
}

TEST_F(EditorModelTest, FormsOfferOnlyTheKeysTheLoaderReads) {
  EditorModel model = open();
  const std::vector<std::string> reach = model.keysOf("objectives[0]");
  auto has = [](const std::vector<std::string>& keys, const char* key) {
    return std::find(keys.begin(), keys.end(), key) != keys.end();
  };
  EXPECT_TRUE(has(reach, "zone.radius"));
  EXPECT_TRUE(has(reach, "description"));
  EXPECT_FALSE(has(reach, "target"));
  EXPECT_FALSE(has(reach, "speed"));
  ASSERT_TRUE(model.addObjective("max_speed", {0, 0}));
  const std::vector<std::string> speed = model.keysOf("objectives[1]");
  EXPECT_TRUE(has(speed, "speed"));
  EXPECT_TRUE(has(speed, "applies"));
  EXPECT_FALSE(has(speed, "hold_s"));
  const std::vector<std::string> props = model.keysOf("props[0]");
  EXPECT_TRUE(has(props, "breakable.material"));
  EXPECT_TRUE(has(props, "towable.anchor"));
  const std::vector<std::string> top = model.keysOf("");
  EXPECT_TRUE(has(top, "time_limit_s"));
  EXPECT_FALSE(has(top, "spawn.x"));
  EXPECT_TRUE(has(model.keysOf("environment"), "fog_density"));
}

TEST_F(EditorModelTest, EveryKindOfEntityIsAddedPlacedAndRemoved) {
  EditorModel model = open();
  ASSERT_TRUE(model.addObstacle("ramp", {-8, 0}));
  ASSERT_TRUE(model.addDebris({-8, 10}));
  ASSERT_TRUE(model.addSurface("gravel", {5, 5}));
  ASSERT_TRUE(model.addObjective("stop_in_zone", {20, 0}));
  ASSERT_TRUE(model.addObjective("keep_in_lane", {0, -10}));
  Result<size_t> criterion = model.addCriterion("impacts");
  ASSERT_TRUE(criterion) << criterion.describeErrors();
  ASSERT_TRUE(model.edit("link", {{"link.kind", "\"digital\""}}));
  const std::vector<EntityShape> all = model.entities();
  auto count = [&](EntityKind kind) {
    return std::count_if(all.begin(), all.end(),
                         [kind](const EntityShape& e) { return e.id.kind == kind; });
  };
  EXPECT_EQ(count(EntityKind::Spawn), 1);
  EXPECT_EQ(count(EntityKind::Obstacle), 1);
  EXPECT_EQ(count(EntityKind::Debris), 1);
  EXPECT_EQ(count(EntityKind::SurfaceZone), 1);
  EXPECT_EQ(count(EntityKind::ObjectiveZone), 2);  // the yard's zone and the stop zone
  EXPECT_EQ(count(EntityKind::LinkStation), 1);
  ASSERT_TRUE(model.move({EntityKind::LinkStation, 0}, {-30, 4}));
  EXPECT_DOUBLE_EQ(model.scenario().sim.link.station.x(), -30.0);
  ASSERT_TRUE(model.move({EntityKind::ObjectiveZone, 1}, {22, 1}));
  EXPECT_DOUBLE_EQ(model.scenario().sim.objectives[1].zone->centre.x(), 22.0);
  ASSERT_TRUE(model.resize({EntityKind::SurfaceZone, 0}, {12, 12}));
  EXPECT_DOUBLE_EQ(model.scenario().sim.surfaces[0].zone->radius, 6.0);
  ASSERT_FALSE(model.remove({EntityKind::Spawn, 0}));
  ASSERT_TRUE(model.remove({EntityKind::ObjectiveZone, 1}));
  EXPECT_EQ(model.scenario().sim.objectives.size(), 2u);
  ASSERT_TRUE(model.remove({EntityKind::LinkStation, 0}));
  EXPECT_EQ(model.scenario().sim.link.kind, LinkKind::Off);
  while (model.undo()) {
  }
  EXPECT_EQ(model.text(), readAll(path_));
}

TEST(EditorTemplates, EveryTemplateLoadsWhereItIsSaved) {
  Result<TemporaryFolder> dir = TemporaryFolder::create("rcvsim-templates-");
  ASSERT_TRUE(dir);
  const std::string yard = dir->path() + "/yard.toml";
  Result<std::string> text = scenarioFromTemplate(ScenarioTemplate::EmptyYard, "", yard);
  ASSERT_TRUE(text);
  Result<EditorModel> empty = EditorModel::create(yard, text.value(), kAssets);
  ASSERT_TRUE(empty) << empty.describeErrors();
  // named after its file, for the trainee's briefing and the records
  EXPECT_EQ(empty->scenario().name, "Yard");
  Result<std::string> named =
      scenarioFromTemplate(ScenarioTemplate::EmptyYard, "", "night_breach-2.toml");
  ASSERT_TRUE(named);
  EXPECT_NE(named->find("name = \"Night breach 2\""), std::string::npos) << named.value();
  // a lane with a heightmap beside it: the copy names the heightmap from its own folder
  const std::string lane = kSource + "/scenarios/proving_ground/side_slope_20.toml";
  const std::string copy = dir->path() + "/lane.toml";
  Result<std::string> copied = scenarioFromTemplate(ScenarioTemplate::Copy, lane, copy);
  ASSERT_TRUE(copied) << copied.describeErrors();
  Result<EditorModel> model = EditorModel::create(copy, copied.value(), kAssets);
  ASSERT_TRUE(model) << model.describeErrors();
  ASSERT_TRUE(model->save());
  Result<Scenario> reloaded = loadScenario(copy, kAssets);
  ASSERT_TRUE(reloaded) << reloaded.describeErrors();
  EXPECT_TRUE(reloaded->sim.world.terrain.heightmap_path.has_value());
}

TEST(EditorHandWritten, AFilesCommentsSurviveAnEditOfOneProp) {
  Result<TemporaryFolder> dir = TemporaryFolder::create("rcvsim-comments-");
  ASSERT_TRUE(dir);
  const std::string original = readAll(kSource + "/scenarios/tow_and_recover.toml");
  const std::string path = dir->path() + "/tow_and_recover.toml";
  ASSERT_TRUE(writeFileAtomically(path, original));
  Result<EditorModel> model = EditorModel::open(path, kAssets);
  ASSERT_TRUE(model) << model.describeErrors();
  ASSERT_TRUE(model->move({EntityKind::Prop, 1}, {-5.5, 4.0}));  // barrel_1
  ASSERT_TRUE(model->save());
  const std::string saved = readAll(path);
  // one line differs: the barrel's x
  std::istringstream a(original), b(saved);
  std::string la, lb;
  int differing = 0;
  while (std::getline(a, la) && std::getline(b, lb)) differing += la != lb;
  EXPECT_EQ(differing, 1) << saved;
  EXPECT_NE(saved.find("# Tow and recover: a disabled car blocks the road"), std::string::npos);
  EXPECT_NE(saved.find("speed = 1.25  # m/s: 4.5 km/h"), std::string::npos);
  EXPECT_NE(saved.find("name = \"barrel_1\"\nkind = \"barrel\"\nx = -5.5\ny = 4.0"),
            std::string::npos);
}

}  // namespace
}  // namespace rcvsim
