// End to end, headless, with scripted commands: breaking through, fragments, towing, carrying.
#include <gtest/gtest.h>

#include "rcvsim/sim/autopilot.h"
#include "rcvsim/sim/simulation.h"
#include "rcvsim/vehicle/tracked_vehicle.h"
#include "simulation_fixture.h"

namespace rcvsim {
namespace {

SimulationDef flatYard() {
  SimulationDef def;
  def.world.terrain.procedural.amplitude = 0;
  return def;
}

PropDef woodWall(double x) {
  PropDef wall;
  wall.name = "door";
  wall.kind = PropKind::Wall;
  wall.pose.position = Vec3(x, 0, 0);
  wall.pose.orientation = yawRotation(M_PI / 2);  // its length across the vehicle's path
  wall.size = {2.0, 0.05, 2.0};
  wall.breakable = Breakable{Material::Wood, 1500.0};
  return wall;
}

int countRole(const SimSnapshot& snap, BodyRole role) {
  return int(std::count_if(snap.bodies.begin(), snap.bodies.end(),
                           [&](const BodySnapshot& b) { return b.role == role; }));
}

// drives at full throttle into a wood wall 5 m ahead; returns how far the vehicle got
double ramWall(bool spike, SimulationDef def = flatYard()) {
  def.props.push_back(woodWall(5.0));
  def.tools.spike = spike;
  const std::unique_ptr<Simulation> made = test::buildSimulation(def, makeFlatTerrain(81, 41, 0.5));
  Simulation& sim = *made;
  ControlFrame go;
  go.throttle = 1;
  while (sim.time() < 8) sim.step(go);
  EXPECT_EQ(sim.prop("door")->broken, spike);
  return sim.vehicle().chassisPose().position.x();
}

TEST(Breach, SpikeBreaksAWoodWallThatStopsTheVehicleWithoutIt) {
  EXPECT_GT(ramWall(true), 8.0) << "through the wall";
  EXPECT_LT(ramWall(false), 5.0) << "held by the wall";
}

TEST(Breach, FragmentsDisappearAfterTheirLifetimes) {
  SimulationDef def = flatYard();
  def.props.push_back(woodWall(5.0));
  def.tools.spike = true;
  const std::unique_ptr<Simulation> made = test::buildSimulation(def, makeFlatTerrain(81, 41, 0.5));
  Simulation& sim = *made;
  ControlFrame go;
  go.throttle = 1;
  double broke_at = -1;
  bool expired = false;
  while (sim.time() < 20) {
    sim.step(sim.time() < 6 ? go : ControlFrame{});
    for (const Event& e : sim.events()) {
      if (const auto* broke = e.get<BreakData>()) {
        broke_at = e.time;
        EXPECT_GT(broke->energy, 1500.0);
        EXPECT_EQ(broke->material, Material::Wood);
        EXPECT_EQ(broke->part, VehiclePart::Spike);
        EXPECT_EQ(broke->prop, sim.prop("door")->id);
        EXPECT_EQ(e.source, EventSource::Trainee);
      }
      if (e.kind() == EventKind::FragmentsExpired) {
        expired = true;
        // lifetimes are drawn from 4..8 s
        EXPECT_GE(e.time - broke_at, 4.0);
        EXPECT_LE(e.time - broke_at, 8.0 + 1e-6);
      }
    }
    if (broke_at > 0 && std::abs(sim.time() - broke_at - 1.0) < 1e-9) {
      EXPECT_GT(countRole(sim.snapshot(), BodyRole::Fragment), 8);
    }
  }
  ASSERT_GT(broke_at, 0);
  EXPECT_TRUE(expired);
  EXPECT_EQ(countRole(sim.snapshot(), BodyRole::Fragment), 0);
}

TEST(Towing, TowsACarTenMetresWithinTheRopeLength) {
  SimulationDef def = flatYard();
  PropDef car;
  car.name = "car";
  car.kind = PropKind::Car;
  car.pose.position = Vec3(-5.0, 0, 0);
  car.size = {4.0, 1.7, 1.4};
  car.mass_kg = 1200;
  car.towable = Towable{Vec3(2.0, 0, -0.3)};  // the front tow eye, in the car's frame
  def.props.push_back(car);
  const std::unique_ptr<Simulation> made =
      test::buildSimulation(def, makeFlatTerrain(121, 41, 0.5));
  Simulation& sim = *made;
  ScriptedAutopilot script(
      {ScriptCommand{0.5, {}, {}, {}, {}, kButtonTow}, ScriptCommand{1.0, 1.0f, 0.0f, {}, {}, 0}});
  const double start = -5.0;
  double worst_stretch = 0;
  bool taut = false, attached = false;
  while (sim.time() < 14) {
    sim.step(script.next(sim.time()));
    for (const Event& e : sim.events()) {
      taut |= e.kind() == EventKind::RopeTaut;
      attached |= e.kind() == EventKind::Attach;
    }
    const RopeState rope = sim.rope();
    if (rope.length > 0) worst_stretch = std::max(worst_stretch, rope.distance - rope.length);
  }
  EXPECT_TRUE(attached);
  EXPECT_TRUE(taut);
  ASSERT_TRUE(sim.prop("car")->towed);
  const double moved = sim.physics().pose(sim.prop("car")->body).position.x() - start;
  EXPECT_GT(moved, 10.0);
  EXPECT_LT(worst_stretch, 0.05) << "the rope holds its length";
}

// The tow prompt is the rope's reach, from the tow eye to the prop's anchor, and nothing else: a
// crate in a ditch 2 m below the vehicle, its anchor 2.5 m from the eye, is offered (the prompts
// were found by a box query around the vehicle, which reached 1 m below it and tested every
// ground triangle under it each frame). Beyond the rope's 4 m nothing is offered.
TEST(Towing, APropIsOfferedWhereverItLiesWithinTheRopesReach) {
  for (const double behind : {3.5, 6.5}) {
    SimulationDef def = flatYard();
    PropDef crate;
    crate.name = "crate";
    crate.kind = PropKind::Crate;
    crate.pose.position = Vec3(-behind, 0, 0);
    crate.size = {1.0, 1.0, 0.4};
    crate.mass_kg = 200;
    crate.towable = Towable{Vec3(0.5, 0, 0.2)};  // its front top edge
    def.props.push_back(crate);
    Heightfield ground = makeFlatTerrain(81, 41, 0.5);
    for (int row = 0; row < ground.rows; ++row)
      for (int column = 0; column < ground.columns; ++column)
        if (ground.minX() + column * ground.spacing < -2.25)
          ground.heights[size_t(row * ground.columns + column)] = -2.0;
    const std::unique_ptr<Simulation> made = test::buildSimulation(def, ground);
    Simulation& sim = *made;
    for (int i = 0; i < 120; ++i) sim.step(ControlFrame{});
    const bool offered = sim.hold().tow_in_reach == sim.prop("crate")->id;
    EXPECT_EQ(offered, behind < 5) << "a crate " << behind << " m behind";
  }
}

TEST(Carrying, PicksUpAStretcherCarriesItTenMetresAndSetsItDownOnTheRight) {
  SimulationDef def = flatYard();
  PropDef stretcher;
  stretcher.name = "stretcher";
  stretcher.kind = PropKind::Stretcher;
  stretcher.pose.position = Vec3(0, 2.5, 0);
  stretcher.size = {2.0, 0.6, 0.4};
  stretcher.mass_kg = 90;
  stretcher.carryable = true;
  def.props.push_back(stretcher);
  def.tools.shield = true;
  const std::unique_ptr<Simulation> made =
      test::buildSimulation(def, makeFlatTerrain(121, 41, 0.5));
  Simulation& sim = *made;
  ScriptedAutopilot script({ScriptCommand{0.5, {}, {}, {}, {}, kButtonCarry},
                            ScriptCommand{1.0, 1.0f, 0.0f, {}, {}, 0},
                            ScriptCommand{9.0, 0.0f, 0.0f, {}, {}, 0},
                            ScriptCommand{11.0, {}, {}, {}, {}, kButtonCarry}});
  bool rode_on_deck = false;
  while (sim.time() < 13) {
    sim.step(script.next(sim.time()));
    if (sim.time() > 5 && sim.time() < 6) {
      ASSERT_TRUE(sim.prop("stretcher")->carried);
      const Pose deck = sim.vehicle().chassisPose();
      const Vec3 local = deck.orientation.inverse() *
                         (sim.physics().pose(sim.prop("stretcher")->body).position - deck.position);
      rode_on_deck = local.z() > 1.2 && std::abs(local.y()) < 0.1;
    }
  }
  EXPECT_TRUE(rode_on_deck);
  const PropState* s = sim.prop("stretcher");
  EXPECT_FALSE(s->carried);
  const Pose vehicle = sim.vehicle().chassisPose();
  const Vec3 at = sim.physics().pose(s->body).position;
  const Vec3 local = vehicle.orientation.inverse() * (at - vehicle.position);
  EXPECT_LT(local.y(), -1.0) << "set down on the right";
  EXPECT_LT(std::abs(local.x()), 1.0);
  EXPECT_GT(at.x(), 10.0) << "carried ten metres";
  EXPECT_LT(at.z(), 0.5) << "resting on the ground";
}

}  // namespace
}  // namespace rcvsim

namespace rcvsim {
namespace {

TEST(Breach, ADroppedCrateBreaksOnTheGroundAndAGentleOneDoesNot) {
  for (double height : {12.0, 0.2}) {
    SimulationDef def = flatYard();
    PropDef crate;
    crate.name = "crate";
    crate.kind = PropKind::Crate;
    crate.pose.position = Vec3(6, 0, height);
    crate.mass_kg = 60;
    crate.breakable = Breakable{Material::Wood, 1500.0};
    def.props.push_back(crate);
    const std::unique_ptr<Simulation> made =
        test::buildSimulation(def, makeFlatTerrain(81, 41, 0.5));
    Simulation& sim = *made;
    while (sim.time() < 3) sim.step(ControlFrame{});
    EXPECT_EQ(sim.prop("crate")->broken, height > 1.0) << "dropped from " << height << " m";
  }
}

}  // namespace
}  // namespace rcvsim
