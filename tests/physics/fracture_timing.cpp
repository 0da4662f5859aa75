// Prints how long fractureBox takes for 50 cells of a 2 x 2 x 0.1 m wall (median of 5 runs).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "rcvsim/physics/fracture.h"

int main() {
  rcvsim::FractureSettings settings;
  settings.pieces = 50;
  std::vector<double> ms;
  size_t count = 0;
  for (int run = 0; run < 5; ++run) {
    settings.seed = 1 + run;
    const auto t0 = std::chrono::steady_clock::now();
    const auto frags = rcvsim::fractureBox(rcvsim::Vec3(1.0, 1.0, 0.05), settings);
    const auto t1 = std::chrono::steady_clock::now();
    count = frags.size();
    ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  std::printf("fractureBox 2x2x0.1 wall, %zu cells, K=%d: median %.3f ms (min %.3f, max %.3f)\n",
              count, settings.neighbours, ms[2], ms[0], ms[4]);
  return 0;
}
