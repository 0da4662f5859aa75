// Subcommands of rcvsim-bench.
#pragma once

namespace rcvsim::bench {

/// `rig`: the rig's design choices measured side by side.
int runRigBench(int argc, char** argv);
/// `tracks`: the track-collision experiment (sphere rig vs ray-cast vehicle, bar jamming).
int runTracksBench(int argc, char** argv);
/// `physics`: microseconds per step, rig alone and among debris.
int runPhysicsBench(int argc, char** argv);
/// `soak`: a scenario driven in laps for a long while, sampling resident memory.
int runSoak(int argc, char** argv);
/// `proving-ground`: the vehicle's data sheet measured on standard lanes.
int runProvingGround(int argc, char** argv);
/// `record-solution`: a scenario driven along a plan, written as an autopilot script.
int runRecordSolution(int argc, char** argv);

}  // namespace rcvsim::bench
