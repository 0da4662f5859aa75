// Planted for the include-direction test: the app may include every module.
#include "rcvsim/audio/audio_engine.h"
#include "rcvsim/physics/physics_world.h"
#include "rcvsim/render/renderer.h"
#include "rcvsim/sim/simulation.h"
