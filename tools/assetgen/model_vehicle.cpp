// vehicle.gltf: an MV-3-class tracked vehicle matching the physics rig's defaults
// (rcvsim::TrackedVehicleSettings). Origin on the track contact line at the vehicle's centre.
#include <algorithm>
#include <cmath>
#include <string>

#include "models.h"
#include "rcvsim/vehicle/vehicle_settings.h"

namespace rcvsim::assetgen {
namespace {

// --- the rig: read from its defaults, so the model cannot drift from the physics ---
const TrackedVehicleSettings kRig;
const double kHullLength = kRig.hull_size.x();
const double kHullWidth = kRig.hull_size.y();
const double kHullHeight = kRig.hull_size.z();
const double kHullBottom = kRig.hull_bottom;
const double kTrackGauge = kRig.track_gauge;
const double kTrackWidth = kRig.track_width;
const int kRoadWheels = kRig.road_wheels_per_side;
const double kWheelRadius = kRig.road_wheel_radius;  // track included
const double kWheelPitch = kRig.road_wheel_pitch;
const double kIdlerRadius = kRig.idler_radius;  // track included
const double kIdlerLift = kRig.idler_lift;
const double kIdlerOffset = kRig.idler_offset;

// --- the look ---
constexpr double kBeltThickness = 0.04;   // the wheels' own radius is the rig's minus this
constexpr double kWheelWidth = 0.30;      // road wheels and idlers are narrower than the belt
constexpr double kTreadPitchGoal = 0.15;  // tread bars every ~15 cm (exact value in extras)
constexpr double kSpikeHeight = 0.60;     // spike axis above the contact line
constexpr double kSpikeReach = 0.90;      // spike tip ahead of the hull front
constexpr double kShieldX = -0.25;        // shield plate centre (front of the rear deck)
constexpr double kShieldHeight = 0.60;    // above the deck

double roadWheelX(int i) {
  return kWheelPitch * (kRoadWheels - 1) / 2.0 - kWheelPitch * i;
}
double idlerX() {
  return roadWheelX(0) + kIdlerOffset;
}
double idlerZ() {
  return kIdlerLift + kIdlerRadius;
}

enum Mat {
  kArmour,
  kRubber,
  kWheelSteel,
  kHub,
  kSpikeSteel,
  kShield,
  kCamBlack,
  kLens,
  kLamp,
  kTailLamp,
  kDark
};

void addMaterials(Model& m) {
  m.addMaterial({"armour_olive", {0.20, 0.23, 0.11, 1}, 0.15, 0.7});
  m.addMaterial({"track_rubber", {0.035, 0.035, 0.035, 1}, 0.0, 0.95});
  m.addMaterial({"wheel_steel", {0.12, 0.12, 0.11, 1}, 0.6, 0.55});
  m.addMaterial({"wheel_hub", {0.45, 0.45, 0.42, 1}, 0.8, 0.4});
  m.addMaterial({"spike_steel", {0.50, 0.50, 0.50, 1}, 0.9, 0.35});
  m.addMaterial({"shield_armour", {0.15, 0.18, 0.08, 1}, 0.3, 0.6});
  m.addMaterial({"camera_black", {0.02, 0.02, 0.02, 1}, 0.2, 0.4});
  m.addMaterial({"camera_lens", {0.03, 0.06, 0.15, 1}, 0.0, 0.05});
  m.addMaterial({"lamp", {1.0, 0.92, 0.65, 1}, 0.0, 0.2});
  m.addMaterial({"tail_lamp", {0.70, 0.03, 0.02, 1}, 0.0, 0.3});
  m.addMaterial({"fittings_dark", {0.07, 0.075, 0.05, 1}, 0.5, 0.6});
}

// A belt sample: point on the outer surface (x, z), outward normal, distance along the belt.
struct BeltPoint {
  double x, z, nx, nz, u;
};

struct Circle {
  double x, z, r;
};

// The belt's outer surface: the convex hull of the wheel and idler circles (radii are the rig's,
// which include the track), sampled clockwise seen from the left (+y): along the ground run
// towards the rear, up round the rear idler, forward along the top, down round the front. That
// is the way the belt moves relative to the hull when the vehicle drives forwards.
std::vector<BeltPoint> beltPath(double& belt_length) {
  const double zr = kWheelRadius;
  const std::array<Circle, 4> c = {{{roadWheelX(0), zr, kWheelRadius},
                                    {roadWheelX(kRoadWheels - 1), zr, kWheelRadius},
                                    {-idlerX(), idlerZ(), kIdlerRadius},
                                    {idlerX(), idlerZ(), kIdlerRadius}}};
  // outward normal of the tangent from circle k to circle k+1
  std::array<std::array<double, 2>, 4> n{};
  for (int k = 0; k < 4; ++k) {
    const Circle& a = c[k];
    const Circle& b = c[(k + 1) % 4];
    const double dx = b.x - a.x, dz = b.z - a.z, d = std::hypot(dx, dz);
    const double ux = dx / d, uz = dz / d;  // along
    const double px = -uz, pz = ux;         // along, turned +90 deg
    const double cs = (a.r - b.r) / d;
    const double sn = std::sqrt(1.0 - cs * cs);
    n[k] = {cs * ux + sn * px, cs * uz + sn * pz};
  }
  std::vector<BeltPoint> pts;
  // arcs round circles 1, 2, 3, 0 (each entered on tangent k-1, left on tangent k)
  for (int j = 1; j <= 4; ++j) {
    const int k = j % 4;
    const Circle& cc = c[k];
    const auto& nin = n[(k + 3) % 4];
    const auto& nout = n[k];
    const double a0 = std::atan2(nin[1], nin[0]);
    const double a1 = std::atan2(nout[1], nout[0]);
    double sweep = a0 - a1;  // clockwise: the angle decreases
    while (sweep <= 0.0) sweep += 2.0 * kPi;
    const int segs = std::max(1, static_cast<int>(std::ceil(sweep / deg(15.0) - 1e-9)));
    for (int s = 0; s <= segs; ++s) {
      const double a = a0 - sweep * s / segs;
      pts.push_back(
          {cc.x + cc.r * std::cos(a), cc.z + cc.r * std::sin(a), std::cos(a), std::sin(a), 0.0});
    }
  }
  // u: arc length along the outer surface (arcs by their true length, runs by their chord)
  double u = 0.0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    pts[i].u = u;
    const BeltPoint& a = pts[i];
    const BeltPoint& b = pts[(i + 1) % pts.size()];
    const double chord = std::hypot(b.x - a.x, b.z - a.z);
    const double cosang = std::clamp(a.nx * b.nx + a.nz * b.nz, -1.0, 1.0);
    const double ang = std::acos(cosang);
    // consecutive points on one arc share a centre: length = r * angle; a run: the chord
    const bool same_arc = ang > 1e-9;
    u += same_arc ? chord / (2.0 * std::sin(ang / 2.0)) * ang : chord;
  }
  belt_length = u;
  return pts;
}

// One track's belt in the track's own frame (centre line at y = 0): outer and inner running
// surfaces and both side walls, flat-shaded, u = metres along the belt, v = metres across.
Mesh trackMesh(const std::string& name, double belt_length, const std::vector<BeltPoint>& pts) {
  Prim p;
  p.material = kRubber;
  const double y0 = -kTrackWidth / 2.0, y1 = kTrackWidth / 2.0, t = kBeltThickness;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const BeltPoint& a = pts[i];
    const BeltPoint& b = pts[(i + 1) % pts.size()];
    const double ua = a.u;
    const double ub = (i + 1 == pts.size()) ? belt_length : b.u;  // no wrap inside a face
    const V3 oa0{a.x, y0, a.z}, oa1{a.x, y1, a.z}, ob0{b.x, y0, b.z}, ob1{b.x, y1, b.z};
    const V3 ia0{a.x - t * a.nx, y0, a.z - t * a.nz}, ia1{a.x - t * a.nx, y1, a.z - t * a.nz};
    const V3 ib0{b.x - t * b.nx, y0, b.z - t * b.nz}, ib1{b.x - t * b.nx, y1, b.z - t * b.nz};
    const V3 out = normalize(V3{a.nx + b.nx, 0, a.nz + b.nz});
    addFaceUV(p, {oa0, ob0, ob1, oa1}, {{{ua, 0}, {ub, 0}, {ub, kTrackWidth}, {ua, kTrackWidth}}},
              out);
    addFaceUV(p, {ia0, ib0, ib1, ia1}, {{{ua, 0}, {ub, 0}, {ub, kTrackWidth}, {ua, kTrackWidth}}},
              -out);
    addFaceUV(p, {oa0, ob0, ib0, ia0}, {{{ua, 0}, {ub, 0}, {ub, t}, {ua, t}}}, {0, -1, 0});
    addFaceUV(p, {oa1, ob1, ib1, ia1}, {{{ua, 0}, {ub, 0}, {ub, t}, {ua, t}}}, {0, 1, 0});
  }
  return {name, {p}};
}

