#include "rcvsim/world/region.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rcvsim {

namespace {

double segmentDistance(const GroundPoint& p, const GroundPoint& a, const GroundPoint& b) {
  const GroundPoint ab = b - a;
  const double t =
      ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

// distance to a polyline (closed: the last corner joins the first)
double polylineDistance(const GroundPoint& p, const std::vector<GroundPoint>& points, bool closed) {
  double best = std::numeric_limits<double>::infinity();
  const size_t n = points.size();
  if (n == 1) return (points[0] - p).norm();
  for (size_t i = 0; i + 1 < n + (closed ? 1 : 0); ++i)
    best = std::min(best, segmentDistance(p, points[i], points[(i + 1) % n]));
  return best;
}

// even-odd rule
bool insidePolygon(const GroundPoint& p, const std::vector<GroundPoint>& points) {
  bool inside = false;
  for (size_t i = 0, j = points.size() - 1; i < points.size(); j = i++) {
    const GroundPoint& a = points[i];
    const GroundPoint& b = points[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

std::vector<GroundPoint> rectangleCorners(const Region& r) {
  const double a = r.yaw_deg * M_PI / 180;
  const GroundPoint along(std::cos(a), std::sin(a)), across(-std::sin(a), std::cos(a));
  const GroundPoint l = 0.5 * r.length * along, w = 0.5 * r.width * across;
  return {r.centre - l - w, r.centre + l - w, r.centre + l + w, r.centre - l + w};
}

}  // namespace

Region circleRegion(double x, double y, double radius) {
  Region r;
  r.centre = {x, y};
  r.radius = radius;
  return r;
}

bool Region::contains(const GroundPoint& p) const {
  switch (shape) {
    case Shape::Circle:
      return (p - centre).norm() <= radius;
    case Shape::Rectangle:
      return insidePolygon(p, rectangleCorners(*this));
    case Shape::Polygon:
      return points.size() >= 3 && insidePolygon(p, points);
    case Shape::Lane:
      return !points.empty() && polylineDistance(p, points, false) <= 0.5 * width;
  }
  return false;
}

double Region::distanceTo(const GroundPoint& p) const {
  if (contains(p)) return 0.0;
  switch (shape) {
    case Shape::Circle:
      return (p - centre).norm() - radius;
    case Shape::Rectangle:
      return polylineDistance(p, rectangleCorners(*this), true);
    case Shape::Polygon:
      return points.empty() ? 0.0 : polylineDistance(p, points, true);
    case Shape::Lane:
      return points.empty() ? 0.0 : polylineDistance(p, points, false) - 0.5 * width;
  }
  return 0.0;
}

double Region::offPath(const GroundPoint& p) const {
  if (shape == Shape::Lane && !points.empty()) return polylineDistance(p, points, false);
  return distanceTo(p);
}

bool Region::atLaneStart(const GroundPoint& p) const {
  return !points.empty() && (p - points.front()).norm() <= 0.5 * width;
}

bool Region::atLaneEnd(const GroundPoint& p) const {
  return !points.empty() && (p - points.back()).norm() <= 0.5 * width;
}

GroundPoint Region::anchor() const {
  if (shape == Shape::Lane && !points.empty()) return points.back();
  if (shape == Shape::Polygon && !points.empty()) {
    GroundPoint sum(0, 0);
    for (const GroundPoint& q : points) sum += q;
    return sum / double(points.size());
  }
  return centre;
}

std::vector<GroundPoint> Region::outline(int segments) const {
  switch (shape) {
    case Shape::Circle: {
      std::vector<GroundPoint> ring;
      for (int i = 0; i < segments; ++i) {
        const double a = 2 * M_PI * i / segments;
        ring.push_back(centre + radius * GroundPoint(std::cos(a), std::sin(a)));
      }
      return ring;
    }
    case Shape::Rectangle:
      return rectangleCorners(*this);
    case Shape::Polygon:
      return points;
    case Shape::Lane: {
      // each path point pushed out to either side along the path's normal there
      std::vector<GroundPoint> left, right;
      for (size_t i = 0; i < points.size(); ++i) {
        const GroundPoint dir =
            (points[std::min(i + 1, points.size() - 1)] - points[i == 0 ? 0 : i - 1]).normalized();
        const GroundPoint normal(-dir.y(), dir.x());
        left.push_back(points[i] + 0.5 * width * normal);
        right.push_back(points[i] - 0.5 * width * normal);
      }
      left.insert(left.end(), right.rbegin(), right.rend());
      return left;
    }
  }
  return {};
}

}  // namespace rcvsim
