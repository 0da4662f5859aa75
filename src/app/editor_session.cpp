#include "editor_session.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "interrupt.h"
#include "rcvsim/core/log.h"
#include "rcvsim/core/png.h"
#include "rcvsim/editor/toml_text.h"
#include "text_entry.h"
#include "training_session.h"

namespace rcvsim {

namespace {

namespace fs = std::filesystem;

// the editor shows menus and a still world: it need not spin (ms)
constexpr int kFrameMs = 16;
// a field takes at most this much typing
constexpr size_t kMaxTypedBytes = 4096;
// a press that moves less than this is a click, not a drag (px)
constexpr float kDragPixels = 3.0f;
// how near a handle a press takes it (px)
constexpr float kHandlePixels = 12.0f;
// a turn snaps to this when snapping (deg)
constexpr double kTurnSnapDeg = 15.0;
constexpr double kDeg = M_PI / 180.0;
// the share of the frame's width the world shows in between the scene's and the form's panels
constexpr double kViewShare = 0.53;

float distance(ScreenPoint a, float x, float y) {
  return std::hypot(a.x - x, a.y - y);
}

}  // namespace

std::string editorTitle(const EditorModel& model) {
  return "rcvsim editor: " + fs::path(model.path()).filename().string();
}

Result<EditorModel> openForEditing(const AppOptions& options, const AppPaths& paths) {
  const std::string& path = *options.edit_path;
  std::error_code error;
  if (fs::exists(path, error)) {
    if (options.edit_from)
      return Error{"", 0, 0, "--from",
                   path + " exists already; --from makes a new scenario: name a new file"};
    return EditorModel::open(path, paths.assets);
  }
  const std::string from = options.edit_from.value_or("yard");
  const ScenarioTemplate kind =
      from == "yard" ? ScenarioTemplate::EmptyYard : ScenarioTemplate::Copy;
  Result<std::string> text = scenarioFromTemplate(kind, from, path);
  if (!text) return text.errors();
  return EditorModel::create(path, std::move(text).value(), paths.assets);
}

Result<std::unique_ptr<EditorSession>> EditorSession::create(const AppOptions& options,
                                                             const AppPaths& paths,
                                                             Display* display) {
  Result<EditorModel> model = openForEditing(options, paths);
  if (!model) return model.errors();
  std::unique_ptr<EditorSession> s(new EditorSession(options, paths, std::move(model).value()));
  if (display) {
    s->display_ = std::move(*display);
    SDL_SetWindowTitle(SDL_GL_GetCurrentWindow(), editorTitle(s->model_).c_str());
  } else {
    const bool windowed = !options.headless;
    Result<std::optional<InputConfig>> bindings = windowBindings(options, paths, windowed);
    if (!bindings) return bindings.errors();
    Result<Display> opened =
        openDisplay(options, paths, windowed, bindings.value(), editorTitle(s->model_));
    if (!opened) return opened.errors();
    s->display_ = std::move(opened).value();
  }
  s->catalogue_ = editorCatalogue(paths, s->template_sources_);
  if (Status built = s->rebuildView(); !built) return built.errors();
  s->frameAll(false);
  std::printf("editor       %s%s\n", s->model_.path().c_str(),
              s->model_.dirty() ? " (new, not saved yet)" : "");
  std::fflush(stdout);
  return s;
}

EditorSession::~EditorSession() {
  // what draws with the window goes before it
  drive_.reset();
  renderer_.reset();
}

Display EditorSession::release() {
  renderer_.reset();
  display_.back_label = Display{}.back_label;
  return std::move(display_);
}

// the scenario as it reads now, built for the views and for picking on its ground
Status EditorSession::rebuildView() {
  Result<std::unique_ptr<Simulation>> made = Simulation::create(model_.scenario().sim);
  if (!made) return made.errors();
  preview_ = std::move(made).value();
  snapshot_ = preview_->snapshot();
  renderer_.reset();
  Result<std::unique_ptr<Renderer>> built =
      openRenderer(*display_.context, options_, paths_, model_.scenario(), *preview_, true);
  if (!built) return built.errors();
  renderer_ = std::move(built).value();
  built_revision_ = model_.revision();
  return Ok{};
}

void EditorSession::run() {
  if (!display_.context->hasWindow()) {
    // headless: two frames (the panels size themselves in the first), then the picture
    present();
    present();
    return;
  }
  while (frame())
    if (!drive_) SDL_Delay(kFrameMs);
}

int EditorSession::finish(const AppPaths&) {
  if (drive_) endDrive();
  if (options_.screenshot_path && renderer_) {
    if (Status written = writePng(*options_.screenshot_path, renderer_->readFramebuffer());
        !written) {
      for (const Error& e : written.errors())
        std::fprintf(stderr, "rcvsim: %s\n", e.describe().c_str());
      return kExitError;
    }
    std::printf("screenshot   %s\n", options_.screenshot_path->c_str());
  }
  std::printf("editor       %s %s\n", model_.path().c_str(),
              model_.dirty() ? "left with edits not saved" : "saved");
  return kExitSuccess;
}

bool EditorSession::frame() {
  if (drive_) {
    if (!drive_->frame()) endDrive();
    return !quit_;
  }
  pollEvents();
  quit_ |= stopRequested();
  // F5 hands the window to the test drive at once
  if (quit_ || drive_) return !quit_;
  if (model_.revision() != built_revision_ || !renderer_) report(rebuildView(), "");
  if (!renderer_) return false;  // said why: the views cannot be built
  present();
  return !quit_;
}

void EditorSession::present() {
  renderer_->setFreeCamera(camera_.pose());
  HudState hud;
  hud.slot_mask = 0;
  hud.readout = false;
  display_.ui->beginFrame(options_.width, options_.height, kFrameMs / 1000.0, pointer_);
  pointerFramed(pointer_);
  last_ui_ = drawEditorUi(view(), options_.width, options_.height);
  renderer_->render(snapshot_, hud, display_.ui.get());
  for (const SDL_Event& event : view_events_) handlePointer(event);
  view_events_.clear();
  apply(last_ui_.action);
}

void EditorSession::pollEvents() {
  SDL_Event event;
  while (SDL_PollEvent(&event)) {
    if (event.type == SDL_QUIT) {
      window_closed_ = true;
      quit();
      continue;
    }
    trackPointer(event, display_.context.get(), options_.width, options_.height, pointer_);
    if (!editing_.empty() || naming_new_) {
      typed(event);
      continue;
    }
    if (event.type == SDL_KEYDOWN) handleKey(event);
    // the view takes the pointer after the panels have seen where it is now: a press that
    // jumped onto the view from a menu is the view's, one on a panel is not
    if (event.type == SDL_MOUSEMOTION || event.type == SDL_MOUSEBUTTONDOWN ||
        event.type == SDL_MOUSEBUTTONUP || event.type == SDL_MOUSEWHEEL)
      view_events_.push_back(event);
  }
}

void EditorSession::typed(const SDL_Event& event) {
  // the value comes up whole, as a spreadsheet's cell does: the first character typed replaces
  // it, Backspace edits it
  if (typed_whole_ && event.type == SDL_TEXTINPUT) typed_.clear();
  if (event.type == SDL_TEXTINPUT || event.type == SDL_KEYDOWN) typed_whole_ = false;
  const TextEntryKeys keys = typeInto(event, typed_, kMaxTypedBytes);
  if (keys.back) {
    editing_.clear();
    naming_new_ = false;
    errors_.clear();
    message_ = "left as it was";
  }
  if (keys.confirm) naming_new_ ? makeNew() : applyField();
}

void EditorSession::handleKey(const SDL_Event& event) {
  // the modifiers as they were with this key, not as they are when the queue is read
  const Uint16 mod = event.key.keysym.mod;
  const bool ctrl = mod & KMOD_CTRL, shift = mod & KMOD_SHIFT;
  const SDL_Keycode key = event.key.keysym.sym;
  using Kind = EditorAction::Kind;
  EditorAction action;
  if (ctrl && key == SDLK_z) action.kind = shift ? Kind::Redo : Kind::Undo;
  if (ctrl && key == SDLK_y) action.kind = Kind::Redo;
  if (ctrl && key == SDLK_s) action.kind = Kind::Save;
  if (ctrl && key == SDLK_q) action.kind = Kind::Quit;
  if (!ctrl && key == SDLK_DELETE) action.kind = Kind::RemoveSelected;
  if (key == SDLK_F5) action.kind = Kind::TestDrive;
  if (!ctrl && key == SDLK_t) action.kind = Kind::ToggleTopDown;
  if (!ctrl && key == SDLK_g) action.kind = Kind::ToggleSnap;
  if (key == SDLK_HOME) frameAll(true);
  if (!ctrl && key == SDLK_f)
    if (const std::optional<EntityShape> shape = selectedShape())
      camera_.target.head<2>() = shape->centre;
  if (key == SDLK_ESCAPE) {
    if (!placing_.empty()) {
      placing_.clear();
      message_ = "nothing placed";
    } else {
      select("-");
    }
  }
  apply(action);
}

void EditorSession::handlePointer(const SDL_Event& event) {
  trackPointer(event, display_.context.get(), options_.width, options_.height, view_pointer_);
  const ScreenPoint at{view_pointer_.pointer_x, view_pointer_.pointer_y};
  if (event.type == SDL_MOUSEBUTTONDOWN && !last_ui_.pointer_on_ui) {
    const bool shift = SDL_GetModState() & KMOD_SHIFT;  // a button event carries none
    if (event.button.button == SDL_BUTTON_LEFT) pointerPressed(at);
    if (event.button.button == SDL_BUTTON_RIGHT) drag_ = shift ? Drag::Pan : Drag::Orbit;
    if (event.button.button == SDL_BUTTON_MIDDLE) drag_ = Drag::Pan;
  }
  if (event.type == SDL_MOUSEMOTION) {
    const float dx = at.x - last_pointer_.x, dy = at.y - last_pointer_.y;
    if (drag_ == Drag::Orbit) camera_.orbit(dx, dy);
    if (drag_ == Drag::Pan) camera_.pan(dx, dy, options_.height);
    dragTo(at);
  }
  if (event.type == SDL_MOUSEBUTTONUP) {
    if (event.button.button == SDL_BUTTON_LEFT) pointerReleased();
    if (drag_ == Drag::Orbit || drag_ == Drag::Pan) drag_ = Drag::None;
  }
  if (event.type == SDL_MOUSEWHEEL && !last_ui_.pointer_on_ui) camera_.zoom(float(event.wheel.y));
  last_pointer_ = at;
}

// the dragged entity follows the pointer on the ground: its centre, its heading or its size
void EditorSession::dragTo(ScreenPoint at) {
  dragged_far_ |= distance(pressed_at_, at.x, at.y) > kDragPixels;
  const std::optional<GroundPoint> ground = groundAt(at);
  if (!dragged_ || !ground || !dragged_far_) return;
  const double grid = snap_ ? grid_m_ : 0.0;
  const GroundPoint d = *ground - dragged_->centre;
  if (drag_ == Drag::Move) dragged_->centre = snapToGrid(*ground + grab_offset_, grid);
  if (drag_ == Drag::Turn) {
    const double yaw = std::atan2(d.y(), d.x()) / kDeg;
    dragged_->yaw_deg = snap_ ? kTurnSnapDeg * std::round(yaw / kTurnSnapDeg) : yaw;
  }
  if (drag_ != Drag::Resize) return;
  // the handle sits on a corner: the footprint is twice the corner's offset in its own frame
  GroundPoint extent = 2 * intoFootprint(*dragged_, *ground).cwiseAbs();
  if (dragged_->round) extent = GroundPoint(2 * d.norm(), 2 * d.norm());
  if (snap_) extent = snapToGrid(extent, grid_m_).cwiseMax(GroundPoint(grid_m_, grid_m_));
  dragged_->extent = extent.cwiseMax(GroundPoint(0.05, 0.05));
}

void EditorSession::pointerPressed(ScreenPoint at) {
  pressed_at_ = at;
  dragged_far_ = false;
  const std::optional<GroundPoint> ground = groundAt(at);
  if (!placing_.empty()) {
    if (ground) place(snapToGrid(*ground, snap_ ? grid_m_ : 0));
    return;
  }
  // a selected entity's handles first: they lie outside its footprint
  if (const std::optional<EntityShape> shape = selectedShape()) {
    for (const EditorOutline& o : outlines()) {
      if (!o.selected) continue;
      if (o.turn_x >= 0 && distance(at, o.turn_x, o.turn_y) < kHandlePixels)
        drag_ = Drag::Turn, dragged_ = shape;
      if (o.scale_x >= 0 && distance(at, o.scale_x, o.scale_y) < kHandlePixels)
        drag_ = Drag::Resize, dragged_ = shape;
    }
    if (dragged_) return;
  }
  const std::optional<EntityId> hit = ground ? model_.pick(*ground) : std::nullopt;
  const std::optional<EntityShape> shape = hit ? model_.shapeOf(*hit) : std::nullopt;
  if (!shape) {
    select("-");
    return;
  }
  select(selectionOf(*shape));
  drag_ = Drag::Move;
  dragged_ = shape;
  grab_offset_ = shape->centre - *ground;
}

void EditorSession::pointerReleased() {
  const Drag drag = drag_;
  const std::optional<EntityShape> dragged = dragged_;
  if (drag == Drag::Move || drag == Drag::Turn || drag == Drag::Resize) drag_ = Drag::None;
  dragged_.reset();
  if (!dragged || !dragged_far_) return;
  if (drag == Drag::Move)
    report(model_.move(dragged->id, dragged->centre, snap_ground_), "moved " + dragged->label);
  if (drag == Drag::Turn)
    report(model_.turn(dragged->id, dragged->yaw_deg), "turned " + dragged->label);
  if (drag == Drag::Resize)
    report(model_.resize(dragged->id, dragged->extent), "resized " + dragged->label);
}

// The view over the spawn, or, where the scenario reaches beyond what that shows (or `always`),
// over all of it: its footprints' box fills the picture between the panels.
void EditorSession::frameAll(bool always) {
  const GroundPoint spawn = model_.scenario().sim.spawn.position.head<2>();
  GroundPoint lo = spawn, hi = spawn;
  for (const EntityShape& e : model_.entities()) {
    const double reach = 0.5 * e.extent.norm();
    lo = lo.cwiseMin(e.centre - GroundPoint(reach, reach));
    hi = hi.cwiseMax(e.centre + GroundPoint(reach, reach));
  }
  camera_ = EditorCamera{};
  const double tan_half = std::tan(0.5 * camera_.pose().fov_deg * kDeg);
  // the picture between the side panels: a little over half the frame's width
  const double half_high = camera_.distance * tan_half;
  const double half_wide = kViewShare * half_high * options_.width / options_.height;
  const GroundPoint reach = (hi - spawn).cwiseMax(spawn - lo);
  GroundPoint centre = spawn;
  if (always || reach.x() > half_wide || reach.y() > half_high) {
    centre = 0.5 * (lo + hi);
    const GroundPoint half = 0.5 * (hi - lo);
    const double needed =
        std::max(half.y(), half.x() * options_.height / (kViewShare * options_.width));
    camera_.distance = std::clamp(1.15 * needed / tan_half, 10.0, 800.0);
  }
  camera_.target =
      Vec3(centre.x(), centre.y(), preview_->terrain().heightAt(centre.x(), centre.y()));
}

std::optional<GroundPoint> EditorSession::groundAt(ScreenPoint pixel) const {
  if (pixel.x < 0 || !preview_) return std::nullopt;
  const ViewPose pose = camera_.pose();
  const std::optional<Vec3> hit = groundHit(
      preview_->terrain(), pose.eye, rayThrough(pose, options_.width, options_.height, pixel));
  if (!hit) return std::nullopt;
  return hit->head<2>();
}

void EditorSession::report(const Status& status, const std::string& done) {
  errors_.clear();
  if (!status) {
    for (const Error& e : status.errors()) errors_.push_back(e.describe());
    message_ = "not changed: the loader refuses it";
    return;
  }
  if (!done.empty()) message_ = done;
}

void EditorSession::select(const std::string& table) {
  selected_ = table;
  editing_.clear();
  errors_.clear();
}

void EditorSession::applyField() {
  const std::string path = keyPath(selected_, editing_);
  const std::optional<std::string> literal =
      typed_.empty() ? std::nullopt : std::optional<std::string>(tomlLiteral(typed_));
  const Status changed = model_.edit("set " + path, {{path, literal}});
  report(changed, "set " + path);
  // a refused value stays typed, for the instructor to mend
  if (changed) editing_.clear();
}

void EditorSession::quit() {
  if (model_.dirty() && !quit_asked_ && !stopRequested()) {
    quit_asked_ = true;
    message_ = "edits not saved: Ctrl+S saves them; close again to leave them unsaved";
    return;
  }
  quit_ = true;
}

}  // namespace rcvsim
