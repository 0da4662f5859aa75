#include "geometry.h"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <utility>

namespace rcvsim::assetgen {

M3 rotation(V3 axis, double angle) {
  const V3 a = normalize(axis);
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  const double t = 1.0 - c;
  M3 r;
  r.m = {t * a.x * a.x + c,       t * a.x * a.y - s * a.z, t * a.x * a.z + s * a.y,
         t * a.x * a.y + s * a.z, t * a.y * a.y + c,       t * a.y * a.z - s * a.x,
         t * a.x * a.z - s * a.y, t * a.y * a.z + s * a.x, t * a.z * a.z + c};
  return r;
}

M3 rotation(const std::array<double, 4>& q) {
  const double x = q[0], y = q[1], z = q[2], w = q[3];
  M3 r;
  r.m = {1 - 2 * (y * y + z * z), 2 * (x * y - z * w),     2 * (x * z + y * w),
         2 * (x * y + z * w),     1 - 2 * (x * x + z * z), 2 * (y * z - x * w),
         2 * (x * z - y * w),     2 * (y * z + x * w),     1 - 2 * (x * x + y * y)};
  return r;
}

std::array<double, 4> quatAxisAngle(V3 axis, double angle) {
  const V3 a = normalize(axis);
  const double s = std::sin(angle / 2.0);
  return {a.x * s, a.y * s, a.z * s, std::cos(angle / 2.0)};
}

namespace {

// Newell's method: normal of a planar polygon, counter-clockwise = right-hand rule.
V3 newell(const std::vector<V3>& poly) {
  V3 n;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const V3& a = poly[i];
    const V3& b = poly[(i + 1) % poly.size()];
    n.x += (a.y - b.y) * (a.z + b.z);
    n.y += (a.z - b.z) * (a.x + b.x);
    n.z += (a.x - b.x) * (a.y + b.y);
  }
  return normalize(n);
}

UV project(V3 p, V3 n) {
  const double ax = std::abs(n.x), ay = std::abs(n.y), az = std::abs(n.z);
  if (ax >= ay && ax >= az) return {n.x > 0 ? p.y : -p.y, p.z};
  if (ay >= az) return {n.y > 0 ? -p.x : p.x, p.z};
  return {p.x, n.z > 0 ? p.y : -p.y};
}

void emit(Prim& p, const std::vector<V3>& poly, const std::vector<UV>& uvs, V3 n) {
  const auto base = static_cast<uint32_t>(p.pos.size());
  for (std::size_t i = 0; i < poly.size(); ++i) {
    p.pos.push_back(poly[i]);
    p.nrm.push_back(n);
    p.uv.push_back(uvs[i]);
  }
  for (uint32_t i = 1; i + 1 < poly.size(); ++i) {
    p.idx.push_back(base);
    p.idx.push_back(base + i);
    p.idx.push_back(base + i + 1);
  }
}

V3 centroid(const std::vector<V3>& pts) {
  V3 c;
  for (const V3& q : pts) c = c + q;
  return c * (1.0 / static_cast<double>(pts.size()));
}

void basis(V3 axis, V3& u, V3& v) {
  const V3 helper = std::abs(axis.z) < 0.9 ? V3{0, 0, 1} : V3{1, 0, 0};
  u = normalize(cross(helper, axis));
  v = cross(axis, u);
}

}  // namespace

void addFaceUV(Prim& p, std::vector<V3> poly, std::vector<UV> uvs, V3 outward) {
  if (poly.size() < 3 || uvs.size() != poly.size()) throw std::logic_error("bad polygon");
  V3 n = newell(poly);
  if (length(n) == 0.0) throw std::logic_error("degenerate polygon");
  if (dot(n, outward) < 0.0) {
    std::reverse(poly.begin(), poly.end());
    std::reverse(uvs.begin(), uvs.end());
    n = -n;
  }
  emit(p, poly, uvs, n);
}

void addFace(Prim& p, std::vector<V3> poly, V3 outward) {
  V3 n = newell(poly);
  if (dot(n, outward) < 0.0) n = -n;
  std::vector<UV> uvs;
  uvs.reserve(poly.size());
  for (const V3& q : poly) uvs.push_back(project(q, n));
  addFaceUV(p, std::move(poly), std::move(uvs), outward);
}

