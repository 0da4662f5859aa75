// Internal to src/scenario: the radio link's part of the reader.
#pragma once

#include "reader.h"

namespace rcvsim::scenario_reading {

/// Reads [link] and [[faults]], after the vehicle (fault cameras are its camera names).
void readLink(Reader& root, Scenario& s);

}  // namespace rcvsim::scenario_reading
