// A regular grid of terrain heights: the ground of every world, as the physics, the renderer
// and the world builders all see it.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

namespace rcvsim {

/// Heights on a grid of columns (x) by rows (y), centred on the world origin.
struct Heightfield {
  int columns = 0;              ///< samples along x
  int rows = 0;                 ///< samples along y
  double spacing = 1.0;         ///< distance between samples (m)
  std::vector<double> heights;  ///< row-major: heights[row * columns + column] (m)

  double width() const { return spacing * (columns - 1); }  ///< extent along x (m)
  double depth() const { return spacing * (rows - 1); }     ///< extent along y (m)
  double minX() const { return -0.5 * width(); }            ///< x of column 0
  double minY() const { return -0.5 * depth(); }            ///< y of row 0
  /// The sample at a grid point.
  double at(int column, int row) const { return heights[std::size_t(row) * columns + column]; }
  /// Height at a world point, bilinear between samples; clamped at the edges.
  double heightAt(double x, double y) const;
  /// Lowest and highest sample.
  std::pair<double, double> range() const;
  /// Whether a world point lies over the grid (its edges included).
  bool contains(double x, double y) const {
    return x >= minX() && x <= -minX() && y >= minY() && y <= -minY();
  }
};

}  // namespace rcvsim
