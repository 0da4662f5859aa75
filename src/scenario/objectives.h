// Internal to src/scenario: the objectives' part of the reader.
#pragma once

#include "reader.h"

namespace rcvsim::scenario_reading {

/// Reads [[objectives]], after the props and obstacles (their names are checked against them).
void readObjectives(Reader& root, Scenario& s);
/// The scenario-file name of an objective kind.
const char* objectiveKindNameOf(ObjectiveKind kind);

}  // namespace rcvsim::scenario_reading
