// Planted for the include-direction test: render reaches into physics, vehicle and sim.
#include "rcvsim/render/renderer.h"

#include <vector>

#include "rcvsim/core/math.h"
#include "rcvsim/physics/physics_world.h"
#include "rcvsim/vehicle/tracked_vehicle.h"
#include "rcvsim/vehicle/vehicle_settings.h"
#include "scene_batch.h"

// the spacing inside the directive is what this line tests
// clang-format off
  #  include "rcvsim/sim/simulation.h"
