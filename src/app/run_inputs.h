// The files a run reads, loaded and checked as a run loads them: `--check` and a run share these
// functions, so what one refuses the other refuses, with the same message.
#pragma once

#include <string>

#include "app_paths.h"
#include "options.h"
#include "rcvsim/core/result.h"
#include "rcvsim/records/course.h"
#include "rcvsim/scenario/scenario.h"

namespace rcvsim {

/// What a run refuses in a loaded scenario before it builds anything: the simulation's own
/// checks (validateSimulationDef), what building it would cost (buildCostErrors), and each model
/// its props name, loaded as the renderer loads it (a bad model is an error, never a box).
Status checkRunScenario(const Scenario& scenario);

/// The scenario a new run runs: `options`' scenario file (the default one when none), with the
/// vehicle file it names or `options`' over it and the options' seed and step rate, checked by
/// checkRunScenario. `vehicle_text` gets the vehicle file as it was read, for the recording.
Result<Scenario> loadRunScenario(const AppOptions& options, const AppPaths& paths,
                                 std::string& vehicle_text);

/// A course a run takes its exercises from, with every exercise's scenario loaded and checked
/// as a run of it would (loadRunScenario): a course is refused whole, before any exercise runs.
Result<Course> loadRunCourse(const std::string& path, const AppPaths& paths);

}  // namespace rcvsim
