// Props: walls, crate, barrel, rock, vegetation, the disabled car. Origin at the centre of the
// footprint on the ground, simulator frame (x = length, y = thickness, z = up).
#include <algorithm>
#include <cmath>

#include "models.h"

namespace rcvsim::assetgen {
namespace {

int pick(uint64_t a, uint64_t b, int n) {
  const double h = hashSigned(a * 7919 + b * 104729 + 17);  // [-1, 1]
  return std::min(n - 1, static_cast<int>((h + 1.0) / 2.0 * n));
}

}  // namespace

Model makeWallBrick() {
  Model m;
  m.name = "wall_brick";
  m.addMaterial({"mortar", {0.45, 0.43, 0.40, 1}, 0.0, 0.95});
  m.addMaterial({"brick_a", {0.38, 0.10, 0.05, 1}, 0.0, 0.9});
  m.addMaterial({"brick_b", {0.30, 0.08, 0.04, 1}, 0.0, 0.9});
  m.addMaterial({"brick_c", {0.45, 0.15, 0.07, 1}, 0.0, 0.9});
  const double hx = 1.0, hy = 0.1, h = 2.0;
  Prim core;
  core.material = 0;
  boxMinMax(core, {-hx, -(hy - 0.005), 0}, {hx, hy - 0.005, h});
  std::array<Prim, 3> bricks;
  for (int i = 0; i < 3; ++i) bricks[i].material = 1 + i;
  const int courses = 8;
  const double course = h / courses, length = 0.5, gap = 0.012;
  for (int c = 0; c < courses; ++c) {
    const double z0 = c * course + gap / 2, z1 = (c + 1) * course - gap / 2;
    std::vector<double> cuts = {-hx};
    for (double x = -hx + (c % 2 ? length / 2 : length); x < hx - 1e-9; x += length)
      cuts.push_back(x);
    cuts.push_back(hx);
    for (std::size_t b = 0; b + 1 < cuts.size(); ++b) {
      const double x0 = cuts[b] + gap / 2, x1 = cuts[b + 1] - gap / 2;
      for (double s : {1.0, -1.0}) {
        Prim& p = bricks[pick(c, b * 2 + (s > 0 ? 0 : 1), 3)];
        addFace(p, {{x0, s * hy, z0}, {x1, s * hy, z0}, {x1, s * hy, z1}, {x0, s * hy, z1}},
                {0, s, 0});
      }
    }
  }
  const int root = m.addNode("wall_brick", -1, {}, -1);
  m.addNode("wall", m.addMesh({"wall", {core, bricks[0], bricks[1], bricks[2]}}), {}, root);
  return m;
}

Model makeWallWood() {
  Model m;
  m.name = "wall_wood";
  m.addMaterial({"wood_seam", {0.08, 0.05, 0.025, 1}, 0.0, 0.95});
  m.addMaterial({"plank_a", {0.42, 0.27, 0.13, 1}, 0.0, 0.85});
  m.addMaterial({"plank_b", {0.36, 0.22, 0.10, 1}, 0.0, 0.85});
  m.addMaterial({"plank_c", {0.48, 0.32, 0.16, 1}, 0.0, 0.85});
  const double hx = 1.0, hy = 0.025, h = 2.0;
  Prim backing;
  backing.material = 0;
  boxMinMax(backing, {-hx + 0.002, -hy + 0.004, 0.002}, {hx - 0.002, hy - 0.004, h - 0.002});
  std::array<Prim, 3> planks;
  for (int i = 0; i < 3; ++i) planks[i].material = 1 + i;
  const int n = 10;
  const double w = 2.0 * hx / n;
  for (int i = 0; i < n; ++i) {
    const double x0 = -hx + w * i, x1 = x0 + w;
    const double in0 = i == 0 ? 0.0 : 0.003, in1 = i == n - 1 ? 0.0 : 0.003;  // outer edges flush
    boxMinMax(planks[i % 3], {x0 + in0, -hy, 0}, {x1 - in1, hy, h});
  }
  const int root = m.addNode("wall_wood", -1, {}, -1);
  m.addNode("wall", m.addMesh({"wall", {backing, planks[0], planks[1], planks[2]}}), {}, root);
  return m;
}

Model makeWallGlass() {
  Model m;
  m.name = "wall_glass";
  m.addMaterial({"frame_aluminium", {0.50, 0.52, 0.55, 1}, 0.9, 0.35});
  Material glass{"glass", {0.55, 0.72, 0.78, 0.22}, 0.0, 0.05};
  glass.blend = true;
  glass.double_sided = true;
  m.addMaterial(glass);
  const double hx = 1.0, hy = 0.01, h = 2.0, f = 0.05;
  Prim frame;
  frame.material = 0;
  boxMinMax(frame, {-hx, -hy, 0}, {hx, hy, f});
  boxMinMax(frame, {-hx, -hy, h - f}, {hx, hy, h});
  boxMinMax(frame, {-hx, -hy, f}, {-hx + f, hy, h - f});
  boxMinMax(frame, {hx - f, -hy, f}, {hx, hy, h - f});
  Prim pane;
  pane.material = 1;
  boxMinMax(pane, {-hx + f, -0.004, f}, {hx - f, 0.004, h - f});
  const int root = m.addNode("wall_glass", -1, {}, -1);
  m.addNode("frame", m.addMesh({"frame", {frame}}), {}, root);
  m.addNode("glass", m.addMesh({"glass", {pane}}), {}, root);
  return m;
}

Model makeCrate() {
  Model m;
  m.name = "crate";
  m.addMaterial({"crate_boards", {0.40, 0.27, 0.12, 1}, 0.0, 0.85});
  m.addMaterial({"crate_frame", {0.55, 0.40, 0.20, 1}, 0.0, 0.8});
  const double h = 0.5, b = 0.08;  // half size, batten width
  Prim boards;
  boards.material = 0;
  boxMinMax(boards, {-h + 0.02, -h + 0.02, 0.02}, {h - 0.02, h - 0.02, 2 * h - 0.02});
  Prim frame;
  frame.material = 1;
  for (double s : {-1.0, 1.0}) {
    for (double t : {-1.0, 1.0}) {
      const double zc = t > 0 ? 2 * h - b / 2 : b / 2;
      // along x: full length; along y: between them; uprights: between top and bottom
      box(frame, {0, s * (h - b / 2), zc}, {h, b / 2, b / 2});
      box(frame, {s * (h - b / 2), 0, zc}, {b / 2, h - b, b / 2});
      box(frame, {s * (h - b / 2), t * (h - b / 2), h}, {b / 2, b / 2, h - b});
    }
  }
  // diagonal braces across the four sides
  for (int side = 0; side < 4; ++side) {
    const double a = kPi / 2.0 * side;
    const V3 out{std::cos(a), std::sin(a), 0};
    const V3 along{-std::sin(a), std::cos(a), 0};
    const V3 c = out * (h - 0.01);
    const double d = h - b;
    const double flip = side % 2 ? -1.0 : 1.0;
    beam(frame, c + along * (-d * flip) + V3{0, 0, b}, c + along * (d * flip) + V3{0, 0, 2 * h - b},
         b, 0.02, out);
  }
  const int root = m.addNode("crate", -1, {}, -1);
  m.addNode("body", m.addMesh({"body", {boards, frame}}), {}, root);
  return m;
}

Model makeBarrel() {
  Model m;
  m.name = "barrel";
  m.addMaterial({"barrel_paint", {0.04, 0.12, 0.38, 1}, 0.4, 0.5});
  m.addMaterial({"barrel_hoops", {0.03, 0.08, 0.26, 1}, 0.5, 0.45});
  m.addMaterial({"barrel_bung", {0.30, 0.30, 0.30, 1}, 0.8, 0.4});
  const int sides = 16;
  const double r = 0.30, h = 0.9, ph = 0.0;  // corners on the 0.6 m circle
  Prim body;
  body.material = 0;
  frustum(body, {0, 0, 0.02}, {0, 0, h - 0.015}, r - 0.012, r - 0.012, sides, true, true, ph);
  Prim hoops;
  hoops.material = 1;
  // closed hoops: their inner parts are hidden inside the body, only the rims show
  frustum(hoops, {0, 0, 0}, {0, 0, 0.035}, r, r, sides, true, true, ph);
  for (double zc : {h / 3, 2 * h / 3})
    frustum(hoops, {0, 0, zc - 0.015}, {0, 0, zc + 0.015}, r, r, sides, true, true, ph);
  {
    // the top chime: a tube with an inner wall and a flat top, standing above the lid
    const double z0 = h - 0.035, z1 = h, ri = r - 0.016;
    auto at = [&](int i, double rad, double z) {
      const double a = ph + 2.0 * kPi * i / sides;
      return V3{rad * std::cos(a), rad * std::sin(a), z};
    };
    for (int i = 0; i < sides; ++i) {
      const int j = i + 1;
      const double mid = ph + 2.0 * kPi * (i + 0.5) / sides;
      const V3 out{std::cos(mid), std::sin(mid), 0};
      addFace(hoops, {at(i, r, z0), at(j, r, z0), at(j, r, z1), at(i, r, z1)}, out);
      addFace(hoops, {at(i, ri, z0), at(j, ri, z0), at(j, ri, z1), at(i, ri, z1)}, -out);
      addFace(hoops, {at(i, ri, z1), at(j, ri, z1), at(j, r, z1), at(i, r, z1)}, {0, 0, 1});
    }
  }
  Prim bung;
  bung.material = 2;
  frustum(bung, {0.17, 0, h - 0.015}, {0.17, 0, h - 0.003}, 0.035, 0.035, 6, false, true);
  frustum(bung, {-0.19, 0.04, h - 0.015}, {-0.19, 0.04, h - 0.006}, 0.02, 0.02, 6, false, true);
  const int root = m.addNode("barrel", -1, {}, -1);
  m.addNode("body", m.addMesh({"body", {body, hoops, bung}}), {}, root);
  return m;
}

Model makeRock() {
  Model m;
  m.name = "rock";
  m.addMaterial({"rock", {0.30, 0.28, 0.25, 1}, 0.0, 0.95});
  Prim p;
  p.material = 0;
  const double sink = 0.08;  // the lower part is buried: the base comes out flat
  icosphere(
      p, {0, 0, 0.36 - sink}, {0.55, 0.45, 0.40}, 1,
      [](V3 d, int i) {
        // broad lumps from a low-order blend, plus per-vertex chips; stays convex-ish
        const double broad = 0.10 * std::sin(2.1 * d.x + 1.3) * std::cos(1.7 * d.y - 0.4) +
                             0.06 * std::sin(2.9 * d.z + 0.8 * d.x);
        return 1.0 + broad + 0.09 * hashSigned(static_cast<uint64_t>(i) + 9001);
      },
      [](V3 q) {
        q.z = std::max(q.z, 0.0);
        return q;
      });
  const int root = m.addNode("rock", -1, {}, -1);
  m.addNode("body", m.addMesh({"body", {p}}), {}, root);
  return m;
}

Model makeTree() {
  Model m;
  m.name = "tree";
  m.addMaterial({"bark", {0.16, 0.10, 0.06, 1}, 0.0, 0.95});
  m.addMaterial({"needles_dark", {0.03, 0.12, 0.04, 1}, 0.0, 0.9});
  m.addMaterial({"needles_light", {0.05, 0.17, 0.05, 1}, 0.0, 0.9});
  Prim trunk;
  trunk.material = 0;
  frustum(trunk, {0, 0, 0}, {0, 0, 3.2}, 0.18, 0.08, 7, false, true);
  const int root = m.addNode("tree", -1, {}, -1);
  m.addNode("trunk", m.addMesh({"trunk", {trunk}}), {}, root);
  Prim dark, light;
  dark.material = 1;
  light.material = 2;
  struct Layer {
    double base, radius, apex;
  };
  const Layer layers[] = {{1.5, 1.55, 3.7}, {2.5, 1.25, 4.5}, {3.4, 0.95, 5.3}, {4.3, 0.62, 6.0}};
  for (int i = 0; i < 4; ++i) {
    const Layer& l = layers[i];
    // each layer slightly off-centre and turned, for a less regular silhouette
    const V3 off{0.05 * hashSigned(40 + i), 0.05 * hashSigned(50 + i), 0};
    frustum(i % 2 ? light : dark, V3{0, 0, l.base} + off, V3{0, 0, l.apex} + off * 0.5, l.radius,
            0.0, 9, true, false, 0.37 * i);
  }
  m.addNode("canopy", m.addMesh({"canopy", {dark, light}}), {}, root);
  return m;
}

Model makeBush() {
  Model m;
  m.name = "bush";
  m.addMaterial({"leaves_dark", {0.05, 0.16, 0.04, 1}, 0.0, 0.9});
  m.addMaterial({"leaves_light", {0.09, 0.23, 0.05, 1}, 0.0, 0.9});
  Prim dark, light;
  dark.material = 0;
  light.material = 1;
  struct Lump {
    V3 c, r;
  };
  const Lump lumps[] = {{{0.0, 0.0, 0.36}, {0.50, 0.45, 0.42}},
                        {{0.35, 0.22, 0.28}, {0.36, 0.34, 0.30}},
                        {{-0.32, -0.22, 0.26}, {0.36, 0.33, 0.29}},
                        {{-0.12, 0.30, 0.42}, {0.30, 0.28, 0.30}}};
  for (int i = 0; i < 4; ++i) {
    icosphere(
        i % 2 ? light : dark, lumps[i].c, lumps[i].r, 1,
        [i](V3, int v) { return 1.0 + 0.12 * hashSigned(static_cast<uint64_t>(i * 1000 + v)); },
        [](V3 q) {
          q.z = std::max(q.z, 0.0);
          return q;
        });
  }
  const int root = m.addNode("bush", -1, {}, -1);
  m.addNode("body", m.addMesh({"body", {dark, light}}), {}, root);
  return m;
}

Model makeGrass() {
  Model m;
  m.name = "grass";
  Material blade{"grass", {0.10, 0.28, 0.05, 1}, 0.0, 0.85};
  blade.double_sided = true;
  m.addMaterial(blade);
  Material dry{"grass_dry", {0.30, 0.30, 0.08, 1}, 0.0, 0.85};
  dry.double_sided = true;
  m.addMaterial(dry);
  Prim green, yellow;
  green.material = 0;
  yellow.material = 1;
  const int n = 9;
  for (int i = 0; i < n; ++i) {
    // crossed blades: each one turned about z, leaning outwards, in two segments (a quad and a
    // tip): the renderer draws thousands of tufts and pays per triangle
    const double a = kPi * i / n + 0.2 * hashSigned(i);
    const double height = 0.32 + 0.12 * hashSigned(100 + i);
    const double lean = 0.10 + 0.05 * hashSigned(200 + i);
    const V3 base{0.05 * hashSigned(300 + i), 0.05 * hashSigned(400 + i), 0};
    const V3 across{std::cos(a), std::sin(a), 0};
    const double flip = (i % 2) ? -1.0 : 1.0;  // lean to both sides of the tuft
    const V3 out = V3{-std::sin(a), std::cos(a), 0} * flip;
    const double w = 0.035;
    auto at = [&](double t, double half) {
      return base + out * (lean * t * t) + V3{0, 0, height * t} + across * half;
    };
    Prim& p = (i % 3 == 2) ? yellow : green;
    addFaceAsIs(p, {at(0, -w / 2), at(0, w / 2), at(0.6, w * 0.32), at(0.6, -w * 0.32)}, false);
    addFaceAsIs(p, {at(0.6, -w * 0.32), at(0.6, w * 0.32), at(1.0, 0)}, false);
  }
  const int root = m.addNode("grass", -1, {}, -1);
  m.addNode("blades", m.addMesh({"blades", {green, yellow}}), {}, root);
  return m;
}

Model makeCar() {
  Model m;
  m.name = "car";
  enum { kPaint, kRust, kWindow, kTyre, kHubcap, kBumper, kLamp, kTail, kDark };
  m.addMaterial({"paint_faded_red", {0.32, 0.07, 0.05, 1}, 0.3, 0.6});
  m.addMaterial({"rust", {0.22, 0.09, 0.03, 1}, 0.2, 0.95});
  m.addMaterial({"window", {0.03, 0.04, 0.05, 1}, 0.0, 0.1});
  m.addMaterial({"tyre", {0.03, 0.03, 0.03, 1}, 0.0, 0.9});
  m.addMaterial({"hubcap", {0.40, 0.40, 0.40, 1}, 0.8, 0.4});
  m.addMaterial({"bumper", {0.07, 0.07, 0.07, 1}, 0.0, 0.7});
  m.addMaterial({"headlamp", {0.85, 0.85, 0.80, 1}, 0.0, 0.2});
  m.addMaterial({"tail_lamp", {0.55, 0.03, 0.02, 1}, 0.0, 0.3});
  m.addMaterial({"tow_eye", {0.10, 0.10, 0.10, 1}, 0.6, 0.5});
  const int root = m.addNode("car", -1, {}, -1);
  const double hy = 0.80;

  Prim body;
  body.material = kPaint;
  prismY(body,
         {{-1.90, 0.32},
          {1.85, 0.32},
          {1.95, 0.45},
          {1.93, 0.70},
          {1.50, 0.86},
          {-1.80, 0.90},
          {-1.93, 0.78},
          {-1.95, 0.45}},
         -hy, hy);
  Prim rust;
  rust.material = kRust;
  for (double s : {-1.0, 1.0}) {
    const double y = s * (hy + 0.003);
    addFace(rust, {{0.7, y, 0.40}, {1.1, y, 0.36}, {1.2, y, 0.55}, {0.8, y, 0.62}}, {0, s, 0});
    addFace(rust, {{-1.7, y, 0.36}, {-1.3, y, 0.38}, {-1.35, y, 0.50}, {-1.72, y, 0.47}},
            {0, s, 0});
  }
  {
    // a patch on the bonnet, 4 mm above it
    auto top = [](double x, double y) { return V3{x, y, 0.86 + (1.50 - x) * 0.04 / 3.30 + 0.004}; };
    addFace(rust, {top(0.98, -0.3), top(1.35, -0.2), top(1.25, 0.1), top(0.95, 0.0)}, {0, 0, 1});
  }
  Prim bumper;
  bumper.material = kBumper;
  boxMinMax(bumper, {1.88, -0.78, 0.30}, {1.98, 0.78, 0.42});
  boxMinMax(bumper, {-1.98, -0.78, 0.30}, {-1.88, 0.78, 0.42});
  Prim lamps;
  lamps.material = kLamp;
  Prim tails;
  tails.material = kTail;
  for (double s : {-1.0, 1.0}) {
    boxMinMax(lamps, {1.92, s > 0 ? 0.45 : -0.70, 0.55}, {1.945, s > 0 ? 0.70 : -0.45, 0.65});
    boxMinMax(tails, {-1.955, s > 0 ? 0.50 : -0.72, 0.60}, {-1.93, s > 0 ? 0.72 : -0.50, 0.72});
  }
  m.addNode("body", m.addMesh({"body", {body, rust, bumper, lamps, tails}}), {}, root);

  Prim cabin;
  cabin.material = kPaint;
  const double cy = 0.72;
  prismY(cabin, {{-1.60, 0.85}, {0.90, 0.85}, {0.20, 1.40}, {-1.35, 1.40}}, -cy, cy);
  Prim glass;
  glass.material = kWindow;
  {
    // windscreen and rear window, on the sloped faces, 5 mm proud
    auto onSlope = [&](UV a, UV b, double t0, double t1, double hw) {
      const double dx = b[0] - a[0], dz = b[1] - a[1];
      V3 n = normalize(V3{dz, 0, -dx});
      if (n.x * (a[0] + b[0]) < 0) n = -n;  // face away from the cabin's middle
      auto p = [&](double t, double y) { return V3{a[0] + dx * t, y, a[1] + dz * t} + n * 0.005; };
      addFace(glass, {p(t0, -hw), p(t1, -hw), p(t1, hw), p(t0, hw)}, n);
    };
    onSlope({0.90, 0.85}, {0.20, 1.40}, 0.12, 0.92, 0.64);
    onSlope({-1.60, 0.85}, {-1.35, 1.40}, 0.15, 0.90, 0.62);
    for (double s : {-1.0, 1.0}) {
      const double y = s * (cy + 0.005);
      addFace(glass, {{-0.30, y, 0.92}, {0.72, y, 0.92}, {0.17, y, 1.34}, {-0.30, y, 1.34}},
              {0, s, 0});
      addFace(glass, {{-1.45, y, 0.92}, {-0.40, y, 0.92}, {-0.40, y, 1.34}, {-1.28, y, 1.34}},
              {0, s, 0});
    }
  }
  m.addNode("cabin", m.addMesh({"cabin", {cabin, glass}}), {}, root);

  // wheels: centred on their axles; the front right tyre is flat (the car is disabled)
  const double r = 0.31, squash = 0.72;
  auto wheel = [&](const std::string& name, double side, bool flat) {
    Prim tyre;
    tyre.material = kTyre;
    frustum(tyre, {0, -0.10, 0}, {0, 0.10, 0}, r, r, 12, true, true);
    Prim cap;
    cap.material = kHubcap;
    frustum(cap, {0, side * 0.10, 0}, {0, side * 0.112, 0}, 0.17, 0.15, 8, false, true);
    if (flat) {
      for (Prim* p : {&tyre, &cap}) {
        for (V3& q : p->pos) q.z *= squash;
        recomputeNormals(*p);
      }
    }
    return m.addMesh({name, {tyre, cap}});
  };
  const int wl = wheel("wheel_left", 1.0, false);
  const int wr = wheel("wheel_right", -1.0, false);
  const int wf = wheel("wheel_right_flat", -1.0, true);
  m.addNode("wheel_front_left", wl, {1.30, 0.75, r}, root);
  m.addNode("wheel_front_right", wf, {1.30, -0.75, r * squash}, root);
  m.addNode("wheel_rear_left", wl, {-1.25, 0.75, r}, root);
  m.addNode("wheel_rear_right", wr, {-1.25, -0.75, r}, root);

  const double eye_x = 2.08;
  m.addNode("tow_anchor", m.addMesh(towAnchorMesh(1.98 - eye_x, kDark)), {eye_x, 0, 0.36}, root);
  return m;
}

}  // namespace rcvsim::assetgen