// A road wheel or idler centred on its axle (local y), outer face towards `side` (+1 left).
// The inner face (towards the hull) is left open: it cannot be seen.
Mesh wheelMesh(const std::string& name, double radius, int sides, int marks, double side) {
  Prim rim;
  rim.material = kWheelSteel;
  const double hw = kWheelWidth / 2.0;
  frustum(rim, {0, -side * hw, 0}, {0, side * hw, 0}, radius, radius, sides, false, true);
  Prim hub;
  hub.material = kHub;
  frustum(hub, {0, side * hw, 0}, {0, side * (hw + 0.03), 0}, radius * 0.38, radius * 0.3, 6, false,
          true);
  // light marks on the outer face, so that turning shows
  const V3 normal{0, side, 0};
  for (int s = 0; s < marks; ++s) {
    const double a = 2.0 * kPi * s / marks;
    const V3 along{std::cos(a), 0, std::sin(a)};
    const V3 across = cross(normal, along);
    const V3 c = along * (radius * 0.7) + normal * (hw + 0.003);
    const double l = radius * 0.22, w = 0.018;
    addFace(hub,
            {c - along * l - across * w, c + along * l - across * w, c + along * l + across * w,
             c - along * l + across * w},
            normal);
  }
  return {name, {rim, hub}};
}

