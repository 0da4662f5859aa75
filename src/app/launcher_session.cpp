#include "launcher_session.h"

#include <SDL.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "editor_session.h"
#include "interrupt.h"
#include "rcvsim/core/log.h"
#include "rcvsim/render/ui_layer.h"
#include "run_inputs.h"
#include "text_entry.h"
#include "training_session.h"

namespace rcvsim {

namespace {

namespace fs = std::filesystem;

// a typed name is at most this long, as the records take it
constexpr size_t kMaxTypedBytes = 64;
// the launcher waits this long between frames: it shows menus, it need not spin (ms)
constexpr int kFrameMs = 16;

std::string detailOf(const ExerciseProgress& p) {
  char text[96] = "";
  if (p.state == ExerciseState::Locked) {
    return "pass " + prerequisitesText(*p.exercise) + " first";
  }
  if (p.best_score)
    std::snprintf(text, sizeof text, "best %.0f, %d attempt%s", *p.best_score, p.attempts,
                  p.attempts == 1 ? "" : "s");
  else
    std::snprintf(text, sizeof text, "not tried yet");
  std::string detail = text;
  if (p.exercise->max_attempts > 0)
    detail += "; " + std::to_string(p.exercise->max_attempts) + " attempts allowed";
  return detail;
}

}  // namespace

Result<std::unique_ptr<LauncherSession>> LauncherSession::create(const AppOptions& options,
                                                                 const AppPaths& paths) {
  std::unique_ptr<LauncherSession> s(new LauncherSession(options, paths));
  Result<std::optional<InputConfig>> bindings = windowBindings(options, paths, true);
  if (!bindings) return bindings.errors();
  s->bindings_ = bindings.value();
  s->bindings_file_ = options.bindings_path.value_or(paths.assets + "/input/bindings.toml");
  Result<std::shared_ptr<RecordStore>> records = openAppRecords(options);
  if (!records) return records.errors();
  s->records_ = std::move(records).value();
  const std::vector<std::string> course_files = options.course_path
                                                    ? std::vector<std::string>{*options.course_path}
                                                    : tomlFilesIn(paths.courses);
  for (const std::string& file : course_files) {
    Result<Course> course = loadRunCourse(file, paths);
    if (!course) return course.errors();
    s->courses_.push_back(std::make_shared<const Course>(std::move(course).value()));
  }
  std::vector<std::string> scenarios = tomlFilesIn(paths.scenarios);
  const std::vector<std::string> lanes = tomlFilesIn(paths.scenarios + "/proving_ground");
  scenarios.insert(scenarios.end(), lanes.begin(), lanes.end());
  for (const std::string& file : scenarios) {
    Result<Scenario> scenario = loadScenario(file, paths.assets);
    if (!scenario) continue;  // a run of it would say why; free practice offers what runs
    s->scenarios_.push_back({scenario->name, fs::path(file).filename().string()});
    s->scenario_files_.push_back(file);
  }
  Result<LauncherSettings> settings = loadSettings(settingsPath());
  if (settings) {
    s->settings_ = settings.value();
  } else {
    logWarning("the settings are not read, the defaults are used: " + settings.describeErrors());
  }
  // the settings' window, unless the command line asked for another size
  AppOptions window = options;
  if (options.width == AppOptions{}.width && options.height == AppOptions{}.height)
    window.width = s->settings_.width, window.height = s->settings_.height;
  window.volume = s->settings_.volume;
  window.mute = s->settings_.mute || options.mute;
  if (options.quality == AppOptions{}.quality)
    window.quality = renderQualityOf(s->settings_.quality).value_or(RenderQuality::High);
  s->options_ = window;
  Result<Display> display = openDisplay(s->options_, paths, true, s->bindings_, "rcvsim");
  if (!display) return display.errors();
  s->display_ = std::move(display).value();
  s->display_.launcher = true;
  s->readRecords();
  if (!options.trainee.empty()) s->signIn(options.trainee);
  std::printf("launcher     records in %s, %zu course(s), %zu scenarios\n",
              s->records_->where().c_str(), s->courses_.size(), s->scenarios_.size());
  std::fflush(stdout);
  return s;
}

LauncherSession::~LauncherSession() {
  // an exercise's screens and the editor hold the window: they go first
  exercise_.reset();
  editor_.reset();
}

void LauncherSession::run() {
  // an exercise keeps its own pace; the launcher's screens need no more than this
  while (frame())
    if (!exercise_) SDL_Delay(kFrameMs);
}

// the editor on `scenario` in the launcher's window; back to the launcher when it closes
void LauncherSession::startEditor(const std::string& scenario) {
  AppOptions options = options_;
  options.edit_path = scenario;
  Result<std::unique_ptr<EditorSession>> made = EditorSession::create(options, paths_, &display_);
  if (made) {
    editor_ = std::move(made).value();
    return;
  }
  message_ = made.describeErrors();
  logWarning(message_);
  // a scenario that does not load leaves the window with the launcher
  if (!display_.context) quit_ = true;
}

void LauncherSession::endEditor() {
  editor_->finish(paths_);
  quit_ |= editor_->windowClosed() || stopRequested();
  display_ = editor_->release();
  editor_.reset();
  SDL_SetWindowTitle(SDL_GL_GetCurrentWindow(), "rcvsim");
  if (display_.input) display_.input->armMenu();
  ui_.open(trainee_.empty() ? LauncherUi::Screen::SignIn : LauncherUi::Screen::Home);
}

int LauncherSession::finish(const AppPaths&) {
  quit_ = true;
  if (exercise_) endExercise();  // a signal stopped it: kept as stopped
  if (editor_) endEditor();
  std::printf("launcher     %d attempt%s recorded\n", attempts_, attempts_ == 1 ? "" : "s");
  return kExitSuccess;
}

std::vector<AttemptRecord> LauncherSession::attemptsOf(const std::string& trainee) const {
  Result<std::vector<AttemptRecord>> theirs = records_->attempts({trainee, "", "", false});
  if (!theirs) {
    logWarning(theirs.describeErrors());
    return {};
  }
  return std::move(theirs).value();
}

// the roster and where the trainee stands with each course: read from the records when they
// change (a sign-in, an exercise's end), not every frame
void LauncherSession::readRecords() {
  roster_.clear();
  if (Result<std::vector<TraineeRecord>> roster = records_->trainees())
    for (const TraineeRecord& t : roster.value()) roster_.push_back(t.name);
  courses_shown_.clear();
  if (trainee_.empty()) return;
  const std::vector<AttemptRecord> theirs = attemptsOf(trainee_);
  for (const auto& course : courses_) {
    LauncherCourse c{course->name, course->description, {}};
    // courseProgress lists the exercises module by module, as they are walked here
    const std::vector<ExerciseProgress> progress = courseProgress(*course, theirs);
    auto p = progress.begin();
    for (const CourseModule& m : course->modules)
      for (size_t i = 0; i < m.exercises.size(); ++i, ++p)
        c.exercises.push_back({p->exercise->id, p->exercise->name, m.name,
                               exerciseStateName(p->state), detailOf(*p)});
    courses_shown_.push_back(std::move(c));
  }
}

LauncherView LauncherSession::view() const {
  LauncherView v;
  v.roster = roster_;
  v.trainee = trainee_;
  v.records = records_->where();
  v.courses = courses_shown_;
  v.scenarios = scenarios_;
  v.settings = settings_;
  v.bindings = bindings_file_;
  v.typed = typed_;
  v.message = message_;
  return v;
}

void LauncherSession::pollEvents(UiInput& ui) {
  ControlInput* input = display_.input.get();
  SDL_Event event;
  while (SDL_PollEvent(&event)) {
    quit_ |= event.type == SDL_QUIT;
    trackPointer(event, display_.context.get(), options_.width, options_.height, pointer_);
    if (!ui_.typing()) {
      if (input) input->handleEvent(event);
      continue;
    }
    // typing a name: the keys type, Return adds, Escape goes back
    const TextEntryKeys keys = typeInto(event, typed_, kMaxTypedBytes);
    ui.confirm |= keys.confirm;
    ui.back |= keys.back;
  }
  if (!ui_.typing() && input) {
    const MenuInput menu = input->menu();
    ui.up = menu.up;
    ui.down = menu.down;
    ui.confirm = menu.confirm;
    ui.back = menu.back;
  }
}

bool LauncherSession::frame() {
  if (exercise_) {
    if (!exercise_->frame()) endExercise();
    return !quit_;
  }
  if (editor_) {
    if (!editor_->frame()) endEditor();
    return !quit_;
  }
  UiInput input;
  pollEvents(input);
  quit_ |= stopRequested();
  if (quit_) return false;
  input.pointer_x = pointer_.pointer_x;
  input.pointer_y = pointer_.pointer_y;
  input.pointer_down = pointer_.pointer_down;
  display_.ui->beginFrame(options_.width, options_.height, kFrameMs / 1000.0, input);
  pointerFramed(pointer_);
  const LauncherAction action = ui_.draw(view(), input, options_.width, options_.height);
  display_.ui->present(*display_.context);
  apply(action);
  return !quit_;
}

void LauncherSession::signIn(const std::string& name) {
  if (const std::string problem = traineeNameProblem(name); !problem.empty()) {
    message_ = problem;
    return;
  }
  if (Status added = records_->addTrainee(name); !added) {
    message_ = added.describeErrors();
    return;
  }
  trainee_ = name;
  message_.clear();
  typed_.clear();
  readRecords();
  ui_.open(LauncherUi::Screen::Home);
  std::printf("signed in    %s\n", name.c_str());
  std::fflush(stdout);
}

void LauncherSession::apply(const LauncherAction& action) {
  using Kind = LauncherAction::Kind;
  switch (action.kind) {
    case Kind::SignIn:
    case Kind::AddTrainee:
      signIn(action.name);
      break;
    case Kind::StartExercise: {
      const Course& course = *courses_.at(action.course);
      startExercise(&course, course.exercise(action.exercise), "");
      break;
    }
    case Kind::StartScenario:
      startExercise(nullptr, nullptr, scenario_files_.at(action.scenario));
      break;
    case Kind::EditScenario:
      startEditor(scenario_files_.at(action.scenario));
      break;
    case Kind::SignOut:
      trainee_.clear();
      message_.clear();
      readRecords();
      break;
    case Kind::SaveSettings:
      settings_ = action.settings;
      // the exercises from now on: the sound and the views; the window's size from the next start
      options_.volume = settings_.volume;
      options_.mute = settings_.mute;
      options_.quality = renderQualityOf(settings_.quality).value_or(options_.quality);
      if (Status saved = saveSettings(settingsPath(), settings_); !saved)
        message_ = saved.describeErrors();
      if (display_.input) display_.input->armMenu();
      break;
    case Kind::Quit:
      quit_ = true;
      break;
    case Kind::None:
      break;
  }
}

// the exercise (or free practice on `scenario`) in the launcher's window, on its briefing
void LauncherSession::startExercise(const Course* course, const Exercise* exercise,
                                    const std::string& scenario) {
  TraineeContext context;
  context.trainee = trainee_;
  context.records = records_;
  AppOptions options = options_;
  options.trainee = trainee_;
  if (exercise) {
    for (const auto& c : courses_)
      if (c.get() == course) context.course = c;
    context.exercise = exercise->id;
  } else {
    options.scenario_path = scenario;
  }
  exercise_course_ = course;
  Result<std::unique_ptr<TrainingSession>> made =
      TrainingSession::create(options, paths_, context, &display_);
  if (made) {
    exercise_ = std::move(made).value();
    return;
  }
  message_ = made.describeErrors();
  logWarning(message_);
  if (!display_.context) {
    // it failed after it took the window, which closed: a new one for the launcher
    Result<Display> display = openDisplay(options_, paths_, true, bindings_, "rcvsim");
    if (!display) {
      logWarning(display.describeErrors());
      quit_ = true;
      return;
    }
    display_ = std::move(display).value();
    display_.launcher = true;
  }
}

// the exercise is over: its summary, the window back, and the next exercise when the trainee
// chose it on the end screen, else the launcher
void LauncherSession::endExercise() {
  exercise_->finish(paths_);
  attempts_ += exercise_->recordedAttempts();
  const Exercise* next = exercise_->chosenNextExercise();
  quit_ |= exercise_->windowClosed() || stopRequested();
  display_ = exercise_->screens().release();
  exercise_.reset();
  if (next && !quit_) return startExercise(exercise_course_, next, "");
  SDL_SetWindowTitle(SDL_GL_GetCurrentWindow(), "rcvsim");
  if (display_.input) display_.input->armMenu();
  readRecords();
  ui_.open(LauncherUi::Screen::Home);
}

}  // namespace rcvsim
