// Small geometry kit for the asset generator: vectors, flat-shaded primitives and solids.
// Everything here is authored in the simulator frame (x forward, y left, z up, metres);
// the glTF writer converts to Y-up when it writes the file.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

namespace rcvsim::assetgen {

constexpr double kPi = 3.14159265358979323846;

inline double deg(double degrees) {
  return degrees * kPi / 180.0;
}

struct V3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

inline V3 operator+(V3 a, V3 b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline V3 operator-(V3 a, V3 b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline V3 operator-(V3 a) {
  return {-a.x, -a.y, -a.z};
}
inline V3 operator*(V3 a, double s) {
  return {a.x * s, a.y * s, a.z * s};
}
inline V3 operator*(double s, V3 a) {
  return a * s;
}
inline double dot(V3 a, V3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline V3 cross(V3 a, V3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double length(V3 a) {
  return std::sqrt(dot(a, a));
}
inline V3 normalize(V3 a) {
  const double l = length(a);
  return l > 0.0 ? a * (1.0 / l) : V3{};
}

using UV = std::array<double, 2>;

/// Row-major 3x3 rotation (or any linear map).
struct M3 {
  std::array<double, 9> m = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  V3 operator*(V3 v) const {
    return {m[0] * v.x + m[1] * v.y + m[2] * v.z, m[3] * v.x + m[4] * v.y + m[5] * v.z,
            m[6] * v.x + m[7] * v.y + m[8] * v.z};
  }
};

/// Rotation by `angle` radians about the unit axis `axis` (right-handed).
M3 rotation(V3 axis, double angle);
/// Rotation matrix for a unit quaternion (x, y, z, w).
M3 rotation(const std::array<double, 4>& q);
/// Quaternion (x, y, z, w) for a rotation by `angle` radians about `axis`.
std::array<double, 4> quatAxisAngle(V3 axis, double angle);

/// One glTF primitive: flat-shaded triangles with one material.
struct Prim {
  int material = 0;
  std::vector<V3> pos;
  std::vector<V3> nrm;
  std::vector<UV> uv;
  std::vector<uint32_t> idx;

  std::size_t vertexCount() const { return pos.size(); }
  std::size_t triangleCount() const { return idx.size() / 3; }
};

/// Adds a convex planar polygon (any winding); it is wound so that its normal points along
/// `outward`. Texture coordinates are a planar projection in metres on the dominant axis.
void addFace(Prim& p, std::vector<V3> poly, V3 outward);
/// As addFace, with explicit texture coordinates (one per corner).
void addFaceUV(Prim& p, std::vector<V3> poly, std::vector<UV> uvs, V3 outward);
/// Adds one polygon as given (counter-clockwise seen from the side it faces), both sides
/// if `two_sided` is set (a second copy with reversed winding and normal).
void addFaceAsIs(Prim& p, const std::vector<V3>& poly, bool two_sided);

/// Axis-aligned box.
void box(Prim& p, V3 centre, V3 half);
/// Box from its minimum and maximum corners.
void boxMinMax(Prim& p, V3 lo, V3 hi);
/// Box with arbitrary orthonormal axes `ax`, `ay`, `az` and half sizes along them.
void orientedBox(Prim& p, V3 centre, V3 ax, V3 ay, V3 az, V3 half);
/// Square-section beam from `a` to `b`; `w` across (perpendicular to `up`), `h` along `up`.
void beam(Prim& p, V3 a, V3 b, double w, double h, V3 up);
/// Prism: the convex planar polygon `base` swept by `offset`, both ends capped.
void extrude(Prim& p, const std::vector<V3>& base, V3 offset);
/// Prism from a convex profile in the xz plane (pairs x, z) between y0 and y1.
void prismY(Prim& p, const std::vector<UV>& xz, double y0, double y1);
/// Prism from a convex profile in the yz plane (pairs y, z) between x0 and x1.
void prismX(Prim& p, const std::vector<UV>& yz, double x0, double x1);
/// Frustum (cylinder, cone) from p0 (radius r0) to p1 (radius r1) with `sides` sides; a zero
/// radius makes that end a point. `phase` turns the polygon about the axis (radians).
void frustum(Prim& p, V3 p0, V3 p1, double r0, double r1, int sides, bool cap0, bool cap1,
             double phase = 0.0);
/// Solid between two convex polygons with the same number of corners (corner i to corner i);
/// non-planar side quads are split into two triangles.
void loft(Prim& p, const std::vector<V3>& ring0, const std::vector<V3>& ring1, bool cap0,
          bool cap1);
/// Rectangle of half sizes (hx, hy) centred on (cx, cy) at height z, as a loft ring.
std::vector<V3> rectRing(double cx, double cy, double hx, double hy, double z);
/// Subdivided icosahedron, scaled by `radii`; `radial(unit_dir, vertex_index)` scales each
/// vertex's distance (1 = sphere). Each vertex is then passed through `post` if given.
void icosphere(Prim& p, V3 centre, V3 radii, int subdivisions,
               const std::function<double(V3, int)>& radial = {},
               const std::function<V3(V3)>& post = {});

/// Applies `r` then `t` to everything added to `p` from vertex `first` on.
void transform(Prim& p, const M3& r, V3 t, std::size_t first = 0);
/// Recomputes every face normal from the triangles (after a non-rigid change of positions).
void recomputeNormals(Prim& p);

/// Deterministic hash of an integer to [-1, 1].
double hashSigned(uint64_t key);

}  // namespace rcvsim::assetgen
