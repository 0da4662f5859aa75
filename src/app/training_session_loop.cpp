// The training session's loop: phases (briefing, driving, paused, ended), the fixed-step clock,
// frames with the training layer over the HUD, and what the trainee chooses on its screens.
#include <SDL.h>

#include <algorithm>
#include <cstdio>
#include <thread>

#include "interrupt.h"
#include "text_entry.h"
#include "training_session.h"

namespace rcvsim {

namespace {

using Clock = std::chrono::steady_clock;

// what the operator may do while an autopilot or a replay drives: look around, pause, mute
constexpr uint32_t kViewerButtons = kButtonNextCamera | kButtonPrevCamera | kButtonToggleStats |
                                    kButtonMute | kButtonPause | kButtonQuit;
// the impulse of a hard knock on a 5.6 t vehicle: full rumble (N s)
constexpr double kRumbleImpulse = 4000.0;
// an instructor's notes on one attempt: a paragraph or two
constexpr size_t kMaxNotesBytes = 2000;

}  // namespace

void TrainingSession::run() {
  const Clock::time_point start = Clock::now();
  if (windowed_) {
    while (frame()) {
    }
    // a run ended by --seconds quits on the end screen's first frame, where ImGui has not yet
    // sized its new window: one more frame shows it, as a headless run does
    if (phase_ == SessionPhase::Ended && options_.seconds) present(true);
  } else {
    runHeadless();
  }
  screens_->timings().wall_s = std::chrono::duration<double>(Clock::now() - start).count();
}

void TrainingSession::enterPhase(SessionPhase next) {
  // the engine does not drone on under a screen; the trainee's own mute comes back after it
  if (AudioEngine* audio = screens_->audio()) {
    if (phase_ == SessionPhase::Driving) muted_before_pause_ = audio->muted();
    audio->setMuted(next == SessionPhase::Driving ? muted_before_pause_ : true);
  }
  const SessionPhase before = std::exchange(phase_, next);
  ControlInput* input = screens_->input();
  if (next != SessionPhase::Driving) {
    if (before == next) return;
    // the screen opens on its first entry, and a control held as it appears (the throttle as
    // the run ends) chooses nothing in it
    if (TrainingUi* training = screens_->training()) training->open(next);
    if (input) input->armMenu();
    return;
  }
  // the clock starts now, and keys pressed in a menu do nothing once driving
  clock_->start(Clock::now());
  if (input) input->dropPresses();
}

bool TrainingSession::frame() {
  if (review_) {
    if (review_->frame()) return true;
    window_closed_ |= review_->windowClosed();
    quit_ |= window_closed_;
    review_.reset();
    screens_->renderer()->setFreeCamera(std::nullopt);
    if (ControlInput* input = screens_->input()) input->armMenu();
    return !quit_;
  }
  pollEvents();
  quit_ |= stopRequested();
  if (quit_) return false;
  ControlInput* input = screens_->input();
  if (const TrainingUi* training = screens_->training(); training && training->typingNotes()) {
    UiInput& ui = screens_->uiInput();
    ui.confirm = std::exchange(notes_keys_.confirm, false);
    ui.back = std::exchange(notes_keys_.back, false);
  } else if (phase_ != SessionPhase::Driving && input) {
    const MenuInput menu = input->menu();
    UiInput& ui = screens_->uiInput();
    ui.up = menu.up;
    ui.down = menu.down;
    ui.confirm = menu.confirm;
    ui.back = menu.back;
  }
  if (phase_ == SessionPhase::Driving) driveByClock();
  apply(present(true));
  serveStation();
  return !quit_;
}

// what the station's clients sent, then what they see
void TrainingSession::serveStation(bool now_anyway) {
  if (!station_) return;
  for (InstructorCommand& command : station_->takeCommands())
    takeStationCommand(std::move(command));
  StationScene scene;
  scene.phase = phase_;
  scene.trainee = trainee_.trainee;
  const Exercise* exercise = trainee_.currentExercise();
  scene.exercise = exercise ? exercise->name : scenario_.name;
  scene.takes_commands = !replay_;
  if (Renderer* renderer = screens_->renderer()) {
    const std::vector<std::string>& views = renderer->viewNames();
    const int active = screens_->hud().active_view;
    if (active >= 0 && active < int(views.size())) scene.main_view = views[size_t(active)];
  }
  station_->publish(*attempt_, scene, screens_->renderer(), now_anyway);
}

// one step now, with the frame a pause held back if there is one: an order that stops or ends
// the run is recorded at the step it was given, not at the next one driven
void TrainingSession::stepNow() {
  if (!attempt_->canStep()) return;
  const ControlFrame control =
      held_control_ ? *std::exchange(held_control_, std::nullopt) : nextControl();
  stepOnce(control);
}

// an order acts on the session as the trainee's menus would, and goes into the recording
// like every other command; a replay does what was recorded, and an ended attempt takes none
void TrainingSession::takeStationCommand(InstructorCommand command) {
  if (replay_ || phase_ == SessionPhase::Ended || phase_ == SessionPhase::Loading) return;
  const InstructorOrder* order = std::get_if<InstructorOrder>(&command);
  if (!order) {
    giveCommand(command);
    return;
  }
  switch (*order) {
    case InstructorOrder::Pause:
      if (phase_ != SessionPhase::Driving) return;
      giveCommand(command);
      stepNow();
      enterPhase(SessionPhase::Paused);
      break;
    case InstructorOrder::Resume:
      if (phase_ == SessionPhase::Driving) return;
      giveCommand(command);
      enterPhase(SessionPhase::Driving);
      break;
    case InstructorOrder::ResetVehicle:
      giveCommand(command);
      break;
    case InstructorOrder::Restart:
      giveCommand(command);
      stepNow();
      restart();
      break;
    case InstructorOrder::End:
      giveCommand(command);
      stepNow();
      endAttempt(Interruption::Stopped);
      enterPhase(SessionPhase::Ended);
      quit_ |= !windowed_;
      break;
  }
}

void TrainingSession::pollEvents() {
  SDL_Event event;
  ControlInput* input = screens_->input();
  const TrainingUi* training = screens_->training();
  const bool typing = training && training->typingNotes();
  if (!typing) typed_notes_ = attempt_->notes();
  while (SDL_PollEvent(&event)) {
    if (typing && event.type != SDL_QUIT) {
      // the instructor types the notes: the keys type, Return keeps them, Escape leaves them
      const TextEntryKeys keys = typeInto(event, typed_notes_, kMaxNotesBytes);
      notes_keys_.confirm |= keys.confirm;
      notes_keys_.back |= keys.back;
      screens_->trackPointer(event);
      continue;
    }
    if (input && input->handleEvent(event)) {
      if (event.type == SDL_CONTROLLERDEVICEADDED || event.type == SDL_CONTROLLERDEVICEREMOVED)
        screens_->deviceChanged();
      continue;
    }
    window_closed_ |= event.type == SDL_QUIT;
    quit_ |= window_closed_;
    // the instructor's panel: live runs only, a replay does what was recorded
    if (event.type == SDL_KEYDOWN && event.key.keysym.scancode == SDL_SCANCODE_F2 && !replay_)
      screens_->instructorPanel().toggle();
    screens_->trackPointer(event);
  }
}

// the trainee's frame, or the driver's with the trainee's view buttons
ControlFrame TrainingSession::nextControl() {
  const double dt = attempt_->simulation().stepSeconds();
  ControlInput* input = screens_->input();
  std::optional<ControlFrame> driven = attempt_->driverFrame();
  if (!driven) return input ? input->frame(dt) : ControlFrame{};
  if (input) driven->buttons |= input->frame(dt).buttons & kViewerButtons;
  return *driven;
}

// real time: as many fixed steps as the wall clock asks for
void TrainingSession::driveByClock() {
  clock_->advance(Clock::now());
  while (attempt_->canStep() && clock_->takeStep()) {
    ControlFrame control =
        held_control_ ? *std::exchange(held_control_, std::nullopt) : nextControl();
    control.buttons |= std::exchange(pending_buttons_, 0);
    if (control.buttons & kButtonPause) {
      // the step of the press waits for the resume: a pause stops the simulation exactly
      // where it is, and the drivers are asked for each step's frame once
      control.buttons &= ~kButtonPause;
      held_control_ = control;
      enterPhase(SessionPhase::Paused);
      return;
    }
    stepOnce(control);
  }
  if (attempt_->result() != RunState::Running || attempt_->spent()) {
    enterPhase(SessionPhase::Ended);
    // a run bounded by --seconds is a scripted one: it ends with its last frame
    quit_ |= options_.seconds.has_value();
    if (attempt_->result() != RunState::Running) endAttempt(Interruption::None);
  }
}

void TrainingSession::stepOnce(const ControlFrame& control) {
  const int views = viewCount(int(scenario_.sim.vehicle.cameras.size()));
  HudState& hud = screens_->hud();
  applyHudButtons(hud, control.buttons, views);
  frame_buttons_ |= control.buttons;
  quit_ |= (control.buttons & kButtonQuit) != 0;
  attempt_->step(control, hud.active_view, std::exchange(instructor_commands_, {}));
  for (const Event& e : attempt_->stepEvents()) {
    if (!options_.quiet)
      std::printf("[t=%7.3f] %s (%s): %s\n", e.time, eventKindName(e.kind()),
                  eventSourceName(e.source), describeEvent(e, scenario_.sim).c_str());
    if (const auto* impact = e.get<ImpactData>(); impact && screens_->input())
      screens_->input()->rumble(std::clamp(impact->impulse / kRumbleImpulse, 0.25, 1.0), 150);
    frame_events_.push_back(e);
  }
}

// one view update: the sound heard since the last one, then (when rendering) a frame with the
// training layer over it; returns what the trainee chose on its screen
UiChoice TrainingSession::present(bool draw) {
  SimSnapshot snapshot = attempt_->simulation().snapshot();
  snapshot.run_state = attempt_->result();  // a criterion's abort ends the run too
  screens_->hear(snapshot, frame_events_, std::exchange(frame_buttons_, 0),
                 attempt_->simulation().time(), scenario_.sim.vehicle);
  frame_events_.clear();
  if (!draw) return UiChoice::None;
  AttemptFigures figures;
  figures.tally = attempt_->tally();
  if (phase_ == SessionPhase::Ended) {
    figures.score = attempt_->assessment().total;
    figures.report_folder = attempt_->reportFolder();
    figures.standard = standard_;
    figures.passed = passed_;
    if (next_exercise_) figures.next_exercise = next_exercise_->name;
    figures.notes = attempt_->notes();
    figures.typed_notes = typed_notes_;
  }
  std::optional<InstructorCommand> command;
  const UiChoice choice = screens_->present(phase_, snapshot, figures, &command);
  if (command) giveCommand(*command);
  return choice;
}

void TrainingSession::apply(UiChoice choice) {
  switch (choice) {
    case UiChoice::Start:
    case UiChoice::Resume:
      enterPhase(SessionPhase::Driving);
      break;
    case UiChoice::ResetVehicle:
      pending_buttons_ |= kButtonResetVehicle;  // with the next step, so it is recorded
      enterPhase(SessionPhase::Driving);
      break;
    case UiChoice::Restart:
      restart();
      break;
    case UiChoice::Review:
      startReview();
      break;
    case UiChoice::NextExercise:
      next_chosen_ = true;
      quit_ = true;
      break;
    case UiChoice::Quit:
      quit_ = true;
      break;
    case UiChoice::SaveNotes:
      saveNotes();
      break;
    case UiChoice::OpenNotes:  // the screens open them
    case UiChoice::ShowBriefing:
    case UiChoice::None:
      break;
  }
}

// with a station, in real time so that the instructor can watch, pause and steer it: frames at
// --fps, the steps the clock asks for between them
void TrainingSession::runHeadlessInRealTime() {
  const bool draws = screens_->draws();
  const auto frame = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(1.0 / options_.fps));
  Clock::time_point next = Clock::now();
  while (!quit_ && !stopRequested()) {
    serveStation();
    if (phase_ == SessionPhase::Driving) {
      clock_->advance(Clock::now());
      while (attempt_->canStep() && clock_->takeStep()) stepOnce(nextControl());
      if (attempt_->over() || attempt_->spent()) break;
    }
    present(draws);
    next += frame;
    std::this_thread::sleep_until(std::max(next, Clock::now()));
  }
  if (attempt_->result() == RunState::Running) return;
  enterPhase(SessionPhase::Ended);
  present(draws);
  present(draws);
  serveStation(true);
}

// as fast as it goes; a headless run ends with the scenario's result, or at --seconds
void TrainingSession::runHeadless() {
  if (station_) {
    runHeadlessInRealTime();
    return;
  }
  const double step_hz = scenario_.sim.step_hz;
  const auto steps_per_frame = std::max<uint64_t>(1, std::llround(step_hz / options_.fps));
  const bool draws = screens_->draws();
  // a replay runs to its recorded end even past its result, so its hash can be checked
  const auto running = [&] {
    return !attempt_->spent() && (replay_ || attempt_->result() == RunState::Running) &&
           !stopRequested();
  };
  while (running()) {
    stepOnce(nextControl());
    const uint64_t step = attempt_->simulation().stepCount();
    if (step % steps_per_frame == 0 || !running()) present(draws);
  }
  if (attempt_->result() == RunState::Running) return;
  // the result on the end screen, as a window shows it; ImGui sizes a new window on the frame
  // after the one it first appears in, so the screen is drawn twice
  enterPhase(SessionPhase::Ended);
  present(draws);
  present(draws);
}

}  // namespace rcvsim
