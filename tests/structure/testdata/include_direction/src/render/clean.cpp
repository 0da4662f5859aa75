// Planted for the include-direction test: nothing here may be flagged.
#include "rcvsim/hud/hud.h"
#include "rcvsim/render/renderer.h"
#include "rcvsim/vehicle/vehicle_settings.h"
#include "rcvsim/world/terrain.h"
#include "view.h"

// #include "rcvsim/physics/physics_world.h"
/* #include "rcvsim/sim/simulation.h" */
/*
#include "rcvsim/audio/audio_engine.h"
*/
const char* kIncludeExample = R"x(
#include "rcvsim/sim/simulation.h"
)x";
