// A level heightfield for the physics tests, which stand below the world's terrain generators.
#pragma once

#include "rcvsim/core/heightfield.h"

namespace rcvsim::test {

inline Heightfield flatGround(int columns, int rows, double spacing) {
  Heightfield field;
  field.columns = columns;
  field.rows = rows;
  field.spacing = spacing;
  field.heights.assign(size_t(columns) * rows, 0.0);
  return field;
}

}  // namespace rcvsim::test
