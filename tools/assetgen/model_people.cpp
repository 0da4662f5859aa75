// operator.gltf (a standing operator holding the remote-control box) and stretcher.gltf
// (a stretcher with a casualty). Simulator frame; the operator faces +x.
#include <algorithm>
#include <cmath>

#include "models.h"

namespace rcvsim::assetgen {
namespace {

// Moves a finished primitive so that `pivot` becomes its origin (for a node placed at pivot).
Prim about(Prim p, V3 pivot) {
  transform(p, M3{}, -pivot);
  return p;
}

Mesh meshAbout(const std::string& name, std::vector<Prim> prims, V3 pivot) {
  for (Prim& p : prims) p = about(std::move(p), pivot);
  return {name, std::move(prims)};
}

}  // namespace

Model makeOperator() {
  Model m;
  m.name = "operator";
  enum { kSkin, kVest, kTrousers, kBoots, kHelmet, kSleeve, kBox, kBoxDark, kStripe };
  m.addMaterial({"skin", {0.56, 0.36, 0.25, 1}, 0.0, 0.7});
  m.addMaterial({"hi_vis_vest", {0.95, 0.45, 0.02, 1}, 0.0, 0.8});
  m.addMaterial({"trousers", {0.05, 0.07, 0.12, 1}, 0.0, 0.9});
  m.addMaterial({"boots", {0.025, 0.02, 0.015, 1}, 0.0, 0.6});
  m.addMaterial({"helmet", {0.80, 0.80, 0.74, 1}, 0.0, 0.4});
  m.addMaterial({"sleeves", {0.10, 0.12, 0.07, 1}, 0.0, 0.9});
  m.addMaterial({"rc_box", {0.22, 0.22, 0.19, 1}, 0.2, 0.5});
  m.addMaterial({"rc_controls", {0.03, 0.03, 0.03, 1}, 0.1, 0.5});
  m.addMaterial({"reflective_stripe", {0.75, 0.75, 0.72, 1}, 0.3, 0.3});
  const int root = m.addNode("operator", -1, {}, -1);

  // legs, hip pivot
  for (double s : {1.0, -1.0}) {
    const double y = 0.11 * s;
    const V3 hip{0, y, 0.92}, knee{0.03, y, 0.50}, ankle{0, y, 0.11};
    Prim leg;
    leg.material = kTrousers;
    beam(leg, hip, knee, 0.15, 0.16, {1, 0, 0});
    beam(leg, knee, ankle, 0.125, 0.13, {1, 0, 0});
    Prim boot;
    boot.material = kBoots;
    boxMinMax(boot, {-0.07, y - 0.065, 0.0}, {0.20, y + 0.065, 0.13});
    const std::string name = s > 0 ? "leg_left" : "leg_right";
    m.addNode(name, m.addMesh(meshAbout(name, {leg, boot}, hip)), hip, root);
  }

  {
    const V3 pivot{0, 0, 0.92};
    Prim p;
    p.material = kTrousers;
    box(p, {0, 0, 0.93}, {0.11, 0.19, 0.08});
    m.addNode("pelvis", m.addMesh(meshAbout("pelvis", {p}, pivot)), pivot, root);
  }

  {
    const V3 pivot{0, 0, 1.0};
    Prim vest;
    vest.material = kVest;
    loft(vest, rectRing(0, 0, 0.11, 0.175, 1.0), rectRing(0.01, 0, 0.13, 0.205, 1.32), true, false);
    loft(vest, rectRing(0.01, 0, 0.13, 0.205, 1.32), rectRing(-0.005, 0, 0.10, 0.215, 1.47), false,
         true);
    Prim stripes;
    stripes.material = kStripe;
    for (double z : {1.12, 1.24}) {
      // reflective bands on the front and back
      const double hx = 0.11 + (0.02) * (z - 1.0) / 0.32;
      const double hy = 0.175 + 0.03 * (z - 1.0) / 0.32;
      boxMinMax(stripes, {0.01 + hx - 0.004, -hy + 0.01, z},
                {0.01 + hx + 0.006, hy - 0.01, z + 0.04});
      boxMinMax(stripes, {0.01 - hx - 0.006, -hy + 0.01, z},
                {0.01 - hx + 0.004, hy - 0.01, z + 0.04});
    }
    m.addNode("torso", m.addMesh(meshAbout("torso", {vest, stripes}, pivot)), pivot, root);
  }

  {
    const V3 pivot{0, 0, 1.47};
    Prim skin;
    skin.material = kSkin;
    frustum(skin, {0, 0, 1.45}, {0, 0, 1.58}, 0.05, 0.048, 6, false, false);
    icosphere(skin, {0.01, 0, 1.655}, {0.10, 0.085, 0.115}, 1);
    box(skin, {0.112, 0, 1.645}, {0.012, 0.012, 0.02});  // nose, so the face reads
    Prim helmet;
    helmet.material = kHelmet;
    icosphere(helmet, {0.0, 0, 1.685}, {0.118, 0.102, 0.115}, 1, {}, [](V3 q) {
      q.z = std::max(q.z, 1.695);  // cut flat at the brim
      return q;
    });
    m.addNode("head", m.addMesh(meshAbout("head", {skin, helmet}, pivot)), pivot, root);
  }

  // arms: shoulder -> elbow -> hands on the box's sides
  for (double s : {1.0, -1.0}) {
    const std::string side = s > 0 ? "left" : "right";
    const V3 shoulder{0.0, 0.245 * s, 1.41}, elbow{0.05, 0.27 * s, 1.15},
        hand{0.29, 0.175 * s, 1.10};
    Prim upper;
    upper.material = kSleeve;
    beam(upper, shoulder + V3{0, 0, 0.04}, elbow, 0.10, 0.10, {1, 0, 0});
    const std::string un = "arm_" + side + "_upper";
    m.addNode(un, m.addMesh(meshAbout(un, {upper}, shoulder)), shoulder, root);
    Prim fore;
    fore.material = kSleeve;
    beam(fore, elbow, hand, 0.085, 0.085, {0, 0, 1});
    Prim palm;
    palm.material = kSkin;
    box(palm, hand + V3{0.03, -0.01 * s, 0}, {0.045, 0.025, 0.04});
    const std::string ln = "arm_" + side + "_lower";
    m.addNode(ln, m.addMesh(meshAbout(ln, {fore, palm}, elbow)), elbow, root);
  }

  {
    // the remote-control box, top tilted towards the operator
    Prim body;
    body.material = kBox;
    box(body, {0, 0, 0}, {0.085, 0.15, 0.035});
    frustum(body, {-0.06, 0.13, 0.035}, {-0.06, 0.13, 0.33}, 0.006, 0.004, 4, false, true);
    Prim controls;
    controls.material = kBoxDark;
    for (double y : {-0.08, 0.08}) {
      frustum(controls, {0.0, y, 0.035}, {0.0, y, 0.075}, 0.01, 0.008, 6, false, true);
      box(controls, {0.0, y, 0.08}, {0.014, 0.014, 0.008});
    }
    boxMinMax(controls, {0.035, -0.05, 0.035}, {0.075, 0.05, 0.039});  // display
    frustum(controls, {-0.06, 0.13, 0.035}, {-0.06, 0.13, 0.06}, 0.014, 0.012, 6, false, true);
    m.addNode("remote_control", m.addMesh({"remote_control", {body, controls}}), {0.34, 0, 1.10},
              root, quatAxisAngle({0, 1, 0}, deg(-25.0)));
  }
  return m;
}

Model makeStretcher() {
  Model m;
  m.name = "stretcher";
  enum { kAlu, kCanvas, kBlanket, kSkin, kBoots, kStrap };
  m.addMaterial({"aluminium", {0.55, 0.56, 0.58, 1}, 0.9, 0.35});
  m.addMaterial({"canvas", {0.18, 0.20, 0.10, 1}, 0.0, 0.9});
  m.addMaterial({"blanket", {0.20, 0.24, 0.32, 1}, 0.0, 0.95});
  m.addMaterial({"skin", {0.56, 0.36, 0.25, 1}, 0.0, 0.7});
  m.addMaterial({"boots", {0.025, 0.02, 0.015, 1}, 0.0, 0.6});
  m.addMaterial({"strap", {0.60, 0.35, 0.02, 1}, 0.0, 0.8});
  const int root = m.addNode("stretcher", -1, {}, -1);

  Prim alu;
  alu.material = kAlu;
  for (double y : {-0.28, 0.28}) {
    beam(alu, {-1.0, y, 0.16}, {1.0, y, 0.16}, 0.04, 0.04, {0, 0, 1});
    for (double x : {-0.68, 0.68})
      boxMinMax(alu, {x - 0.015, y - 0.015, 0.0}, {x + 0.015, y + 0.015, 0.14});
  }
  for (double x : {-0.86, 0.86})
    beam(alu, {x, -0.26, 0.16}, {x, 0.26, 0.16}, 0.03, 0.03, {0, 0, 1});
  Prim canvas;
  canvas.material = kCanvas;
  boxMinMax(canvas, {-0.86, -0.265, 0.155}, {0.86, 0.265, 0.175});
  m.addNode("frame", m.addMesh({"frame", {alu, canvas}}), {}, root);

  // the casualty, face up, head forwards (+x), under a blanket and two straps
  Prim blanket;
  blanket.material = kBlanket;
  loft(blanket, rectRing(-0.45, 0, 0.40, 0.19, 0.175), rectRing(-0.45, 0, 0.38, 0.16, 0.29), false,
       true);
  loft(blanket, rectRing(0.235, 0, 0.285, 0.235, 0.175), rectRing(0.235, 0, 0.27, 0.20, 0.38),
       false, true);
  Prim skin;
  skin.material = kSkin;
  icosphere(skin, {0.64, 0, 0.29}, {0.11, 0.09, 0.10}, 1);
  frustum(skin, {0.50, 0, 0.26}, {0.56, 0, 0.27}, 0.05, 0.05, 6, false, false);
  Prim boots;
  boots.material = kBoots;
  for (double y : {-0.09, 0.09})
    boxMinMax(boots, {-0.96, y - 0.055, 0.175}, {-0.85, y + 0.055, 0.31});
  Prim straps;
  straps.material = kStrap;
  boxMinMax(straps, {-0.55, -0.195, 0.172}, {-0.50, 0.195, 0.295});
  boxMinMax(straps, {0.15, -0.24, 0.172}, {0.20, 0.24, 0.385});
  m.addNode("person", m.addMesh({"person", {blanket, skin, boots, straps}}), {}, root);
  return m;
}

}  // namespace rcvsim::assetgen
