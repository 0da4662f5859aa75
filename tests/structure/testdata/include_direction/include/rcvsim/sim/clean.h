// Planted for the include-direction test: sim may include everything below it.
#pragma once

#include "rcvsim/core/math.h"
#include "rcvsim/physics/physics_world.h"
#include "rcvsim/scenario/scenario.h"
#include "rcvsim/sim/snapshot.h"
#include "rcvsim/vehicle/tracked_vehicle.h"
#include "rcvsim/world/terrain.h"
