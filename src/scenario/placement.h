// Internal to src/scenario: checks of where things are put, once the whole file is read: the
// spawn, props, obstacles and zones on the terrain, and nothing standing inside anything else.
#pragma once

#include <string>
#include <vector>

#include "rcvsim/core/result.h"
#include "rcvsim/scenario/scenario.h"

namespace rcvsim {

/// Appends one error per misplaced entry, located at the entry in `source`.
void checkPlacement(const Scenario& scenario, const std::string& source,
                    std::vector<Error>& errors);

}  // namespace rcvsim
