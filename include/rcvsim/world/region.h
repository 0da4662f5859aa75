// Areas on the ground that objectives and criteria name: a circle, a turned rectangle, a
// polygon, or a lane (a path with a width). Plain geometry in the ground plane.
#pragma once

#include <vector>

#include "rcvsim/core/math.h"

namespace rcvsim {

/// A point on the ground (x east, y north, m).
using GroundPoint = Eigen::Vector2d;

/// A region on the ground.
struct Region {
  /// Which shape the region has.
  enum class Shape : uint8_t { Circle, Rectangle, Polygon, Lane };
  Shape shape = Shape::Circle;      ///< its shape
  GroundPoint centre = {0, 0};      ///< circle and rectangle centre
  double radius = 3.0;              ///< circle radius (m)
  double length = 0.0;              ///< rectangle extent along its heading (m)
  double width = 0.0;               ///< rectangle extent across its heading; a lane's width (m)
  double yaw_deg = 0.0;             ///< rectangle heading, counter-clockwise from east (deg)
  std::vector<GroundPoint> points;  ///< polygon corners in order, or a lane's path

  /// Whether a ground point lies inside (a lane: within half its width of the path).
  bool contains(const GroundPoint& p) const;
  /// Distance from a point to the region: 0 inside, else to its nearest edge (m).
  double distanceTo(const GroundPoint& p) const;
  /// For a lane, how far the point is from the path (m); for the others, distanceTo.
  double offPath(const GroundPoint& p) const;
  /// For a lane, whether the point is within half its width of the path's first (last) point.
  bool atLaneStart(const GroundPoint& p) const;
  bool atLaneEnd(const GroundPoint& p) const;
  /// The point a view aims at: the centre, a polygon's average corner, or a lane's end.
  GroundPoint anchor() const;
  /// The outline as a closed ring of points (circles with `segments` of them); a lane's outline
  /// runs out along one side and back along the other.
  std::vector<GroundPoint> outline(int segments = 48) const;
};

/// A circle region.
Region circleRegion(double x, double y, double radius);

}  // namespace rcvsim
