// World API: input checks, contact model names, the instability guard, moving walls, outputs.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <doctest/doctest.h>

#include "repose/dem/output.h"
#include "repose/dem/scenarios.h"
#include "repose/dem/world.h"
#include "same_mass_properties.h"

using namespace repose;

namespace {

std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("dem world: an unknown contact sub-model name throws and lists the valid ones") {
  dem::WorldDef def;
  def.contact.rolling = "type_b";
  CHECK_THROWS_WITH_AS(dem::World{def},
                       doctest::Contains("unknown rolling model \"type_b\"; valid: \"none\", \"type_a\", \"type_c\""),
                       std::invalid_argument);
  def = {};
  def.contact.tangential = "hooke";
  CHECK_THROWS_WITH_AS(dem::World{def}, doctest::Contains("valid: \"mindlin\", \"mindlin_projected\", \"none\""),
                       std::invalid_argument);
}

TEST_CASE("dem world: non-physical materials and pairs are rejected with the value") {
  dem::World w;
  CHECK_THROWS_WITH_AS(w.addMaterial({-1, 0.3, 1000}), doctest::Contains("shear modulus"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(w.addMaterial({1e6, 0.6, 1000}), doctest::Contains("Poisson"), std::invalid_argument);
  const auto m = w.addMaterial({});
  CHECK_THROWS_WITH_AS(w.setPairProperties(m, m, {1.2, 0.5, 0}), doctest::Contains("restitution"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(w.setPairProperties(m, m, {0.5, -0.1, 0}), doctest::Contains("static friction"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(w.setPairProperties(m, 7, {}), doctest::Contains("unknown material"), std::invalid_argument);
  CHECK_THROWS_AS(w.addClumpType({{Eigen::Vector3d::Zero()}, {-1e-3}}, m), std::invalid_argument);
  CHECK_THROWS_AS(w.addClump(3, dem::Pose{}), std::invalid_argument);
  CHECK_THROWS_AS(w.addCylinder({Eigen::Vector3d::Zero(), -1, 1, m}), std::invalid_argument);
}

TEST_CASE("dem world: the default time step is 20 % of the Rayleigh step of the smallest sphere") {
  dem::World w;
  const auto m = w.addMaterial({8.4e6, 0.35, 461.5});
  w.addClumpType({{Eigen::Vector3d::Zero(), Eigen::Vector3d(1e-3, 0, 0)}, {2e-3, 1e-3}}, m);
  const double tR = M_PI * 1e-3 * std::sqrt(461.5 / 8.4e6) / (0.1631 * 0.35 + 0.8766);
  CHECK(w.timeStep() == doctest::Approx(0.2 * tR).epsilon(1e-12));
}

TEST_CASE("dem world: a time step far too large stops the run with advice to reduce it") {
  dem::BedDef def;
  def.bodies = 64;
  def.spacing = 1.0;
  def.jitter = 0;
  def.initialSpeed = 2;
  def.world.timeStep = 2e-3;  // ~100 × the Rayleigh step
  dem::World world = dem::makeBoxBed(def);
  CHECK_THROWS_WITH_AS(for (int k = 0; k < 2000; ++k) world.step(), doctest::Contains("reduce the time step"),
                       std::runtime_error);
}

TEST_CASE("dem world: a body faster than maxSpeed stops the run, named by its public number") {
  // Body 0 is added first but lies in the highest cell, so the spatial re-sort stores it last:
  // the message must still call it body 0, and advance() must stop at the step it went too fast.
  for (const bool chunked : {false, true}) {
    dem::WorldDef def;
    def.maxSpeed = 1;
    def.gravity.setZero();
    dem::World w(def);
    const auto m = w.addMaterial({});
    const auto t = w.addClumpType({{Eigen::Vector3d::Zero()}, {1e-3}}, m);
    w.addClump(t, dem::Pose{Eigen::Vector3d(0.5, 0.5, 0.5)});
    w.addClump(t, dem::Pose{Eigen::Vector3d(0, 0, 0)});
    w.addClump(t, dem::Pose{Eigen::Vector3d(0.01, 0, 0)});
    w.setBodyVelocity(0, {2, 0, 0}, Eigen::Vector3d::Zero());
    std::string message;
    try {
      chunked ? w.advance(50) : w.step();
    } catch (const std::runtime_error& e) {
      message = e.what();
    }
    CHECK(message.find("at step 1 (t = ") != std::string::npos);
    CHECK(message.find("body 0 moves at 2") != std::string::npos);
    CHECK(w.stepCount() == 1);
  }
}

TEST_CASE("dem world: a body that goes too fast within a run of steps stops every thread at that step") {
  // Gravity along x takes body 1 past maxSpeed at the 5th step of advance(50), long before any
  // sphere leaves its skin: the steps run in one parallel region on 2 and 3 threads, and every
  // thread must stop there, as on 1.
  auto run = [](int threads) {
    dem::WorldDef def;
    def.maxSpeed = 0.01;
    def.gravity = {1, 0, 0};
    def.timeStep = 1e-4;
    def.threads = threads;
    def.parallelThreshold = 0;
    dem::World w(def);
    const auto m = w.addMaterial({});
    const auto t = w.addClumpType({{Eigen::Vector3d::Zero()}, {1e-3}}, m);
    for (int k = 0; k < 6; ++k) w.addClump(t, dem::Pose{Eigen::Vector3d(0.01 * k, 0.1 * (k % 2), 0)});
    w.setBodyVelocity(1, {0.00955, 0, 0}, Eigen::Vector3d::Zero());
    std::string message;
    try {
      w.advance(50);
    } catch (const std::runtime_error& e) {
      message = e.what();
    }
    CHECK(w.profile().listRebuilds == 1);  // the first list only: the 5 steps were one run
    return std::make_pair(message, w.stepCount());
  };
  const auto one = run(1);
  CHECK(one.first.find("body 1 moves at") != std::string::npos);
  CHECK(one.second == 5);  // 0.00955 m/s + 1 m/s^2 * 0.1 ms per step passes 0.01 m/s at the 5th step
  CHECK(run(2) == one);
  CHECK(run(3) == one);
}

TEST_CASE("dem world: a clump keeps its template geometry and reports its pose back") {
  dem::World w;
  const auto m = w.addMaterial({});
  const dem::ClumpShape shape = dem::seedLikeClump(6, 2e-3);
  const auto t = w.addClumpType(shape, m);
  dem::Pose pose;
  pose.position = {0.1, 0.2, 0.3};
  pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(0, 1, 1).normalized()));
  const auto b = w.addClump(t, pose);
  for (std::size_t k = 0; k < shape.radii.size(); ++k) {
    const Eigen::Vector3d expected = pose.position + pose.orientation * shape.centres[k];
    CHECK((w.spherePosition(k) - expected).norm() < 1e-15);
    CHECK(w.sphereRadius(k) == shape.radii[k]);
    CHECK(w.sphereBody(k) == b);
  }
  const dem::Pose back = w.bodyPose(b);
  CHECK((back.position - pose.position).norm() < 1e-15);
  CHECK(back.orientation.angularDistance(pose.orientation) < 1e-12);
}

TEST_CASE("dem world: a ball resting in a lifted cylinder stays on the plate while the cylinder rises past it") {
  dem::WorldDef def;
  dem::World w(def);
  const auto seed = w.addMaterial({8.4e6, 0.35, 461.5}), steel = w.addMaterial({8.2e10, 0.28, 7850});
  w.setPairProperties(seed, steel, {0.49, 0.4, 0.05});
  const auto t = w.addClumpType({{Eigen::Vector3d::Zero()}, {3e-3}}, seed);
  w.addPlane({Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 1), steel});
  const auto cyl = w.addCylinder({Eigen::Vector3d::Zero(), 0.0031, 0.02, steel});
  w.addClump(t, dem::Pose{Eigen::Vector3d(0, 0, 3e-3)});
  CHECK(w.runUntilAtRest(1e-12, 0.5).reason == dem::StopReason::criterion);
  w.setWallVelocity(cyl, {0, 0, 0.5});
  w.runUntil([](const dem::World&) { return false; }, 0.06);
  CHECK(w.wallCylinder(cyl).base.z() == doctest::Approx(0.03).epsilon(0.01));
  CHECK(std::abs(w.spherePosition(0).z() - 3e-3) < 1e-4);
}

TEST_CASE("dem output: CSV snapshot has the shared header and one row per sphere") {
  dem::BedDef def;
  def.bodies = 8;
  def.spheresPerClump = 2;
  dem::World world = dem::makeBoxBed(def);
  const auto path = std::filesystem::temp_directory_path() / "repose_dem_snapshot.csv";
  dem::writeSpheresCsv(world, path.string());
  const std::string text = readFile(path);
  CHECK(text.rfind("x,y,z,radius,vx,vy,vz,clump\n", 0) == 0);
  std::istringstream lines(text);
  std::string line;
  std::getline(lines, line);
  std::size_t rows = 0;
  while (std::getline(lines, line)) {
    double v[8];
    CHECK(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2], &v[3], &v[4], &v[5], &v[6],
                      &v[7]) == 8);
    CHECK(v[3] == doctest::Approx(world.sphereRadius(rows)));
    CHECK(v[7] == static_cast<double>(world.sphereBody(rows)));
    ++rows;
  }
  CHECK(rows == world.sphereCount());
  std::filesystem::remove(path);
}

TEST_CASE("dem output: VTK series writes spheres, walls and a pvd listing every frame") {
  dem::BedDef def;
  def.bodies = 8;
  dem::World world = dem::makeBoxBed(def);
  world.addCylinder({Eigen::Vector3d::Zero(), 0.035, 0.21, 1});
  const auto dir = std::filesystem::temp_directory_path() / "repose_dem_vtk";
  std::filesystem::remove_all(dir);
  dem::VtkSeries series(dir.string(), "bed");
  series.write(world);
  for (int k = 0; k < 10; ++k) world.step();
  series.write(world);
  CHECK(std::filesystem::exists(dir / "bed_00001.vtp"));
  CHECK(std::filesystem::exists(dir / "bed_walls_00001.vtp"));
  const std::string pvd = readFile(dir / "bed.pvd");
  CHECK(pvd.find("bed_00000.vtp") != std::string::npos);
  CHECK(pvd.find("bed_walls_00001.vtp") != std::string::npos);
  const std::string vtp = readFile(dir / "bed_00000.vtp");
  CHECK(vtp.find("NumberOfPoints=\"8\"") != std::string::npos);
  CHECK(vtp.find("Name=\"radius\"") != std::string::npos);
  CHECK(vtp.find("Name=\"velocity\"") != std::string::npos);
  CHECK(vtp.find("Name=\"clump\"") != std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST_CASE("dem world: a single sphere's orientation is integrated only on request, and nothing else reads it") {
  dem::BedDef bed;
  bed.bodies = 300;
  bed.radius = 2e-3;
  bed.spacing = 1.02;
  bed.initialSpeed = 3.0;  // a granular gas: the spheres collide and spin up
  bed.world.contact.rolling = "type_a";
  auto run = [&](bool sphereOrientation, std::vector<Eigen::Quaterniond>& before) {
    bed.world.sphereOrientation = sphereOrientation;
    dem::World w = dem::makeBoxBed(bed);
    before.clear();
    for (std::size_t b = 0; b < w.bodyCount(); ++b) before.push_back(w.bodyPose(b).orientation);
    w.advance(700);
    w.step();  // both paths of the drift: within advance and on its own
    w.advance(700);
    return w;
  };
  std::vector<Eigen::Quaterniond> startOff, startOn;
  const dem::World off = run(false, startOff), on = run(true, startOn);
  REQUIRE(off.bodyCount() == on.bodyCount());
  double turned = 0, spin = 0;
  for (std::size_t b = 0; b < off.bodyCount(); ++b) {
    CHECK(off.bodyCentreOfMass(b) == on.bodyCentreOfMass(b));  // bit for bit
    CHECK(off.bodyVelocity(b) == on.bodyVelocity(b));
    CHECK(off.bodyAngularVelocity(b) == on.bodyAngularVelocity(b));
    CHECK(off.bodyPose(b).orientation.coeffs() == startOff[b].coeffs());
    turned = std::max(turned, on.bodyPose(b).orientation.angularDistance(startOn[b]));
    spin = std::max(spin, on.bodyAngularVelocity(b).norm());
  }
  CHECK(spin > 1);       // rad/s: the gas did spin the spheres up
  CHECK(turned > 1e-3);  // rad: and with sphereOrientation they turned
}

TEST_CASE("dem world: with sphereOrientation a freely spinning sphere turns by its spin times the time") {
  dem::WorldDef def;
  def.gravity.setZero();
  def.sphereOrientation = true;
  dem::World w(def);
  const auto m = w.addMaterial({8.4e6, 0.35, 461.5});
  const auto t = w.addClumpType({{Eigen::Vector3d::Zero()}, {3e-3}}, m);
  const Eigen::Vector3d omega(3, -4, 12);  // |ω| = 13 rad/s
  dem::ClumpInit init;
  init.angularVelocity = omega;
  const auto b = w.addClump(t, init);
  w.advance(10000);
  w.step();
  const Eigen::Quaterniond expected(Eigen::AngleAxisd(omega.norm() * w.time(), omega.normalized()));
  CHECK(w.bodyPose(b).orientation.angularDistance(expected) < 1e-9);
  CHECK(w.bodyAngularVelocity(b).isApprox(omega, 1e-15));
}

// The two spring updates differ only where the contact normal turns: on a plane the normal part
// that mindlin_projected drops is rounding, and it must give the same bounce as mindlin.
TEST_CASE("dem world: mindlin_projected bounces off a plane as mindlin does, and a restart keeps it") {
  auto bounce = [](const std::string& tangential) {
    dem::WorldDef def;
    def.contact.tangential = tangential;
    def.contact.rolling = "none";
    def.gravity.setZero();
    dem::World w(def);
    const auto seed = w.addMaterial({8.4e6, 0.35, 461.5}), steel = w.addMaterial({8.2e10, 0.28, 7850});
    w.setPairProperties(seed, steel, {0.49, 0.4, 0.05});
    const auto t = w.addClumpType({{Eigen::Vector3d::Zero()}, {3e-3}}, seed);
    w.addPlane({Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 1), steel});
    // Oblique enough to stick for part of the impact and slide for the rest.
    w.addClump(t, dem::ClumpInit{dem::Pose{Eigen::Vector3d(0, 0, 3.05e-3)}, Eigen::Vector3d(0.2, 0.1, -1.0)});
    w.advance(3000);
    return w;
  };
  const dem::World rotated = bounce("mindlin"), projected = bounce("mindlin_projected");
  REQUIRE(rotated.bodyVelocity(0).z() > 0.1);         // it has left the plane
  CHECK(rotated.bodyAngularVelocity(0).norm() > 10);  // rad/s: friction spun it up
  CHECK((projected.bodyVelocity(0) - rotated.bodyVelocity(0)).norm() < 1e-9 * rotated.bodyVelocity(0).norm());
  CHECK((projected.bodyAngularVelocity(0) - rotated.bodyAngularVelocity(0)).norm() <
        1e-9 * rotated.bodyAngularVelocity(0).norm());

  dem::BedDef bed;
  bed.bodies = 60;
  bed.initialSpeed = 1.0;
  bed.world.contact.tangential = "mindlin_projected";
  dem::World world = dem::makeBoxBed(bed);
  world.advance(500);
  const std::string path = (std::filesystem::temp_directory_path() / "repose_dem_projected.restart").string();
  world.saveRestart(path);
  dem::World resumed = dem::World::loadRestart(path);
  std::remove(path.c_str());
  CHECK(resumed.definition().contact.tangential == "mindlin_projected");
  world.advance(300);
  resumed.advance(300);
  CHECK(resumed.stateHash() == world.stateHash());
}

// A sphere at rest never leaves its skin, so its list is never rebuilt: a wall that travels many
// skins towards it must still find it (the walls' own Verlet list, neighbour_list.cpp).
TEST_CASE("dem world: a plane and a cylinder that travel many skins still push a sphere at rest") {
  auto pushed = [](bool cylinder) {
    dem::WorldDef def;
    def.gravity.setZero();
    dem::World w(def);
    const auto seed = w.addMaterial({8.4e6, 0.35, 461.5}), steel = w.addMaterial({8.2e10, 0.28, 7850});
    w.setPairProperties(seed, steel, {0.5, 0.4, 0.0});
    const auto t = w.addClumpType({{Eigen::Vector3d::Zero()}, {3e-3}}, seed);
    w.addClump(t, dem::Pose{Eigen::Vector3d(0, 0, 0.01)});
    if (cylinder)  // its inner face 10 mm from the sphere's centre, coming along +x
      w.addCylinder({Eigen::Vector3d(0.01, 0, 0), 0.02, 0.02, steel, Eigen::Vector3d(0.5, 0, 0)});
    else  // 10 mm below the sphere's centre, coming up
      w.addPlane({Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 1), steel, Eigen::Vector3d(0, 0, 0.5)});
    w.runUntil([](const dem::World&) { return false; }, 0.03);
    return w.bodyVelocity(0);
  };
  const Eigen::Vector3d byPlane = pushed(false), byCylinder = pushed(true);
  CHECK(byPlane.z() > 0.5);  // m/s: bounced off the wall at 0.5 m/s, faster than the wall
  CHECK(byCylinder.x() > 0.5);
  CHECK(std::abs(byCylinder.y()) < 1e-9);  // pushed along the cylinder's motion only
}

namespace {

// Templates of every kind addClumpType takes: clumps of 6 and 10 spheres, a dumbbell, a sphere.
std::vector<dem::ClumpShape> mixedTemplates() {
  std::vector<dem::ClumpShape> shapes{dem::seedLikeClump(6, 2e-3), dem::seedLikeClump(10, 1.5e-3)};
  shapes.push_back({{Eigen::Vector3d(-1e-3, 0, 0), Eigen::Vector3d(1.5e-3, 0.2e-3, 0)}, {1.2e-3, 0.9e-3}});
  shapes.push_back({{Eigen::Vector3d(0.1e-3, 0, 0)}, {2e-3}});
  return shapes;
}

}  // namespace

TEST_CASE("dem world: clump types added together match those added one by one, to the bit, on 1-3 threads") {
  const std::vector<dem::ClumpShape> shapes = mixedTemplates();
  dem::World one;
  const auto m1 = one.addMaterial({8.4e6, 0.35, 461.5});
  for (const dem::ClumpShape& s : shapes) one.addClumpType(s, m1);
  dem::Pose pose;
  pose.position = {0.01, 0.02, 0.03};
  pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  for (int threads = 1; threads <= 3; ++threads) {
    CAPTURE(threads);
    dem::WorldDef def;
    def.threads = threads;
    dem::World together(def);
    const auto m = together.addMaterial({8.4e6, 0.35, 461.5});
    const std::vector<dem::ClumpTypeId> ids = together.addClumpTypes(shapes, m);
    REQUIRE(ids.size() == shapes.size());
    REQUIRE(together.clumpTypeCount() == shapes.size());
    for (std::size_t k = 0; k < shapes.size(); ++k) {
      CAPTURE(k);
      CHECK(ids[k] == k);
      checkSameBits(together.clumpTypeMassProperties(ids[k]),
                    one.clumpTypeMassProperties(static_cast<dem::ClumpTypeId>(k)));
    }
    // What the stored type derives from them (principal frame, sphere offsets) places a body the same.
    dem::World a, b;
    const auto ma = a.addMaterial({}), mb = b.addMaterial({});
    const auto ta = a.addClumpTypes({shapes[1]}, ma).front();
    const auto tb = b.addClumpType(shapes[1], mb);
    a.addClump(ta, pose);
    b.addClump(tb, pose);
    for (std::size_t s = 0; s < a.sphereCount(); ++s) CHECK(a.spherePosition(s) == b.spherePosition(s));
    CHECK(a.bodyCentreOfMass(0) == b.bodyCentreOfMass(0));
  }
}

TEST_CASE("dem world: clump types added together add none when one template is bad, and the error names it") {
  std::vector<dem::ClumpShape> shapes = mixedTemplates();
  shapes[2].radii[1] = -1e-3;
  dem::WorldDef def;
  def.threads = 2;
  dem::World w(def);
  const auto m = w.addMaterial({});
  CHECK_THROWS_WITH_AS(w.addClumpTypes(shapes, m), doctest::Contains("addClumpTypes: template 2: "),
                       std::invalid_argument);
  CHECK(w.clumpTypeCount() == 0);
  CHECK_THROWS_WITH_AS(w.addClumpTypes(mixedTemplates(), m + 1), doctest::Contains("unknown material id"),
                       std::invalid_argument);
  CHECK(w.clumpTypeCount() == 0);
  CHECK(w.addClumpTypes({}, m).empty());
}

TEST_CASE("dem world: scaled clump types have the integral's mass properties of their enlarged shapes") {
  const std::vector<double> factors{0.8, 1.0, 1.37};
  for (const dem::ClumpShape& base : mixedTemplates()) {
    CAPTURE(base.radii.size());
    dem::World scaled, integrated;
    const auto ms = scaled.addMaterial({8.4e6, 0.35, 461.5}), mi = integrated.addMaterial({8.4e6, 0.35, 461.5});
    const std::vector<dem::ClumpTypeId> ids = scaled.addScaledClumpTypes(base, factors, ms);
    REQUIRE(ids.size() == factors.size());
    for (std::size_t k = 0; k < factors.size(); ++k) {
      CAPTURE(factors[k]);
      CHECK(ids[k] == k);
      const dem::ClumpShape enlarged = dem::scaledClumpShape(base, factors[k]);
      for (std::size_t s = 0; s < base.radii.size(); ++s) {
        CHECK(enlarged.radii[s] == base.radii[s] * factors[k]);
        CHECK(enlarged.centres[s] == base.centres[s] * factors[k]);
      }
      const dem::MassProperties& a = scaled.clumpTypeMassProperties(ids[k]);
      const dem::MassProperties& b = integrated.clumpTypeMassProperties(integrated.addClumpType(enlarged, mi));
      // The integral of the enlarged shape samples it on a grid enlarged alike: rounding apart.
      const double size = factors[k] * 1e-3;
      CHECK(a.volume == doctest::Approx(b.volume).epsilon(1e-12));
      CHECK(a.mass == doctest::Approx(b.mass).epsilon(1e-12));
      CHECK((a.centreOfMass - b.centreOfMass).norm() <= 1e-12 * size);
      CHECK((a.inertia - b.inertia).norm() <= 1e-11 * b.inertia.norm());
      CHECK((a.principalMoments - b.principalMoments).norm() <= 1e-11 * b.principalMoments.norm());
      // A body of each is placed alike: the same radii, sphere centres to rounding.
      dem::Pose pose;
      pose.position = {0.01, 0.02, 0.03};
      pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
      dem::World pa, pb;
      const auto ma = pa.addMaterial({}), mb = pb.addMaterial({});
      pa.addClump(pa.addScaledClumpTypes(base, {factors[k]}, ma).front(), pose);
      pb.addClump(pb.addClumpType(enlarged, mb), pose);
      for (std::size_t s = 0; s < pa.sphereCount(); ++s) {
        CHECK(pa.sphereRadius(s) == pb.sphereRadius(s));
        CHECK((pa.spherePosition(s) - pb.spherePosition(s)).norm() <= 1e-12 * size);
      }
    }
  }
}

TEST_CASE("dem world: scaled clump types add none when a factor or the base is bad, and the error names it") {
  dem::World w;
  const auto m = w.addMaterial({});
  const dem::ClumpShape base = mixedTemplates()[2];
  for (const double bad : {0.0, -1.0, std::numeric_limits<double>::infinity(), std::nan("")}) {
    CAPTURE(bad);
    CHECK_THROWS_WITH_AS(w.addScaledClumpTypes(base, {1.0, bad}, m),
                         doctest::Contains("addScaledClumpTypes: factor 1 is "), std::invalid_argument);
    CHECK(w.clumpTypeCount() == 0);
  }
  dem::ClumpShape broken = base;
  broken.radii[0] = 0;
  CHECK_THROWS_WITH_AS(w.addScaledClumpTypes(broken, {1.0}, m),
                       doctest::Contains("addScaledClumpTypes: base: computeMassProperties: sphere 0 has radius"),
                       std::invalid_argument);
  // A single sphere is not integrated: its message carries only the caller's prefix.
  const dem::ClumpShape brokenSphere{{Eigen::Vector3d::Zero()}, {-1e-3}};
  CHECK_THROWS_WITH_AS(w.addScaledClumpTypes(brokenSphere, {1.0}, m),
                       doctest::Contains("addScaledClumpTypes: base: sphere 0 has radius"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(w.addClumpType(brokenSphere, m), doctest::Contains("addClumpType: sphere 0 has radius"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(w.addClumpTypes({base, brokenSphere}, m),
                       doctest::Contains("addClumpTypes: template 1: sphere 0 has radius"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(w.addScaledClumpTypes(base, {1.0}, m + 1),
                       doctest::Contains("addScaledClumpTypes: unknown material id"), std::invalid_argument);
  CHECK(w.clumpTypeCount() == 0);
  CHECK(w.addScaledClumpTypes(base, {}, m).empty());
}

TEST_CASE("dem world: scaled clump types added one call at a time are those added in one call") {
  const std::vector<dem::ClumpShape> bases = mixedTemplates();
  const std::vector<double> factors{0.9, 1.2, 1.05};
  dem::World together, heavyAlone, oneByOne;
  const auto mt = together.addMaterial({8.4e6, 0.35, 461.5});
  const auto mh = heavyAlone.addMaterial({8.4e6, 0.35, 900});
  const auto mo = oneByOne.addMaterial({8.4e6, 0.35, 461.5}), moHeavy = oneByOne.addMaterial({8.4e6, 0.35, 900});
  const std::vector<dem::ClumpTypeId> seeds = together.addScaledClumpTypes(bases[0], factors, mt);
  const std::vector<dem::ClumpTypeId> others = heavyAlone.addScaledClumpTypes(bases[1], factors, mh);
  for (std::size_t i = 0; i < factors.size(); ++i) {
    CAPTURE(i);
    // Another base, and the same base with another density, in between: the integral kept from
    // one call must not serve another base or density.
    const dem::ClumpTypeId other = oneByOne.addScaledClumpTypes(bases[1], {factors[i]}, moHeavy).front();
    const dem::ClumpTypeId heavySeed = oneByOne.addScaledClumpTypes(bases[0], {factors[i]}, moHeavy).front();
    const dem::ClumpTypeId seed = oneByOne.addScaledClumpTypes(bases[0], {factors[i]}, mo).front();
    checkSameBits(oneByOne.clumpTypeMassProperties(other), heavyAlone.clumpTypeMassProperties(others[i]));
    checkSameBits(oneByOne.clumpTypeMassProperties(seed), together.clumpTypeMassProperties(seeds[i]));
    CHECK(oneByOne.clumpTypeMassProperties(heavySeed).mass ==
          doctest::Approx(together.clumpTypeMassProperties(seeds[i]).mass * 900 / 461.5).epsilon(1e-12));
  }
}