Mesh hullMesh() {
  const double hx = kHullLength / 2.0, hy = kHullWidth / 2.0;
  const double zb = kHullBottom, zt = kHullBottom + kHullHeight;
  Prim body;
  body.material = kArmour;
  // side profile: the rig's underside, rising from the end road wheels to the nose and tail,
  // and chamfered top edges; the box's extremes are kept exactly
  const double knee = kRig.hullKnee(), rise = kRig.hullEndRise();
  prismY(body,
         {{-knee, zb},
          {knee, zb},
          {hx, zb + rise},
          {hx, zt - 0.10},
          {hx - 0.10, zt},
          {-hx + 0.10, zt},
          {-hx, zt - 0.10},
          {-hx, zb + rise}},
         -hy, hy);
  Prim lamps;
  lamps.material = kLamp;
  for (double s : {-1.0, 1.0}) {
    boxMinMax(lamps, {hx - 0.01, s > 0 ? 0.36 : -0.50, zt - 0.26},
              {hx + 0.004, s > 0 ? 0.50 : -0.36, zt - 0.18});
  }
  Prim tail;
  tail.material = kTailLamp;
  for (double s : {-1.0, 1.0}) {
    boxMinMax(tail, {-hx - 0.004, s > 0 ? 0.42 : -0.52, zt - 0.24},
              {-hx + 0.01, s > 0 ? 0.52 : -0.42, zt - 0.18});
  }
  Prim dark;
  dark.material = kDark;
  // engine deck grille and an access hatch on the front deck
  boxMinMax(dark, {0.35, -0.40, zt - 0.01}, {1.05, 0.40, zt + 0.006});
  for (int i = 0; i < 4; ++i) {
    const double x = 0.45 + 0.16 * i;
    boxMinMax(dark, {x, -0.36, zt}, {x + 0.04, 0.36, zt + 0.012});
  }
  return {"hull", {body, lamps, tail, dark}};
}

Mesh spikeMesh() {
  // local frame: origin on the hull front face at the spike axis
  Prim plate;
  plate.material = kDark;
  boxMinMax(plate, {-0.01, -0.28, -0.16}, {0.06, 0.28, 0.16});
  // gussets bracing the ram
  beam(plate, {0.06, 0, 0.15}, {0.30, 0, 0.05}, 0.05, 0.03, {0, 1, 0});
  beam(plate, {0.06, 0, -0.15}, {0.30, 0, -0.05}, 0.05, 0.03, {0, 1, 0});
  Prim ram;
  ram.material = kSpikeSteel;
  frustum(ram, {0.06, 0, 0}, {0.62, 0, 0}, 0.085, 0.065, 8, false, false, kPi / 8);
  frustum(ram, {0.62, 0, 0}, {kSpikeReach, 0, 0}, 0.065, 0.0, 8, false, false, kPi / 8);
  return {"spike", {plate, ram}};
}

