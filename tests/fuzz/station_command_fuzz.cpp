// libFuzzer target for the station's commands (parseStationCommand), what any client on the
// network may send: any bytes give a command that passes the simulation's own checks, or an
// error naming a field, never a crash, a hang or a leak.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "long_names.h"
#include "rcvsim/station/station_server.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = rcvsim::fuzz::expandRepeats(data, size);
  const rcvsim::Result<rcvsim::InstructorCommand> command =
      rcvsim::parseStationCommand(text, {"front", "rear_left", "third_person"});
  // what is taken is what the simulation and the recording accept
  if (command.ok() && !rcvsim::instructorCommandProblem(command.value()).empty()) std::abort();
  if (!command.ok() && command.errors().empty()) std::abort();
  return 0;
}
