// Internal to src/scenario: the criteria's part of the reader.
#pragma once

#include "reader.h"

namespace rcvsim::scenario_reading {

/// Reads [[criteria]], after the vehicle (camera names) and the props and obstacles (tags).
void readCriteria(Reader& root, Scenario& s);

}  // namespace rcvsim::scenario_reading
