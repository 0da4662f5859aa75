// Planted for the include-direction test: the angle-bracket form is checked too.
#include <rcvsim/core/math.h>
#include <rcvsim/sim/simulation.h>
