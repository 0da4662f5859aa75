// libFuzzer target for PNG heightmaps (loadHeightmapImage): the input is written to a scratch
// .png and loaded; it must give a heightfield or an error, never a crash, a hang, a leak or a
// blow-up of memory.
#include <cstddef>
#include <cstdint>

#include "rcvsim/world/terrain.h"
#include "scratch_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const rcvsim::Result<rcvsim::Heightfield> field = rcvsim::loadHeightmapImage(
      rcvsim::fuzz::writeScratchFile("heightmap.png", data, size), 0.5, -2.0, 6.0);
  double sum = 0;
  if (field.ok()) {
    for (const double height : field->heights) sum += height;
  } else {
    sum = double(field.describeErrors().size());
  }
  volatile double sink = sum;
  (void)sink;
  return 0;
}