void addFaceAsIs(Prim& p, const std::vector<V3>& poly, bool two_sided) {
  const V3 n = newell(poly);
  addFace(p, poly, n);
  if (two_sided) addFace(p, poly, -n);
}

void orientedBox(Prim& p, V3 c, V3 ax, V3 ay, V3 az, V3 h) {
  const V3 X = ax * h.x, Y = ay * h.y, Z = az * h.z;
  auto corner = [&](int sx, int sy, int sz) { return c + X * sx + Y * sy + Z * sz; };
  // each face: its outward axis and two in-plane axes
  const std::array<std::pair<V3, int>, 6> dirs = {
      {{X, 0}, {-X, 0}, {Y, 1}, {-Y, 1}, {Z, 2}, {-Z, 2}}};
  for (int f = 0; f < 6; ++f) {
    const int axis = dirs[f].second;
    const int s = (f % 2 == 0) ? 1 : -1;
    std::vector<V3> q;
    for (auto [a, b] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
      if (axis == 0) q.push_back(corner(s, a, b));
      if (axis == 1) q.push_back(corner(a, s, b));
      if (axis == 2) q.push_back(corner(a, b, s));
    }
    addFace(p, q, dirs[f].first);
  }
}

void box(Prim& p, V3 centre, V3 half) {
  orientedBox(p, centre, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, half);
}

void boxMinMax(Prim& p, V3 lo, V3 hi) {
  box(p, (lo + hi) * 0.5, (hi - lo) * 0.5);
}

void beam(Prim& p, V3 a, V3 b, double w, double h, V3 up) {
  const V3 ax = normalize(b - a);
  const V3 ay = normalize(cross(up, ax));
  const V3 az = cross(ax, ay);
  orientedBox(p, (a + b) * 0.5, ax, ay, az, {length(b - a) / 2.0, w / 2.0, h / 2.0});
}

void extrude(Prim& p, const std::vector<V3>& base, V3 offset) {
  const std::size_t n = base.size();
  const V3 n0 = newell(base);
  // convexity check: every corner turns the same way
  for (std::size_t i = 0; i < n; ++i) {
    const V3 e0 = base[(i + 1) % n] - base[i];
    const V3 e1 = base[(i + 2) % n] - base[(i + 1) % n];
    if (dot(cross(e0, e1), n0) < -1e-12) throw std::logic_error("extrude: profile not convex");
  }
  const V3 centre = centroid(base) + offset * 0.5;
  std::vector<V3> top;
  for (const V3& q : base) top.push_back(q + offset);
  addFace(p, base, centroid(base) - centre);
  addFace(p, top, centroid(top) - centre);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    std::vector<V3> q = {base[i], base[j], top[j], top[i]};
    addFace(p, q, centroid(q) - centre);
  }
}

void prismY(Prim& p, const std::vector<UV>& xz, double y0, double y1) {
  std::vector<V3> base;
  for (const UV& q : xz) base.push_back({q[0], y0, q[1]});
  extrude(p, base, {0, y1 - y0, 0});
}

void prismX(Prim& p, const std::vector<UV>& yz, double x0, double x1) {
  std::vector<V3> base;
  for (const UV& q : yz) base.push_back({x0, q[0], q[1]});
  extrude(p, base, {x1 - x0, 0, 0});
}

void frustum(Prim& p, V3 p0, V3 p1, double r0, double r1, int sides, bool cap0, bool cap1,
             double phase) {
  const V3 axis = normalize(p1 - p0);
  V3 u, v;
  basis(axis, u, v);
  auto dir = [&](double a) { return u * std::cos(a) + v * std::sin(a); };
  std::vector<V3> ring0, ring1;
  for (int i = 0; i < sides; ++i) {
    const double a = phase + 2.0 * kPi * i / sides;
    ring0.push_back(p0 + dir(a) * r0);
    ring1.push_back(p1 + dir(a) * r1);
  }
  for (int i = 0; i < sides; ++i) {
    const int j = (i + 1) % sides;
    const V3 out = dir(phase + 2.0 * kPi * (i + 0.5) / sides);
    std::vector<V3> q;
    if (r0 > 0.0) {
      q.push_back(ring0[i]);
      q.push_back(ring0[j]);
    } else {
      q.push_back(p0);
    }
    if (r1 > 0.0) {
      q.push_back(ring1[j]);
      q.push_back(ring1[i]);
    } else {
      q.push_back(p1);
    }
    addFace(p, q, out);
  }
  if (cap0 && r0 > 0.0) addFace(p, ring0, -axis);
  if (cap1 && r1 > 0.0) addFace(p, ring1, axis);
}

