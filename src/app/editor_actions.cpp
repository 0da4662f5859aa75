// What the editor's menus, panels and keys do: placements, removals, new scenarios, the test
// drive in the editor's window and the expert run it leaves.
#include <cstdio>
#include <filesystem>

#include "editor_session.h"
#include "interrupt.h"
#include "rcvsim/core/log.h"
#include "rcvsim/editor/toml_text.h"
#include "training_records.h"
#include "training_session.h"

namespace rcvsim {

namespace {

namespace fs = std::filesystem;

// a recording is read whole to be kept as the expert's; the loader takes no more either
constexpr size_t kMaxRecordingBytes = 256u << 20;
// a placed link station's mast (m)
constexpr double kMastHeight = 2.0;

// "objectives[3]" -> ("objectives", 3); none for a table that is not an entry
std::optional<std::pair<std::string, size_t>> entryOf(const std::string& table) {
  const size_t open = table.find('[');
  if (open == std::string::npos || table.back() != ']' || table.find('.') != std::string::npos)
    return std::nullopt;
  return std::pair{table.substr(0, open), size_t(std::stoul(table.substr(open + 1)))};
}

}  // namespace

void EditorSession::apply(const EditorAction& action) {
  using Kind = EditorAction::Kind;
  switch (action.kind) {
    case Kind::None:
      break;
    case Kind::Select:
      select(action.name);
      break;
    case Kind::EditField:
      editing_ = action.name;
      typed_ = model_.valueOf(keyPath(selected_, action.name)).value_or("");
      // a string is typed without its quotes; tomlLiteral quotes it again
      if (typed_.size() >= 2 && typed_.front() == '"' && typed_.back() == '"')
        typed_ = typed_.substr(1, typed_.size() - 2);
      typed_whole_ = true;
      errors_.clear();
      break;
    case Kind::Place:
      placing_ = action.name + (action.detail.empty() ? "" : " " + action.detail);
      placing_target_ = action.target;
      break;
    case Kind::AddObjective: {
      Result<size_t> added =
          model_.addObjective(action.detail, camera_.target.head<2>(), action.target);
      report(added ? Status(Ok{}) : Status(added.errors()), "added a " + action.detail);
      if (added) select(entryPath("objectives", added.value()));
      break;
    }
    case Kind::AddCriterion: {
      Result<size_t> added = model_.addCriterion(action.detail);
      report(added ? Status(Ok{}) : Status(added.errors()),
             "added a criterion on " + action.detail);
      if (added) select(entryPath("criteria", added.value()));
      break;
    }
    case Kind::RemoveSelected:
      remove();
      break;
    case Kind::Undo:
      message_ = model_.canUndo() ? "undid " + model_.undoName() : "nothing to undo";
      model_.undo();
      break;
    case Kind::Redo:
      message_ = model_.canRedo() ? "redid " + model_.redoName() : "nothing to redo";
      model_.redo();
      break;
    case Kind::Save:
      report(model_.save(), "saved " + model_.path());
      break;
    case Kind::New:
      startNew(action.index);
      break;
    case Kind::TestDrive:
      testDrive();
      break;
    case Kind::RecordExpert:
      recordExpert();
      break;
    case Kind::ToggleSnap:
      snap_ = !snap_;
      break;
    case Kind::ToggleGround:
      snap_ground_ = !snap_ground_;
      break;
    case Kind::ToggleTopDown:
      camera_.top_down = !camera_.top_down;
      break;
    case Kind::Quit:
      quit();
      break;
  }
}

void EditorSession::place(GroundPoint at) {
  const std::string what = placing_.substr(0, placing_.find(' '));
  const std::string kind =
      placing_.find(' ') == std::string::npos ? "" : placing_.substr(placing_.find(' ') + 1);
  const std::string done = "placed the " + placing_;
  placing_.clear();
  std::optional<std::string> table;
  auto kept = [&](const Result<EntityId>& added) {
    if (added) table = selectionOf(*model_.shapeOf(added.value()));
    return added ? Status(Ok{}) : Status(added.errors());
  };
  Status made = Ok{};
  if (what == "prop") made = kept(model_.addProp(kind, at));
  if (what == "obstacle") made = kept(model_.addObstacle(kind, at));
  if (what == "debris") made = kept(model_.addDebris(at));
  if (what == "surface") made = kept(model_.addSurface(kind, at));
  if (what == "objective") {
    Result<size_t> added = model_.addObjective(kind, at, placing_target_);
    made = added ? Status(Ok{}) : Status(added.errors());
    if (added) table = entryPath("objectives", added.value());
  }
  if (what == "station") {
    std::vector<KeyChange> changes = {{"link.station", tomlNumbers({at.x(), at.y(), kMastHeight})}};
    if (model_.scenario().sim.link.kind == LinkKind::Off)
      changes.push_back({"link.kind", tomlString("digital")});
    made = model_.edit("place the link station", changes);
    if (made) table = "link";
  }
  report(made, done);
  if (table) select(*table);
}

void EditorSession::remove() {
  if (selected_ == "-" || selected_.empty()) {
    message_ = selected_.empty() ? "the top level stays: edit its keys" : "nothing selected";
    return;
  }
  Status removed = Ok{};
  if (const std::optional<EntityShape> shape = selectedShape()) {
    removed = model_.remove(shape->id);
  } else if (const auto entry = entryOf(selected_)) {
    removed = model_.removeEntry(entry->first, entry->second);
  } else {
    removed = model_.edit("remove [" + selected_ + "]", {{selected_, std::nullopt}});
  }
  report(removed, "removed " + selected_);
  if (removed) select("-");
}

void EditorSession::startNew(size_t template_index) {
  if (model_.dirty()) {
    message_ = "save the edits first (Ctrl+S), or undo them";
    return;
  }
  new_template_ = template_index;
  naming_new_ = true;
  typed_ = "new_exercise.toml";
  typed_whole_ = true;
}

// the new scenario, in the current one's folder under the typed name, saved at once
void EditorSession::makeNew() {
  std::string name = typed_;
  if (fs::path(name).extension() != ".toml") name += ".toml";
  const fs::path folder = fs::path(model_.path()).parent_path();
  const std::string path = (folder / fs::path(name).filename()).string();
  std::error_code error;
  if (fs::exists(path, error)) {
    errors_ = {path + " exists already: give another name"};
    return;
  }
  naming_new_ = false;
  const std::string& source = template_sources_.at(new_template_);
  Result<std::string> text = scenarioFromTemplate(
      source.empty() ? ScenarioTemplate::EmptyYard : ScenarioTemplate::Copy, source, path);
  Result<EditorModel> made = text ? EditorModel::create(path, text.value(), paths_.assets)
                                  : Result<EditorModel>(text.errors());
  if (made && made->save()) {
    model_ = std::move(made).value();
    select("-");
    drive_succeeded_ = false;
    drive_result_.clear();
    SDL_SetWindowTitle(SDL_GL_GetCurrentWindow(), editorTitle(model_).c_str());
    message_ = "made " + path;
    return;
  }
  report(made ? model_.save() : Status(made.errors()), "");
}

// the scenario as edited, driven as a trainee would in this window; back here at its end
void EditorSession::testDrive() {
  std::string scenario = model_.path();
  if (model_.dirty()) {
    // the text as edited, beside the file so that the files it names are found
    const fs::path file(model_.path());
    scenario = (file.parent_path() / ("." + file.stem().string() + ".test-drive.toml")).string();
    if (Status written = writeFileAtomically(scenario, model_.text()); !written)
      return report(written, "");
    drive_scenario_ = scenario;
  }
  Result<TemporaryFolder> folder = TemporaryFolder::create("rcvsim-drive-");
  if (!folder) return report(folder.errors(), "");
  drive_folder_.emplace(std::move(folder).value());
  AppOptions options = options_;
  options.scenario_path = scenario;
  options.record_path = drive_folder_->path() + "/drive.rec";
  options.edit_path.reset();
  options.edit_from.reset();
  display_.launcher = true;
  display_.back_label = "Back to the editor";
  renderer_.reset();  // the drive's views take the window's memory while it runs
  Result<std::unique_ptr<TrainingSession>> made =
      TrainingSession::create(options, paths_, TraineeContext{}, &display_);
  if (!made) {
    logWarning("the test drive cannot start: " + made.describeErrors());
    report(made.errors(), "");
    if (!display_.context) {
      Result<Display> reopened =
          openDisplay(options_, paths_, true, std::nullopt, editorTitle(model_));
      if (!reopened) return logWarning(reopened.describeErrors()), void(quit_ = true);
      display_ = std::move(reopened).value();
    }
    built_revision_ = ~0ull;
    return;
  }
  drive_ = std::move(made).value();
  drive_text_ = model_.text();
  message_ = "test drive";
}

void EditorSession::endDrive() {
  (void)drive_->finish(paths_);
  const Simulation& sim = drive_->simulation();
  drive_succeeded_ = sim.runState() == RunState::Success;
  char result[96];
  std::snprintf(result, sizeof result, "%s at %.1f s", runStateName(sim.runState()), sim.time());
  drive_result_ = result;
  window_closed_ = drive_->windowClosed();
  quit_ |= window_closed_ || stopRequested();
  display_ = drive_->screens().release();
  drive_.reset();
  std::error_code error;
  if (!drive_scenario_.empty()) fs::remove(drive_scenario_, error);
  drive_scenario_.clear();
  SDL_SetWindowTitle(SDL_GL_GetCurrentWindow(), editorTitle(model_).c_str());
  built_revision_ = ~0ull;  // the views again, where the editor was
  message_ = drive_succeeded_ ? "the drive succeeded: Test > Record the expert run keeps it"
                              : "test drive: " + drive_result_;
}

// the last drive, which succeeded on the text as it is, as the scenario's expert run
// (experts/<file stem>.rec beside it), with the scenario saved so that the two match
void EditorSession::recordExpert() {
  if (!drive_succeeded_ || drive_text_ != model_.text() || !drive_folder_) {
    message_ = "test-drive the scenario as it is now to success first (F5)";
    return;
  }
  if (model_.dirty())
    if (Status saved = model_.save(); !saved) return report(saved, "");
  Result<std::string> recording = readFileLimited(drive_folder_->path() + "/drive.rec",
                                                  kMaxRecordingBytes, "test drive recording");
  if (!recording) return report(recording.errors(), "");
  const fs::path file(model_.path());
  const fs::path experts = file.parent_path() / "experts";
  std::error_code error;
  fs::create_directories(experts, error);
  const std::string target = (experts / (file.stem().string() + ".rec")).string();
  report(writeFileAtomically(target, recording.value()),
         "the expert run is " + target + " (" + drive_result_ + ")");
}

}  // namespace rcvsim
