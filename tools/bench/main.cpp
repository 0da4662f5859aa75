// rcvsim-bench: benchmarks and experiments that print figures and write them to files.
#include <cstdio>
#include <cstring>

#include "benches.h"
#include "cameras.h"

namespace {

void usage() {
  std::printf(
      "usage: rcvsim-bench COMMAND [flags]\n"
      "  rig                      the rig's design choices, side by side\n"
      "  tracks  [--out DIR] [--json FILE]   track-collision experiment (paper Fig. 3)\n"
      "  physics [--json FILE] [--seconds S] [--repeats N] [--case alone|loose|heaped|walls]\n"
      "                                                   microseconds per 1/240 s step\n"
      "  cameras [--quick] [--out DIR] [--json FILE]   frame time vs cameras (paper Fig. 4)\n"
      "  proving-ground [--vehicle FILE] [--json FILE] [--lanes DIR [--out DIR] [--lanes-only]]\n"
      "                           the vehicle's data sheet, measured, and the test lanes driven\n"
      "  soak    --scenario FILE [--minutes M] [--render-minutes R]   memory over a long run\n"
      "  record-solution --scenario FILE --plan FILE --out SCRIPT   a plan driven, as a script\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    usage();
    return argc < 2 ? 2 : 0;
  }
  const char* command = argv[1];
  if (!std::strcmp(command, "rig")) return rcvsim::bench::runRigBench(argc, argv);
  if (!std::strcmp(command, "tracks")) return rcvsim::bench::runTracksBench(argc, argv);
  if (!std::strcmp(command, "physics")) return rcvsim::bench::runPhysicsBench(argc, argv);
  if (!std::strcmp(command, "cameras")) return rcvsim::bench::runCamerasBench(argc, argv);
  if (!std::strcmp(command, "soak")) return rcvsim::bench::runSoak(argc, argv);
  if (!std::strcmp(command, "proving-ground")) return rcvsim::bench::runProvingGround(argc, argv);
  if (!std::strcmp(command, "record-solution")) return rcvsim::bench::runRecordSolution(argc, argv);
  std::fprintf(stderr, "rcvsim-bench: unknown command '%s'\n", command);
  usage();
  return 2;
}