Mesh shieldMesh() {
  // local frame: origin on the deck under the plate's centre
  const double hy = kHullWidth / 2.0, h = kShieldHeight;
  Prim plate;
  plate.material = kShield;
  prismX(plate,
         {{-hy, 0}, {hy, 0}, {hy, h - 0.10}, {hy - 0.10, h}, {-hy + 0.10, h}, {-hy, h - 0.10}},
         -0.015, 0.015);
  // vision slit, dark, on the front face
  Prim dark;
  dark.material = kDark;
  boxMinMax(dark, {0.013, -0.20, h - 0.16}, {0.019, 0.20, h - 0.13});
  // struts bracing it towards the load side (rear)
  for (double y : {-0.42, 0.42}) {
    beam(dark, {-0.015, y, h - 0.12}, {-0.36, y, 0.0}, 0.04, 0.03, {0, 1, 0});
  }
  return {"shield", {plate, dark}};
}

Mesh carrySocketMesh() {
  // local frame: origin on the deck at the socket's centre; loads sit on it
  Prim p;
  p.material = kDark;
  for (int i = 0; i < 4; ++i) {
    const double a = kPi / 2.0 * i;
    const V3 along{std::cos(a), std::sin(a), 0};
    const V3 side{-std::sin(a), std::cos(a), 0};
    orientedBox(p, along * 0.12 + V3{0, 0, 0.01}, side, along, {0, 0, 1}, {0.14, 0.02, 0.01});
  }
  Prim hole;
  hole.material = kCamBlack;
  boxMinMax(hole, {-0.10, -0.10, 0.0}, {0.10, 0.10, 0.004});
  return {"carry_socket", {p, hole}};
}

Mesh cameraMesh(const std::string& name, bool with_arm) {
  // local frame: origin at the camera's optical centre, looking along +x
  Prim body;
  body.material = kCamBlack;
  box(body, {0, 0, 0}, {0.06, 0.05, 0.04});
  boxMinMax(body, {0.0, -0.055, 0.04}, {0.095, 0.055, 0.05});  // sun hood
  if (with_arm) {
    boxMinMax(body, {-0.20, -0.025, -0.055}, {-0.06, 0.025, -0.025});
  } else {
    boxMinMax(body, {-0.02, -0.02, -0.07}, {0.02, 0.02, -0.04});  // post down to the deck
  }
  Prim lens;
  lens.material = kLens;
  frustum(lens, {0.06, 0, 0}, {0.075, 0, 0}, 0.03, 0.026, 8, false, true, kPi / 8);
  return {name, {body, lens}};
}

Mesh antennaMesh() {
  Prim p;
  p.material = kDark;
  frustum(p, {0, 0, 0}, {0, 0, 0.05}, 0.04, 0.035, 6, false, true);
  frustum(p, {0, 0, 0.05}, {0, 0, 0.55}, 0.008, 0.005, 4, false, true);
  return {"antenna", {p}};
}

std::string fmt(double v) {
  std::string s = std::to_string(v);  // fixed, 6 decimals: deterministic
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

}  // namespace

Mesh towAnchorMesh(double plate_x, int material) {
  // local frame: origin at the eye's centre, where a tow line attaches; the mounting plate's
  // face is at x = plate_x (its sign points back towards the body it is bolted to)
  Prim p;
  p.material = material;
  const double dir = plate_x > 0 ? 1.0 : -1.0;
  const double plate_out = plate_x - dir * 0.03;
  boxMinMax(p, {std::min(plate_x, plate_out), -0.12, -0.08},
            {std::max(plate_x, plate_out), 0.12, 0.08});
  beam(p, {plate_out, 0, 0}, {dir * 0.04, 0, 0}, 0.04, 0.04, {0, 0, 1});
  // the eye: an octagonal ring standing in the xz plane
  const int n = 8;
  for (int i = 0; i < n; ++i) {
    const double a0 = 2.0 * kPi * i / n, a1 = 2.0 * kPi * (i + 1) / n;
    const V3 q0{0.045 * std::cos(a0), 0, 0.045 * std::sin(a0)};
    const V3 q1{0.045 * std::cos(a1), 0, 0.045 * std::sin(a1)};
    beam(p, q0, q1, 0.03, 0.022, normalize(q0 + q1));
  }
  return {"tow_anchor", {p}};
}

