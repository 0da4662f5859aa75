// fractureBox: the fragments tile the box (volume, overlap, gaps), are convex and deterministic.
// Point-in-hull uses supporting planes found from the points alone (no Bullet), so the check is
// independent of the implementation's hull.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "rcvsim/physics/fracture.h"

namespace rcvsim {
namespace {

struct Plane {
  Vec3 n;
  double d;
};

/// Every plane through three of the points that has all points on its inner side (within
/// 1e-9): each is a valid half-space of the hull, and the hull's face planes are among them.
std::vector<Plane> supportingPlanes(const std::vector<Vec3>& pts) {
  std::vector<Plane> planes;
  const size_t m = pts.size();
  for (size_t a = 0; a < m; ++a) {
    for (size_t b = a + 1; b < m; ++b) {
      for (size_t c = b + 1; c < m; ++c) {
        Vec3 n = (pts[b] - pts[a]).cross(pts[c] - pts[a]);
        const double len = n.norm();
        if (len < 1e-12) continue;
        n /= len;
        double d = n.dot(pts[a]);
        bool pos = false, neg = false;
        for (const Vec3& p : pts) {
          const double s = n.dot(p) - d;
          pos |= s > 1e-9;
          neg |= s < -1e-9;
        }
        if (pos && neg) continue;
        if (pos) {
          n = -n;
          d = -d;
        }
        bool dup = false;
        for (const Plane& q : planes) dup |= (q.n - n).norm() < 1e-9 && std::abs(q.d - d) < 1e-9;
        if (!dup) planes.push_back({n, d});
      }
    }
  }
  return planes;
}

uint64_t splitmix(uint64_t& s) {
  uint64_t z = (s += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
double uniform(uint64_t& s) {
  return static_cast<double>(splitmix(s) >> 11) * 0x1.0p-53;
}

double totalVolume(const std::vector<Fragment>& frags) {
  double v = 0.0;
  for (const Fragment& f : frags) v += f.volume;
  return v;
}

void expectVolumeMatches(const Vec3& h, int pieces) {
  FractureSettings s;
  s.pieces = pieces;
  const auto frags = fractureBox(h, s);
  EXPECT_EQ(frags.size(), static_cast<size_t>(pieces));
  const double box = 8.0 * h.prod();
  EXPECT_NEAR(totalVolume(frags), box, 1e-3 * box);
}

TEST(Fracture, WallVolumesSumToBox) {
  expectVolumeMatches(Vec3(1.0, 1.0, 0.05), 50);
}
TEST(Fracture, CubeVolumesSumToBox) {
  expectVolumeMatches(Vec3(0.5, 0.5, 0.5), 24);
}

void expectNoOverlap(const Vec3& h, int pieces) {
  FractureSettings s;
  s.pieces = pieces;
  const auto frags = fractureBox(h, s);
  ASSERT_FALSE(frags.empty());
  std::vector<std::vector<Plane>> planes;
  for (const Fragment& f : frags) {
    std::vector<Vec3> world;
    for (const Vec3& p : f.points) world.push_back(p + f.centroid);
    planes.push_back(supportingPlanes(world));
    ASSERT_GE(planes.back().size(), 4u);
  }
  const int samples = 20000;
  int in_two = 0, in_none = 0, ambiguous = 0;
  uint64_t rng = 12345;
  for (int k = 0; k < samples; ++k) {
    Vec3 p;
    for (int axis = 0; axis < 3; ++axis) p[axis] = (2.0 * uniform(rng) - 1.0) * h[axis];
    int inside = 0;
    bool near_face = false;
    for (const auto& cell : planes) {
      bool in = true;
      for (const Plane& q : cell) {
        const double s_dist = q.n.dot(p) - q.d;
        if (std::abs(s_dist) < 1e-6) near_face = true;
        if (s_dist > 1e-9) {
          in = false;
          break;
        }
      }
      inside += in;
    }
    if (near_face) {
      ++ambiguous;
      continue;
    }
    in_two += inside >= 2;
    in_none += inside == 0;
  }
  EXPECT_LE(in_two, samples * 5 / 10000) << "samples in two or more fragments";
  EXPECT_LE(in_none, samples * 5 / 10000) << "samples in no fragment";
  EXPECT_LT(ambiguous, samples / 100);
}

TEST(Fracture, WallFragmentsDoNotOverlap) {
  expectNoOverlap(Vec3(1.0, 1.0, 0.05), 50);
}
TEST(Fracture, CubeFragmentsDoNotOverlap) {
  expectNoOverlap(Vec3(0.5, 0.5, 0.5), 24);
}

bool identical(const std::vector<Fragment>& a, const std::vector<Fragment>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i].volume != b[i].volume || a[i].centroid != b[i].centroid || a[i].points != b[i].points)
      return false;
  }
  return true;
}

TEST(Fracture, SameSeedIdenticalDifferentSeedDifferent) {
  const Vec3 h(1.0, 1.0, 0.05);
  FractureSettings s;
  s.pieces = 50;
  s.seed = 7;
  const auto a = fractureBox(h, s);
  const auto b = fractureBox(h, s);
  EXPECT_TRUE(identical(a, b));
  s.seed = 8;
  const auto c = fractureBox(h, s);
  EXPECT_FALSE(identical(a, c));
}

void expectWellFormed(const Vec3& h, int pieces) {
  FractureSettings s;
  s.pieces = pieces;
  const auto frags = fractureBox(h, s);
  ASSERT_EQ(frags.size(), static_cast<size_t>(pieces));
  for (const Fragment& f : frags) {
    ASSERT_GE(f.points.size(), 4u);
    EXPECT_GT(f.volume, 0.0);
    // Some four points span a tetrahedron of non-negligible volume.
    double best = 0.0;
    const auto& p = f.points;
    for (size_t b = 1; b < p.size(); ++b)
      for (size_t c = b + 1; c < p.size(); ++c)
        for (size_t d = c + 1; d < p.size(); ++d)
          best = std::max(best, std::abs((p[b] - p[0]).dot((p[c] - p[0]).cross(p[d] - p[0]))));
    EXPECT_GT(best, 1e-12);
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_LE(std::abs(f.centroid[axis]), h[axis]);
    }
    // Points relative to centroid: every hull vertex lies in the box.
    for (const Vec3& q : f.points) {
      const Vec3 w = q + f.centroid;
      for (int axis = 0; axis < 3; ++axis) EXPECT_LE(std::abs(w[axis]), h[axis] + 1e-6);
    }
  }
}