void loft(Prim& p, const std::vector<V3>& ring0, const std::vector<V3>& ring1, bool cap0,
          bool cap1) {
  if (ring0.size() != ring1.size() || ring0.size() < 3) throw std::logic_error("loft: rings");
  const V3 c0 = centroid(ring0), c1 = centroid(ring1);
  const V3 centre = (c0 + c1) * 0.5;
  const std::size_t n = ring0.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    const std::vector<V3> q = {ring0[i], ring0[j], ring1[j], ring1[i]};
    const V3 nq = newell(q);
    double off = 0.0;
    for (const V3& v : q) off = std::max(off, std::abs(dot(v - q[0], nq)));
    const V3 out = centroid(q) - centre;
    if (off < 1e-9) {
      addFace(p, q, out);
    } else {
      addFace(p, {q[0], q[1], q[2]}, out);
      addFace(p, {q[0], q[2], q[3]}, out);
    }
  }
  if (cap0) addFace(p, ring0, c0 - c1);
  if (cap1) addFace(p, ring1, c1 - c0);
}

std::vector<V3> rectRing(double cx, double cy, double hx, double hy, double z) {
  return {
      {cx - hx, cy - hy, z}, {cx + hx, cy - hy, z}, {cx + hx, cy + hy, z}, {cx - hx, cy + hy, z}};
}

void icosphere(Prim& p, V3 centre, V3 radii, int subdivisions,
               const std::function<double(V3, int)>& radial, const std::function<V3(V3)>& post) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<V3> verts = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                           {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                           {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (V3& q : verts) q = normalize(q);
  std::vector<std::array<int, 3>> faces = {
      {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      verts.push_back(normalize(verts[a] + verts[b]));
      const int id = static_cast<int>(verts.size()) - 1;
      mid.emplace(key, id);
      return id;
    };
    std::vector<std::array<int, 3>> next;
    for (const auto& f : faces) {
      const int a = midpoint(f[0], f[1]);
      const int b = midpoint(f[1], f[2]);
      const int c = midpoint(f[2], f[0]);
      next.push_back({f[0], a, c});
      next.push_back({f[1], b, a});
      next.push_back({f[2], c, b});
      next.push_back({a, b, c});
    }
    faces = std::move(next);
  }
  std::vector<V3> placed;
  for (std::size_t i = 0; i < verts.size(); ++i) {
    const V3 d = verts[i];
    const double r = radial ? radial(d, static_cast<int>(i)) : 1.0;
    V3 q = centre + V3{d.x * radii.x, d.y * radii.y, d.z * radii.z} * r;
    if (post) q = post(q);
    placed.push_back(q);
  }
  for (const auto& f : faces) {
    std::vector<V3> tri = {placed[f[0]], placed[f[1]], placed[f[2]]};
    // outward: the face's direction on the unit sphere, which survives lumps and flattening
    addFace(p, tri, verts[f[0]] + verts[f[1]] + verts[f[2]]);
  }
}

void transform(Prim& p, const M3& r, V3 t, std::size_t first) {
  for (std::size_t i = first; i < p.pos.size(); ++i) {
    p.pos[i] = r * p.pos[i] + t;
    p.nrm[i] = normalize(r * p.nrm[i]);
  }
}

void recomputeNormals(Prim& p) {
  for (std::size_t i = 0; i + 2 < p.idx.size(); i += 3) {
    const V3 a = p.pos[p.idx[i]], b = p.pos[p.idx[i + 1]], c = p.pos[p.idx[i + 2]];
    const V3 n = normalize(cross(b - a, c - a));
    if (length(n) == 0.0) continue;
    for (int k = 0; k < 3; ++k) p.nrm[p.idx[i + k]] = n;
  }
}

double hashSigned(uint64_t key) {
  // splitmix64
  uint64_t z = key + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) / static_cast<double>(1ull << 53) * 2.0 - 1.0;
}

}  // namespace rcvsim::assetgen