Model makeVehicle() {
  Model m;
  m.name = "vehicle";
  addMaterials(m);
  const int root = m.addNode("vehicle", -1, {}, -1);
  m.addNode("hull", m.addMesh(hullMesh()), {}, root);

  double belt_length = 0.0;
  const std::vector<BeltPoint> path = beltPath(belt_length);
  const double pitch = belt_length / std::round(belt_length / kTreadPitchGoal);
  const std::string track_extras = "{\"belt_length_m\":" + fmt(belt_length) +
                                   ",\"tread_pitch_m\":" + fmt(pitch) +
                                   ",\"belt_thickness_m\":" + fmt(kBeltThickness) + "}";
  for (double side : {1.0, -1.0}) {
    const std::string s = side > 0 ? "left" : "right";
    const int mesh = m.addMesh(trackMesh("track_" + s, belt_length, path));
    const int node = m.addNode("track_" + s, mesh, {0, side * kTrackGauge / 2.0, 0}, root);
    m.nodes[node].extras = track_extras;
  }
  for (double side : {1.0, -1.0}) {
    const std::string s = side > 0 ? "left" : "right";
    const double y = side * kTrackGauge / 2.0;
    const int wheel =
        m.addMesh(wheelMesh("road_wheel_" + s, kWheelRadius - kBeltThickness, 10, 3, side));
    for (int i = 0; i < kRoadWheels; ++i) {
      m.addNode("wheel_" + s + "_" + std::to_string(i), wheel, {roadWheelX(i), y, kWheelRadius},
                root);
    }
    const int idler =
        m.addMesh(wheelMesh("idler_" + s, kIdlerRadius - kBeltThickness, 12, 5, side));
    m.addNode("idler_" + s + "_front", idler, {idlerX(), y, idlerZ()}, root);
    m.addNode("idler_" + s + "_rear", idler, {-idlerX(), y, idlerZ()}, root);
  }

  const double hx = kHullLength / 2.0, zt = kHullBottom + kHullHeight;
  m.addNode("spike", m.addMesh(spikeMesh()), {hx, 0, kSpikeHeight}, root);
  m.addNode("shield", m.addMesh(shieldMesh()), {kShieldX, 0, zt}, root);
  m.addNode("carry_socket", m.addMesh(carrySocketMesh()), {-0.95, 0, zt}, root);
  const double eye_x = -hx - 0.13;
  m.addNode("tow_anchor", m.addMesh(towAnchorMesh(-hx - eye_x, kDark)), {eye_x, 0, 0.55}, root);
  m.addNode("antenna", m.addMesh(antennaMesh()), {-1.30, 0.35, zt}, root);

  struct Cam {
    const char* name;
    V3 pos;
    double heading;  // deg, + = to the right
  };
  const Cam cams[] = {{"camera_rear_left", {-1.45, 0.55, 1.25}, -135.0},
                      {"camera_front_left", {1.45, 0.55, 1.25}, -45.0},
                      {"camera_front", {1.65, 0.0, 1.20}, 0.0},
                      {"camera_front_right", {1.45, -0.55, 1.25}, 45.0},
                      {"camera_rear_right", {-1.45, -0.55, 1.25}, 135.0}};
  const int housing = m.addMesh(cameraMesh("camera_housing", false));
  const int housing_front = m.addMesh(cameraMesh("camera_housing_front", true));
  for (const Cam& c : cams) {
    const bool front = std::string(c.name) == "camera_front";
    // heading + to the right = a rotation about -z in the simulator frame
    const int node = m.addNode(c.name, front ? housing_front : housing, c.pos, root,
                               quatAxisAngle({0, 0, -1}, deg(c.heading)));
    m.nodes[node].extras = "{\"heading_deg\":" + fmt(c.heading) + "}";
  }
  return m;
}

}  // namespace rcvsim::assetgen
