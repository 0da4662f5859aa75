// The assessment of a run: metrics sampled every step from the simulation's events and state
// (never from the views), the criteria scored against them, and the time series a report plots.
// The same steps give the same numbers, live or replayed from a recording.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "rcvsim/core/control_frame.h"
#include "rcvsim/core/event.h"
#include "rcvsim/core/math.h"
#include "rcvsim/core/snapshot.h"
#include "rcvsim/core/tilt.h"
#include "rcvsim/scenario/criteria.h"
#include "rcvsim/scenario/simulation_def.h"

namespace rcvsim {

class Simulation;

/// A good run's path, to compare a trainee's with.
struct ExpertPath {
  std::string file;                     ///< the recording it came from
  double time_s = 0.0;                  ///< how long it took (s)
  std::vector<Eigen::Vector2d> points;  ///< the chassis on the ground, sampled in time
};

/// One collision as it counts: impacts on the same thing within 5 m and 5 s of the last one
/// merged into it, as CARLA's ScenarioRunner counts them.
struct Collision {
  double time = 0.0;              ///< its first impact (s)
  double last_time = 0.0;         ///< its latest impact (s)
  Vec3 position;                  ///< where the latest impact was
  std::string target;             ///< what was hit: a prop's or obstacle's name, "terrain", "tree"
  std::vector<std::string> tags;  ///< the tags of what was hit
  double impulse = 0.0;           ///< the hardest of its impacts (N s)
};

/// Every metric of a run.
struct RunMetrics {
  double time_s = 0, distance_m = 0, max_speed_mps = 0, mean_speed_mps = 0;
  std::vector<Collision> collisions;  ///< impacts, merged, the lanes' apparatus apart
  int apparatus_contacts = 0;  ///< hard contacts with a test lane's own obstacles (not impacts)
  int light = 0, moderate = 0, severe = 0;  ///< collisions by the impulse bands
  double max_tilt_deg = 0, tilt_warning_s = 0, lane_deviation_m = 0, expert_deviation_m = 0;
  double idle_s = 0, rope_over_tension_s = 0;  ///< see Metric (s)
  int steering_reversals = 0, gear_changes = 0, handbrake_uses = 0, broken_not_target = 0;
  int resets = 0, camera_switches = 0;         ///< see Metric
  int guard_resets = 0;                        ///< the stability guard's resets (not scored)
  std::vector<double> camera_time_s;           ///< by view index (s)
  double objectives_met_pct = 0;               ///< see Metric (%)
  int repetitions = 0, repetition_faults = 0;  ///< see Metric
  double repetition_time_s = 0;                ///< see Metric (s)
};

/// How one criterion scored.
struct CriterionResult {
  CriterionDef def;     ///< the criterion
  double actual = 0.0;  ///< the run's value
  double score = 0.0;   ///< 0..100
  std::string why;      ///< "2 impacts (success 0, acceptable 2)"
};

/// The run's samples for plots, every `dt_s`.
struct RunSeries {
  double dt_s = 0.1;  ///< sample interval (s)
  std::vector<double> t, x, y, speed_mps, throttle, steering, roll_deg, pitch_deg;  ///< samples
  std::vector<int> camera;  ///< the view on the main screen, by index
};

/// The whole assessment.
struct Assessment {
  RunMetrics metrics;                         ///< every metric
  std::vector<CriterionResult> criteria;      ///< each criterion scored
  double total = 0.0;                         ///< the weighted mean of the criteria (0..100)
  std::vector<std::optional<double>> skills;  ///< by Skill; none where no criterion counts
  std::vector<std::string> lines;             ///< the score explained, a line per criterion
  std::string abort;                          ///< the criterion that ended the run, if one did
  RunTally tally;                             ///< the run's totals, from the metrics
  RunSeries series;                           ///< samples for plots
  std::vector<Event> events;                  ///< every event of the run
  std::optional<ExpertPath> expert;           ///< the expert's path it was compared with
};

/// The value in `m` that criterion `c` scores (its tag or view applied), or for a band the
/// seconds outside it, `band_seconds`; `views` names the views by index.
double metricValue(const RunMetrics& m, const CriterionDef& c, double band_seconds,
                   const std::vector<std::string>& views);
/// The score of `actual` against `c` (0..100).
double scoreOf(const CriterionDef& c, double actual);

/// Follows a run step by step and assesses it.
class Assessor {
 public:
  /// An assessor for a run of `def`, on `criteria` (empty: the defaults for `def` and the
  /// expert's time, 0 when there is no expert). `def` must outlive it.
  Assessor(const SimulationDef& def, std::vector<CriterionDef> criteria, double expert_time_s = 0);

  /// Takes in the step `sim` just took with `control`, `view` on the main screen.
  void observe(const Simulation& sim, const ControlFrame& control, int view);
  /// The criterion whose abort value the run reached, if any: the run should end.
  const CriterionDef* aborted() const { return aborted_; }
  /// The samples taken so far.
  const RunSeries& series() const { return series_; }
  /// The assessment so far, with the objectives as `sim` has them now, against the expert's
  /// path when given.
  Assessment assess(const Simulation& sim, const ExpertPath* expert = nullptr) const;
  /// The criteria it scores.
  const std::vector<CriterionDef>& criteria() const { return criteria_; }

 private:
  void takeEvents(const Simulation& sim);
  void countImpact(const Event& e, const ImpactData& impact, const Simulation& sim);
  void sample(const Simulation& sim, const ControlFrame& control, int view, const Tilt& tilt);

  const SimulationDef& def_;
  std::vector<CriterionDef> criteria_;
  std::vector<std::string> view_names_;
  double rope_limit_;  ///< the pull rope_over_tension_s counts above (N)
  RunMetrics m_;
  RunSeries series_;
  std::vector<Event> events_;
  std::vector<double> band_seconds_;  ///< by criterion
  std::vector<bool> lane_entered_;    ///< by objective
  std::vector<bool> apparatus_;       ///< by obstacle: part of a test lane, crossed on purpose
  const CriterionDef* aborted_ = nullptr;
  int last_view_ = -1;
  int steering_side_ = 0;  ///< -1, 0 or 1: the side the steering was last held to
  double next_sample_ = 0.0;
};

}  // namespace rcvsim
