// The golden state hash of each shipped scenario's solution run, from the committed table
// (tests/scenario/solutions/state_hashes.txt, written by tools/record-solutions).
#pragma once

#include <fstream>
#include <sstream>
#include <string>

namespace rcvsim::test {

/// The hash the solution of `name` ("breach") ends in, as hex; a marker when none is recorded.
inline std::string expectedSolutionHash(const std::string& source_dir, const std::string& name) {
  std::ifstream table(source_dir + "/tests/scenario/solutions/state_hashes.txt");
  std::string line;
  while (std::getline(table, line)) {
    std::istringstream fields(line);
    std::string scenario, hash;
    if (fields >> scenario >> hash && scenario == name) return hash;
  }
  return "(no hash recorded)";
}

}  // namespace rcvsim::test
