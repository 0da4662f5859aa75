// Voronoi fracture of a box: each cell is the box clipped by the bisector half-spaces of its
// nearest seeds. Vertices come from plane triples kept within a tight tolerance; Bullet's
// btConvexHullComputer then gives the hull (dropping interior and duplicate points) for the
// volume and centroid; its vertices are snapped back to the exact ones (see makeFragment).
#include "rcvsim/physics/fracture.h"

#include "rcvsim/core/random.h"

#include <LinearMath/btConvexHullComputer.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <numeric>

static_assert(
    sizeof(btScalar) == sizeof(double),
    "rcvsim is built against Bullet's double-precision build (pkg-config bullet-float64)");

namespace rcvsim {
namespace {

/// Half-space n·x <= d with unit n.
struct Plane {
  Vec3 n;
  double d;
};

/// Vertices of the convex polytope {x : n·x <= d for all planes}, welded.
std::vector<Vec3> polytopeVertices(const std::vector<Plane>& planes, double tol) {
  std::vector<Vec3> verts;
  const size_t m = planes.size();
  for (size_t a = 0; a < m; ++a) {
    for (size_t b = a + 1; b < m; ++b) {
      const Vec3 ab = planes[a].n.cross(planes[b].n);
      if (ab.squaredNorm() < 1e-20) continue;  // parallel planes
      for (size_t c = b + 1; c < m; ++c) {
        const double det = ab.dot(planes[c].n);
        if (std::abs(det) < 1e-12) continue;
        const Vec3 x = (planes[a].d * planes[b].n.cross(planes[c].n) +
                        planes[b].d * planes[c].n.cross(planes[a].n) + planes[c].d * ab) /
                       det;
        bool inside = true;
        for (size_t k = 0; k < m && inside; ++k) {
          if (k == a || k == b || k == c) continue;
          inside = planes[k].n.dot(x) - planes[k].d <= tol;
        }
        if (!inside) continue;
        const bool dup = std::any_of(verts.begin(), verts.end(), [&](const Vec3& v) {
          return (v - x).squaredNorm() <= tol * tol;
        });
        if (!dup) verts.push_back(x);
      }
    }
  }
  return verts;
}

/// The box's six faces as half-spaces.
std::vector<Plane> boxPlanes(const Vec3& h) {
  std::vector<Plane> planes;
  for (int axis = 0; axis < 3; ++axis) {
    planes.push_back({Vec3::Unit(axis), h[axis]});
    planes.push_back({-Vec3::Unit(axis), h[axis]});
  }
  return planes;
}

/// Cell of seed i against the seeds listed in `others`.
std::vector<Vec3> cellVertices(const std::vector<Vec3>& seeds, size_t i,
                               const std::vector<size_t>& others, const Vec3& h, double tol) {
  std::vector<Plane> planes = boxPlanes(h);
  for (size_t j : others) {
    const Vec3 diff = seeds[j] - seeds[i];
    const double len = diff.norm();
    if (len <= 0.0) continue;  // coincident seeds: no bisector
    const Vec3 n = diff / len;
    planes.push_back({n, n.dot(0.5 * (seeds[i] + seeds[j]))});
  }
  return polytopeVertices(planes, tol);
}

/// Hull of `verts` through btConvexHullComputer; false when it is degenerate.
bool makeFragment(const std::vector<Vec3>& verts, Fragment& out) {
  if (verts.size() < 4) return false;
  std::vector<double> coords;
  coords.reserve(verts.size() * 3);
  for (const Vec3& v : verts) coords.insert(coords.end(), {v.x(), v.y(), v.z()});
  btConvexHullComputer hull;
  hull.compute(coords.data(), 3 * static_cast<int>(sizeof(double)), static_cast<int>(verts.size()),
               0.0, 0.0);
  if (hull.vertices.size() < 4 || hull.faces.size() < 4) return false;

  // btConvexHullComputer works on integer coordinates (about 1/10216 of the extent per axis)
  // and returns its vertices quantized to that grid: errors of 1e-4 of the volume, enough to
  // make neighbouring fragments overlap. Keep its topology, but snap each hull vertex back to
  // the exact input vertex it came from.
  std::vector<Vec3> hv(hull.vertices.size());
  Vec3 ref = Vec3::Zero();
  for (int k = 0; k < hull.vertices.size(); ++k) {
    const Vec3 q(hull.vertices[k].x(), hull.vertices[k].y(), hull.vertices[k].z());
    const auto nearest =
        std::min_element(verts.begin(), verts.end(), [&](const Vec3& a, const Vec3& b) {
          return (a - q).squaredNorm() < (b - q).squaredNorm();
        });
    hv[k] = *nearest;
    ref += hv[k];
  }
  ref /= static_cast<double>(hv.size());

  // Sum of tetrahedra (ref, face fan triangle); faces are counter-clockwise from outside.
  double volume = 0.0;
  Vec3 moment = Vec3::Zero();
  for (int f = 0; f < hull.faces.size(); ++f) {
    const btConvexHullComputer::Edge* edge = &hull.edges[hull.faces[f]];
    const int v0 = edge->getSourceVertex();
    int v1 = edge->getTargetVertex();
    edge = edge->getNextEdgeOfFace();
    int v2 = edge->getTargetVertex();
    while (v2 != v0) {
      const Vec3 a = hv[v0] - ref, b = hv[v1] - ref, c = hv[v2] - ref;
      const double vol = a.dot(b.cross(c)) / 6.0;
      volume += vol;
      moment += vol * (a + b + c) / 4.0;
      v1 = v2;
      edge = edge->getNextEdgeOfFace();
      v2 = edge->getTargetVertex();
    }
  }
  if (volume < 0.0) {  // orientation convention guard
    volume = -volume;
    moment = -moment;
  }
  if (!(volume > 0.0)) return false;
  out.centroid = ref + moment / volume;
  out.volume = volume;
  out.points.clear();
  out.points.reserve(hv.size());
  for (const Vec3& v : hv) out.points.push_back(v - out.centroid);
  return true;
}

}  // namespace

std::vector<Fragment> fractureBox(const Vec3& half_extents, const FractureSettings& settings) {
  const Vec3 h = half_extents.cwiseAbs();
  const size_t n = static_cast<size_t>(std::max(settings.pieces, 1));
  const double tol = settings.weld_tolerance > 0.0 ? settings.weld_tolerance : 1e-9;

  SplitMix64 rng(settings.seed);
  std::vector<Vec3> seeds(n);
  for (Vec3& s : seeds) {
    for (int axis = 0; axis < 3; ++axis) s[axis] = (2.0 * rng.uniform() - 1.0) * h[axis];
  }

  const size_t k = std::clamp<size_t>(static_cast<size_t>(std::max(settings.neighbours, 1)), 1,
                                      n > 1 ? n - 1 : 1);
  std::vector<Fragment> fragments;
  fragments.reserve(n);
  std::vector<size_t> order(n);
  std::vector<double> dist2(n);
  for (size_t i = 0; i < n; ++i) {
    // Neighbours by distance (ties by index, so the order is deterministic).
    std::vector<size_t> others;
    if (n > 1) {
      for (size_t j = 0; j < n; ++j) dist2[j] = (seeds[j] - seeds[i]).squaredNorm();
      std::iota(order.begin(), order.end(), size_t{0});
      std::swap(order[i], order.back());  // the seed itself never counts as a neighbour
      std::sort(order.begin(), order.end() - 1, [&](size_t a, size_t b) {
        return dist2[a] < dist2[b] || (dist2[a] == dist2[b] && a < b);
      });
      others.assign(order.begin(), order.begin() + k);
    }

    std::vector<Vec3> verts = cellVertices(seeds, i, others, h, tol);
    if (k < n - 1) {
      // Voronoi safety check. The K-cell contains the true cell; a seed at distance d from
      // the own seed can only cut it where a vertex is at least d/2 from the own seed. With R
      // the largest vertex distance, the cell is exact when R < d_K / 2; otherwise redo it with
      // every seed closer than 2R, which gives the same cell as using all seeds.
      double r2 = 0.0;
      for (const Vec3& v : verts) r2 = std::max(r2, (v - seeds[i]).squaredNorm());
      if (r2 >= 0.25 * dist2[order[k - 1]]) {
        size_t m = k;
        while (m < n - 1 && dist2[order[m]] < 4.0 * r2) ++m;
        others.assign(order.begin(), order.begin() + m);
        verts = cellVertices(seeds, i, others, h, tol);
      }
    }

    Fragment frag;
    if (makeFragment(verts, frag)) fragments.push_back(std::move(frag));
  }
  return fragments;
}

}  // namespace rcvsim
