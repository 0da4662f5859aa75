// Planted for the include-direction test: core is the bottom layer and sees only itself.
#pragma once

#include "rcvsim/core/math.h"
#include "rcvsim/world/terrain.h"
