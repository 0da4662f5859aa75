// Internal to src/scenario: the objectives' part of the reader.
#pragma once

#include "reader.h"

namespace rcvsim::scenario_reading {

/// Reads [[objectives]], after the props and obstacles (their names are checked against them).
void readObjectives(Reader& root, Scenario& s);
/// Reads a zone table: {x, y, radius}, {x, y, length, width, yaw_deg} or {points = [[x, y]...]}.
Region readZone(Reader& z);
/// The scenario-file name of an objective kind.
const char* objectiveKindNameOf(ObjectiveKind kind);

}  // namespace rcvsim::scenario_reading
