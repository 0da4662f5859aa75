// The scenario editor's panels over its view of the world: a menu bar (file, edit, add, view,
// test), the scene's list of entities and tables, the selected table's form, the outlines and
// handles of what is on the ground, and a status line with the loader's messages. It draws
// Dear ImGui from plain values and says what was chosen; the app keeps the scenario and edits
// it (rcvsim/editor/editor_model.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rcvsim/hud/training_ui.h"

namespace rcvsim {

/// One key of the form: its name and its value as the file writes it.
struct EditorField {
  std::string key;    ///< "x", "breakable.material"
  std::string value;  ///< as written; empty: not written, the loader's default holds
};

/// A table the scene lists: an entity on the ground or a table without a place.
struct EditorEntry {
  std::string label;  ///< "prop barrel_1 (barrel)", "environment"
  std::string table;  ///< its key path: "props[0]", "environment", "" (the top level)
};

/// An entity's outline on the screen, with its handles when it is selected.
struct EditorOutline {
  std::vector<float> points;         ///< x, y pairs in HUD pixels, a closed ring; empty: off screen
  uint32_t colour = 0;               ///< RGBA, red in the lowest byte
  bool selected = false;             ///< drawn bright, with handles
  float turn_x = -1, turn_y = -1;    ///< the turn handle (px); negative: none
  float scale_x = -1, scale_y = -1;  ///< the resize handle (px); negative: none
  std::string label;                 ///< written beside a selected outline
};

/// The props an objective kind may target, for its menu.
struct EditorTargets {
  std::string kind;                ///< "tow_into_zone"
  std::vector<std::string> props;  ///< the props it may name
  std::string none;                ///< why there is none yet, and what makes one
};

/// What can be added, for the menus.
struct EditorCatalogue {
  std::vector<std::string> props;       ///< prop kinds
  std::vector<std::string> obstacles;   ///< obstacle kinds
  std::vector<std::string> grounds;     ///< surface grounds
  std::vector<std::string> objectives;  ///< objective kinds
  std::vector<std::string> zoned;       ///< the objective kinds placed by a click (a zone or lane)
  std::vector<std::string> metrics;     ///< criteria metrics
  std::vector<std::string> templates;   ///< what File > New starts from
};

/// What the editor shows.
struct EditorView {
  std::string file;                     ///< the scenario file
  bool dirty = false;                   ///< edits not saved
  std::string undo;                     ///< what Ctrl+Z takes back; empty: nothing
  std::string redo;                     ///< what Ctrl+Y makes again; empty: nothing
  std::vector<EditorEntry> entities;    ///< on the ground, spawn first
  std::vector<EditorEntry> tables;      ///< without a place: top level, environment, objectives...
  std::string selected;                 ///< the table the form shows; "-" none
  std::vector<EditorField> fields;      ///< its keys
  std::string editing;                  ///< the field being typed into; empty: none
  std::string typed;                    ///< what was typed into it
  bool typed_whole = false;             ///< it is the value as it was: typing replaces it
  std::string typing_title;             ///< a typed name's prompt ("new file name"); empty: a field
  std::vector<std::string> errors;      ///< the loader's messages on the last refused edit
  std::string message;                  ///< what happened last, or what a click will do
  std::vector<EditorOutline> outlines;  ///< on the ground, in HUD pixels
  std::vector<EditorTargets> targets;   ///< for each kind that takes one, its possible targets
  EditorCatalogue catalogue;            ///< what the menus offer
  bool snap = true;                     ///< moves snap to the grid
  bool snap_ground = true;              ///< a moved prop comes down onto the ground
  double grid_m = 0.5;                  ///< the grid
  bool top_down = false;                ///< looking straight down
  bool can_record_expert = false;       ///< the last test drive succeeded on this very text
  std::string drive;                    ///< how the last test drive ended; empty: none yet
};

/// What the instructor chose in the panels.
struct EditorAction {
  enum class Kind : uint8_t {
    None,
    Select,          ///< the table `name` ("props[2]")
    EditField,       ///< start typing into key `name` of the selected table
    Place,           ///< arm a placement: `name` is "prop", "obstacle", "debris", "surface",
                     ///< "objective" or "station", `detail` its kind (and `target`)
    AddObjective,    ///< an objective of kind `detail` with no place (a speed limit)
    AddCriterion,    ///< a criterion on metric `detail`
    RemoveSelected,  ///< remove the selected entity or entry
    Undo,            ///< Ctrl+Z
    Redo,            ///< Ctrl+Y
    Save,            ///< Ctrl+S
    New,             ///< start a new scenario from template `index`
    TestDrive,       ///< F5
    RecordExpert,    ///< keep the last test drive as the scenario's expert run
    ToggleSnap,      ///< snap to the grid or not
    ToggleGround,    ///< set moved props down on the ground or keep their height
    ToggleTopDown,   ///< look straight down or orbit
    Quit,            ///< close the editor
  };
  Kind kind = Kind::None;
  std::string name;    ///< see Kind
  std::string detail;  ///< see Kind
  std::string target;  ///< an objective's target prop
  size_t index = 0;    ///< New: the template
};

/// What one frame of the panels gave.
struct EditorUiResult {
  EditorAction action;         ///< what was chosen
  bool pointer_on_ui = false;  ///< the pointer is over a panel: the view does not take it
};

/// Draws the editor's panels and outlines over a `width` x `height` frame.
EditorUiResult drawEditorUi(const EditorView& view, int width, int height);

}  // namespace rcvsim
