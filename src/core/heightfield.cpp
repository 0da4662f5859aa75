#include "rcvsim/core/heightfield.h"

#include <algorithm>

namespace rcvsim {

double Heightfield::heightAt(double x, double y) const {
  const double u = std::clamp((x - minX()) / spacing, 0.0, double(columns - 1));
  const double v = std::clamp((y - minY()) / spacing, 0.0, double(rows - 1));
  const int c = std::min(int(u), columns - 2), r = std::min(int(v), rows - 2);
  const double tu = u - c, tv = v - r;
  const double h0 = at(c, r) + (at(c + 1, r) - at(c, r)) * tu;
  const double h1 = at(c, r + 1) + (at(c + 1, r + 1) - at(c, r + 1)) * tu;
  return h0 + (h1 - h0) * tv;
}

std::pair<double, double> Heightfield::range() const {
  auto [lo, hi] = std::minmax_element(heights.begin(), heights.end());
  return {*lo, *hi};
}

}  // namespace rcvsim
