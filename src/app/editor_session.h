// The editor session (`rcvsim --edit FILE.toml`, or Edit in the launcher): the scenario's world
// in the window, seen from an orbit or from above, with the editor's panels over it. Clicks
// select and place, drags move, turn and resize, the keys undo, redo and save; F5 drives the
// scenario as a trainee would, in the same window, and comes back to where the editor was.
#pragma once

#include <SDL.h>

#include <memory>
#include <optional>
#include <string>

#include "editor_camera.h"
#include "rcvsim/core/files.h"
#include "rcvsim/editor/editor_model.h"
#include "rcvsim/hud/editor_ui.h"
#include "screens.h"
#include "session.h"
#include "training_session.h"

namespace rcvsim {

/// The table the scene selects for an entity: its own, or for a zone its objective's or its
/// surface's whole entry ("objectives[1]").
std::string selectionOf(const EntityShape& shape);

/// The editor window's title: "rcvsim editor: breach.toml".
std::string editorTitle(const EditorModel& model);
/// What the editor's menus offer; `sources` gets each template's file (empty: the empty yard).
EditorCatalogue editorCatalogue(const AppPaths& paths, std::vector<std::string>& sources);

/// The scenario `options.edit_path` names, opened or made from `options.edit_from`'s template.
Result<EditorModel> openForEditing(const AppOptions& options, const AppPaths& paths);

class EditorSession : public Session {
 public:
  /// Opens the scenario and the window (or a headless context for one frame's screenshot);
  /// a launcher lends its window.
  static Result<std::unique_ptr<EditorSession>> create(const AppOptions& options,
                                                       const AppPaths& paths,
                                                       Display* display = nullptr);
  ~EditorSession() override;

  void run() override;
  int finish(const AppPaths& paths) override;
  /// One pass of the window loop: a test drive's frame while one runs, else the editor's
  /// events and frame. False once the editor is closed.
  bool frame();
  /// Gives the window back to the launcher that lent it.
  Display release();

  /// The scenario being edited.
  const EditorModel& model() const { return model_; }
  /// The table selected; "-" none.
  const std::string& selected() const { return selected_; }
  /// Whether a test drive runs now.
  bool driving() const { return drive_ != nullptr; }
  /// Where the test drive stands; Loading when none runs.
  SessionPhase drivingPhase() const { return drive_ ? drive_->phase() : SessionPhase::Loading; }
  /// The frame on screen.
  Image picture() { return renderer_ ? renderer_->readFramebuffer() : Image{}; }
  /// The loader's messages on the last refused edit.
  const std::vector<std::string>& errors() const { return errors_; }
  /// Where a ground point shows in the picture now; none behind the eye.
  std::optional<ScreenPoint> screenPointOf(GroundPoint point) const;
  /// Whether the window was closed (not left for the launcher).
  bool windowClosed() const { return window_closed_; }

 private:
  enum class Drag : uint8_t { None, Orbit, Pan, Move, Turn, Resize };
  EditorSession(const AppOptions& options, const AppPaths& paths, EditorModel model)
      : options_(options), paths_(paths), model_(std::move(model)) {}
  Status rebuildView();
  void pollEvents();
  void handleKey(const SDL_Event& event);
  void handlePointer(const SDL_Event& event);
  void pointerPressed(ScreenPoint at);
  void dragTo(ScreenPoint at);
  void pointerReleased();
  void typed(const SDL_Event& event);
  void apply(const EditorAction& action);
  void applyField();
  void place(GroundPoint at);
  void select(const std::string& table);
  void report(const Status& status, const std::string& done);
  void remove();
  void startNew(size_t template_index);
  void makeNew();
  void testDrive();
  void endDrive();
  void recordExpert();
  void quit();
  void present();
  EditorView view() const;
  const std::vector<EditorField>& formFields() const;
  std::vector<EditorOutline> outlines() const;
  std::optional<GroundPoint> groundAt(ScreenPoint pixel) const;
  void frameAll(bool always);
  std::optional<EntityShape> selectedShape() const;

  AppOptions options_;
  AppPaths paths_;
  EditorModel model_;
  Display display_;
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<Simulation> preview_;  ///< the scenario at its start, for the views and picking
  SimSnapshot snapshot_;                 ///< what the views draw of it: it stands still
  /// The form as last read, for the model's revision and the table it was read for.
  struct Form {
    uint64_t revision = ~0ull;
    std::string table;
    std::vector<EditorField> fields;
  };
  mutable Form form_;
  uint64_t built_revision_ = ~0ull;
  EditorCamera camera_;
  EditorCatalogue catalogue_;
  std::vector<std::string> template_sources_;
  EditorUiResult last_ui_;
  UiInput pointer_;                     ///< the panels' pointer
  UiInput view_pointer_;                ///< the view's, as its events are taken
  std::vector<SDL_Event> view_events_;  ///< the pointer's events since the last frame
  std::string selected_ = "-";
  std::string editing_;       ///< the field typed into; empty: none
  std::string typed_;         ///< what was typed
  bool typed_whole_ = false;  ///< the value as it was: the first character typed replaces it
  bool naming_new_ = false;   ///< typing a new scenario's file name
  size_t new_template_ = 0;   ///< the template it starts from
  std::string placing_;       ///< armed placement: "prop barrel", ...; empty: none
  std::string placing_target_;
  std::vector<std::string> errors_;
  std::string message_;
  bool snap_ = true;
  bool snap_ground_ = true;  ///< a moved prop comes down onto the ground
  double grid_m_ = 0.5;
  Drag drag_ = Drag::None;
  std::optional<EntityShape> dragged_;  ///< the selected entity as the drag has it so far
  GroundPoint grab_offset_{0, 0};       ///< from the pointer's ground point to its centre
  bool dragged_far_ = false;            ///< the pointer moved enough for a drag, not a click
  ScreenPoint pressed_at_;
  ScreenPoint last_pointer_;
  std::unique_ptr<TrainingSession> drive_;  ///< the test drive running in the window
  std::optional<TemporaryFolder> drive_folder_;
  std::string drive_scenario_;  ///< the edited text written for the drive, when not the file
  std::string drive_text_;      ///< the text the last drive ran
  bool drive_succeeded_ = false;
  std::string drive_result_;
  bool quit_asked_ = false;  ///< a first close with edits not saved warned
  bool quit_ = false;
  bool window_closed_ = false;
};

}  // namespace rcvsim
