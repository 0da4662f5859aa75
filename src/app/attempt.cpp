#include "attempt.h"

#include "expert.h"

namespace rcvsim {

const char* attemptResultName(RunState state, Interruption interruption) {
  if (state != RunState::Running) return runStateName(state);
  return interruption == Interruption::Abandoned ? "abandoned" : "stopped";
}

Result<std::unique_ptr<Autopilot>> makeDriver(const std::string& autopilot,
                                              const Recording* replay) {
  if (replay) return std::unique_ptr<Autopilot>(new ReplayAutopilot(*replay));
  if (autopilot.empty()) return std::unique_ptr<Autopilot>();  // the trainee drives
  if (autopilot == "flipflop") return std::unique_ptr<Autopilot>(new FlipFlopAutopilot());
  if (autopilot == "none") return std::unique_ptr<Autopilot>(new IdleAutopilot());
  Result<ScriptedAutopilot> script = ScriptedAutopilot::load(autopilot.substr(7));
  if (!script) return script.errors();
  return std::unique_ptr<Autopilot>(new ScriptedAutopilot(std::move(script).value()));
}

int startView(const Scenario& scenario) {
  const auto& cameras = scenario.sim.vehicle.cameras;
  for (size_t i = 0; i < cameras.size(); ++i)
    if (cameras[i].name == scenario.cameras.active) return int(i);
  return HudState{}.active_view;
}

Result<std::unique_ptr<Attempt>> Attempt::create(const AttemptPlan& plan, int number,
                                                 const BuildProgress& progress) {
  std::unique_ptr<Attempt> attempt(new Attempt(plan, number));
  Result<std::unique_ptr<Autopilot>> driver = makeDriver(plan.autopilot, plan.replay);
  if (!driver) return driver.errors();
  attempt->driver_ = std::move(driver).value();
  Result<std::unique_ptr<Simulation>> sim = Simulation::create(plan.scenario->sim, progress);
  if (!sim) {
    std::vector<Error> errors = sim.errors();
    locateInScenario(errors, *plan.scenario);
    return errors;
  }
  attempt->sim_ = std::move(sim).value();
  attempt->assessor_ =
      std::make_unique<Assessor>(attempt->sim_->def(), plan.scenario->criteria, plan.expert_time_s);
  attempt->recording_ = plan.header;
  return attempt;
}

std::optional<ControlFrame> Attempt::driverFrame() {
  if (!driver_) return std::nullopt;
  return driver_->next(sim_->time());
}

ControlFrame Attempt::stepDriven(HudState& hud) {
  const ControlFrame control = driverFrame().value_or(ControlFrame{});
  applyHudButtons(hud, control.buttons, viewCount(int(plan_.scenario->sim.vehicle.cameras.size())));
  step(control, hud.active_view);
  return control;
}

void Attempt::step(const ControlFrame& control, int view, std::vector<InstructorCommand> commands) {
  // the instructor's commands, live or replayed, take effect with this step and are kept
  if (driver_)
    commands.insert(commands.end(), driver_->commands().begin(), driver_->commands().end());
  for (const InstructorCommand& command : commands) {
    sim_->command(command);
    recording_.commands.push_back({recording_.frame_count, command});
  }
  recording_.append(control);  // every attempt keeps its controls: its report carries them
  sim_->step(control);
  assessor_->observe(*sim_, control, view);
  events_.insert(events_.end(), sim_->events().begin(), sim_->events().end());
}

RunState Attempt::result() const {
  const RunState state = sim_->runState();
  return state == RunState::Running && assessor_->aborted() ? RunState::Failure : state;
}

void Attempt::interrupt(Interruption how) {
  if (interruption_ == Interruption::None && result() == RunState::Running) interruption_ = how;
}

// the expert's path is read from its recording (or replayed): worked out again only when the run
// moved on
const Assessment& Attempt::assessment() const {
  if (!assessment_ || assessed_at_ != sim_->stepCount()) {
    const std::optional<ExpertPath> expert =
        plan_.expert_time_s > 0 ? expertPath(*plan_.scenario) : std::nullopt;
    assessment_ = assessor_->assess(*sim_, expert ? &*expert : nullptr);
    assessed_at_ = sim_->stepCount();
  }
  return *assessment_;
}

Recording Attempt::recording() const {
  Recording r = recording_;
  r.final_hash = sim_->stateHash();
  const RunSeries& samples = assessor_->series();
  for (size_t i = 0; i < samples.x.size(); ++i) r.path.emplace_back(samples.x[i], samples.y[i]);
  return r;
}

}  // namespace rcvsim