TEST(Fracture, FragmentsWellFormedWall) {
  expectWellFormed(Vec3(1.0, 1.0, 0.05), 50);
}
TEST(Fracture, FragmentsWellFormedCube) {
  expectWellFormed(Vec3(0.5, 0.5, 0.5), 24);
}

TEST(Fracture, FewNeighboursStillExact) {
  // With K = 2 the safety check must fall back to all seeds for most cells.
  const Vec3 h(0.5, 0.5, 0.5);
  FractureSettings few;
  few.pieces = 24;
  few.neighbours = 2;
  FractureSettings all = few;
  all.neighbours = 1000;
  const auto a = fractureBox(h, few);
  const auto b = fractureBox(h, all);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i].volume, b[i].volume, 1e-9);
  EXPECT_NEAR(totalVolume(a), 1.0, 1e-3);
}

TEST(Fracture, TilingIsExactNotQuantized) {
  // btConvexHullComputer quantizes its output to ~1/10216 of the extent (1e-4 of the volume);
  // the fragments use the exact vertices, so the sum holds to rounding.
  for (const Vec3& h : {Vec3(1.0, 1.0, 0.05), Vec3(0.5, 0.5, 0.5)}) {
    FractureSettings s;
    s.pieces = 50;
    const double box = 8.0 * h.prod();
    EXPECT_NEAR(totalVolume(fractureBox(h, s)), box, 1e-9 * box);
  }
}

TEST(Fracture, NearNeighboursMatchAllSeedsOnWall) {
  const Vec3 h(1.0, 1.0, 0.05);
  FractureSettings near;
  near.pieces = 50;
  FractureSettings all = near;
  all.neighbours = 49;
  const auto a = fractureBox(h, near);
  const auto b = fractureBox(h, all);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(a[i].volume, b[i].volume, 1e-12);
    EXPECT_LT((a[i].centroid - b[i].centroid).norm(), 1e-9);
  }
}

TEST(Fracture, SinglePieceIsTheBox) {
  FractureSettings s;
  s.pieces = 1;
  const auto frags = fractureBox(Vec3(1.0, 0.5, 0.25), s);
  ASSERT_EQ(frags.size(), 1u);
  EXPECT_NEAR(frags[0].volume, 1.0, 1e-12);
  EXPECT_EQ(frags[0].points.size(), 8u);
  EXPECT_LT(frags[0].centroid.norm(), 1e-12);
}

}  // namespace
}  // namespace rcvsim
