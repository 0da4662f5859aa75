// A scenario's expert run: a good recording shipped beside it (experts/<file stem>.rec), which
// reports compare a trainee's path and time with. tools/record-solutions writes them.
#pragma once

#include <optional>
#include <string>

#include "rcvsim/scenario/scenario.h"
#include "rcvsim/sim/assessment.h"

namespace rcvsim {

/// The scenario's file name ("breach.toml"), also for a scenario a recording carries (read as
/// "run.rec#breach.toml").
std::string scenarioFileName(const Scenario& scenario);
/// The expert run's length from its recording's header (s); 0 when there is none or it is not
/// a recording of this scenario as it is now (a warning says so). The expert is looked for
/// beside the scenario; for a scenario a recording carried (whose folder is the recording's own)
/// also among the shipped scenarios' experts, where it is used only if it is of this scenario.
double expertTime(const Scenario& scenario);
/// The expert's path: as its recording keeps it, or, in a recording without one, the recording
/// replayed on the scenario with the chassis sampled as an Assessor samples; none when
/// expertTime is 0.
std::optional<ExpertPath> expertPath(const Scenario& scenario);

}  // namespace rcvsim
