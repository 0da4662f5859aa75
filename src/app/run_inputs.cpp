#include "run_inputs.h"

#include <set>

#include "rcvsim/core/files.h"
#include "rcvsim/core/quote.h"
#include "rcvsim/render/model.h"
#include "rcvsim/sim/build_cost.h"
#include "rcvsim/sim/simulation.h"

namespace rcvsim {

Status checkRunScenario(const Scenario& scenario) {
  std::vector<Error> errors = validateSimulationDef(scenario.sim);
  for (Error& e : buildCostErrors(estimateBuildCost(scenario))) errors.push_back(std::move(e));
  locateInScenario(errors, scenario);
  std::set<std::string> loaded;  // a model many props share is read once
  for (const PropDef& p : scenario.sim.props) {
    if (p.mesh.empty() || !loaded.insert(p.mesh).second) continue;
    Result<ModelData> model = loadModel(p.mesh);
    if (!model)
      for (Error e : model.errors()) {
        e.message = "prop " + quote(p.name) + ": " + e.message;
        errors.push_back(std::move(e));
      }
  }
  if (!errors.empty()) return errors;
  return Ok{};
}

Result<Scenario> loadRunScenario(const AppOptions& options, const AppPaths& paths,
                                 std::string& vehicle_text) {
  const std::string path =
      options.scenario_path.empty() ? paths.defaultScenario() : options.scenario_path;
  Result<Scenario> scenario = loadScenario(path, paths.assets);
  if (!scenario) return scenario.errors();
  const std::string vehicle_path =
      options.vehicle_path.empty() ? scenario->vehicle_path : options.vehicle_path;
  Result<std::string> text = readFileLimited(vehicle_path, kMaxVehicleFileBytes, "vehicle file");
  if (!text) return text.errors();
  Result<TrackedVehicleSettings> vehicle = parseVehicleSettings(text.value(), vehicle_path);
  if (!vehicle) return vehicle.errors();
  vehicle_text = std::move(text).value();
  scenario->sim.vehicle = vehicle.value();
  if (options.seed) scenario->sim.seed = *options.seed;
  if (options.step_hz) scenario->sim.step_hz = *options.step_hz;
  if (Status checked = checkRunScenario(scenario.value()); !checked) return checked.errors();
  return scenario;
}

Result<Course> loadRunCourse(const std::string& path, const AppPaths& paths) {
  Result<Course> course = loadCourse(path);
  if (!course) return course.errors();
  std::vector<Error> errors;
  for (const Exercise* e : course->exercises()) {
    AppOptions options;
    options.scenario_path = e->scenario;
    std::string vehicle_text;
    if (Result<Scenario> s = loadRunScenario(options, paths, vehicle_text); !s)
      errors.insert(errors.end(), s.errors().begin(), s.errors().end());
  }
  if (!errors.empty()) return errors;
  return course;
}

}  // namespace rcvsim
