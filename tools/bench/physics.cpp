// rcvsim-bench physics: microseconds per 1/240 s step, the rig alone on the default terrain and
// the rig driving through 300 loose convex debris pieces.
#include <chrono>
#include <cstdio>
#include <fstream>

#include "bench_util.h"
#include "benches.h"
#include "rcvsim/sim/autopilot.h"
#include "rcvsim/sim/simulation.h"
#include "rcvsim/vehicle/tracked_vehicle.h"

namespace rcvsim::bench {

namespace {

struct StepTiming {
  double median_us = 0;
  double p90_us = 0;
  int awake_at_end = 0;
  int bodies = 0;
};

// steps `warmup` then `seconds` of simulated time and times every step on its own
StepTiming timeRun(const SimulationDef& def, Autopilot& driver, double warmup, double seconds) {
  auto sim = Simulation::create(def);
  Simulation& s = *sim.value();
  while (s.time() < warmup) s.step(driver.next(s.time()));
  std::vector<double> samples;
  while (s.time() < warmup + seconds) {
    const ControlFrame control = driver.next(s.time());
    const auto start = std::chrono::steady_clock::now();
    s.step(control);
    samples.push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
            .count());
  }
  StepTiming timing;
  timing.median_us = median(samples);
  std::sort(samples.begin(), samples.end());
  timing.p90_us = samples[samples.size() * 9 / 10];
  timing.awake_at_end = s.physics().awakeBodyCount();
  timing.bodies = s.physics().bodyCount();
  return timing;
}

}  // namespace

int runPhysicsBench(int argc, char** argv) {
  Flags flags(argc, argv, 2);
  if (!flags.check({"json", "seconds", "repeats", "debris"})) return 2;
  const double seconds = flags.number("seconds", 8);
  const int repeats = int(flags.number("repeats", 5));
  const int debris = int(flags.number("debris", 300));

  SimulationDef alone;
  alone.world = defaultWorld();
  alone.world.debris.clear();
  // through the pile: straight ahead into 300 pieces heaped 6-10 m in front of the spawn
  SimulationDef piled = alone;
  DebrisFieldDef pile;
  pile.count = debris;
  pile.centre = Vec3(9, 0, 0);
  pile.radius = 2.5;
  piled.world.debris.push_back(pile);

  std::vector<double> alone_us, piled_us;
  StepTiming last_alone, last_piled;
  // interleaved so both cases see the same machine load
  for (int r = 0; r < repeats; ++r) {
    FlipFlopAutopilot flipflop;
    last_alone = timeRun(alone, flipflop, 1.0, seconds);
    ScriptedAutopilot straight({ScriptCommand{0.0, 1.0f, 0.0f, {}, {}, 0}});
    last_piled = timeRun(piled, straight, 1.0, seconds);
    alone_us.push_back(last_alone.median_us);
    piled_us.push_back(last_piled.median_us);
    std::printf(
        "repeat %d: rig alone %.1f us (p90 %.1f), rig + %d debris %.1f us (p90 %.1f, %d of %d "
        "bodies awake)\n",
        r + 1, last_alone.median_us, last_alone.p90_us, debris, last_piled.median_us,
        last_piled.p90_us, last_piled.awake_at_end, last_piled.bodies);
    std::fflush(stdout);
  }
  const double alone_median = median(alone_us), piled_median = median(piled_us);
  if (flags.has("json")) {
    std::ofstream json(flags.text("json"));
    json << "{\n  \"rig_alone_us\": " << alone_median << ",\n  \"rig_debris" << debris
         << "_us\": " << piled_median << ",\n  \"repeats\": " << repeats
         << ",\n  \"seconds_per_repeat\": " << seconds << "\n}\n";
    if (!json) return std::fprintf(stderr, "cannot write %s\n", flags.text("json").c_str()), 1;
  }
  std::printf("\nmicroseconds per 1/240 s step, median of %d runs of %.0f s:\n", repeats, seconds);
  std::printf("%-24s %10s %10s %14s\n", "case", "median_us", "target_us", "x real time");
  std::printf("%-24s %10.1f %10d %14.1f\n", "rig alone", alone_median, 50,
              1e6 / 240 / alone_median);
  std::printf("%-24s %10.1f %10d %14.1f\n", ("rig + " + std::to_string(debris) + " debris").c_str(),
              piled_median, 1000, 1e6 / 240 / piled_median);
  return 0;
}

}  // namespace rcvsim::bench
