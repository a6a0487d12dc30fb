// A run saved to a restart file and resumed continues bit for bit.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include <doctest/doctest.h>

#include "repose/dem/scenarios.h"
#include "same_mass_properties.h"

using namespace repose;

namespace {

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / name).string();
}

// A restart file of an earlier format in tests/data/dem, checked against what its writer printed:
// the step count, the touching pairs and the digest, and that it resumes integrating the
// orientations of single spheres as its writer did (RST3 and RST4 writers integrated every one).
dem::World loadOldRestart(const std::string& name, std::int64_t steps, std::size_t contacts, std::uint64_t digest,
                          bool sphereOrientation = true) {
  dem::World old = dem::World::loadRestart(std::string(REPOSE_TEST_DATA_DIR) + "/dem/" + name);
  CHECK(old.stepCount() == steps);
  CHECK(old.contactCount() == contacts);
  CHECK(old.stateHash() == digest);
  CHECK(old.definition().sphereOrientation == sphereOrientation);
  return old;
}

}  // namespace

TEST_CASE("dem restart: resuming from a restart file reproduces the uninterrupted run exactly") {
  dem::BedDef def;
  def.bodies = 120;
  def.spheresPerClump = 4;
  def.radius = 2e-3;
  def.spacing = 1.05;
  def.initialSpeed = 0.5;
  def.world.contact.rolling = "type_c";
  dem::World world = dem::makeBoxBed(def);
  // A cylinder around the bed, moving up, so wall history and wall motion are part of the state.
  const Eigen::Vector3d centre = 0.5 * world.wallPlane(1).point;
  world.addCylinder(
      {Eigen::Vector3d(centre.x(), centre.y(), 0), 0.72 * centre.x() * 2, 0.03, 1, Eigen::Vector3d(0, 0, 0.2)});
  for (int k = 0; k < 700; ++k) world.step();
  const std::string path = tempPath("repose_dem_restart_test.bin");
  world.saveRestart(path);
  for (int k = 0; k < 900; ++k) world.step();
  dem::World resumed = dem::World::loadRestart(path);
  CHECK(resumed.stepCount() == 700);
  for (int k = 0; k < 900; ++k) resumed.step();
  CHECK(resumed.stepCount() == world.stepCount());
  CHECK(resumed.time() == world.time());
  CHECK(resumed.stateHash() == world.stateHash());
  CHECK(resumed.wallCylinder(6).base.z() == world.wallCylinder(6).base.z());
  std::remove(path.c_str());
}

TEST_CASE("dem restart: a file that is not a restart is rejected with its name") {
  const std::string path = tempPath("repose_dem_not_a_restart.bin");
  { std::ofstream(path) << "hello"; }
  CHECK_THROWS_WITH_AS(dem::World::loadRestart(path), doctest::Contains(path.c_str()), std::runtime_error);
  std::remove(path.c_str());
  CHECK_THROWS_WITH_AS(dem::World::loadRestart(path), doctest::Contains("cannot open"), std::runtime_error);
}

TEST_CASE("dem restart: a file from another format version is rejected as such, not as garbage") {
  dem::BedDef def;
  def.bodies = 8;
  dem::World world = dem::makeBoxBed(def);
  const std::string path = tempPath("repose_dem_restart_old_format.bin");
  world.saveRestart(path);
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(14);
    f.put('2');  // the format version before the contact-pass change
  }
  CHECK_THROWS_WITH_AS(dem::World::loadRestart(path), doctest::Contains("format RST2, this build reads RST3 to RST6"),
                       std::runtime_error);
  std::remove(path.c_str());
}

TEST_CASE("dem restart: a clump type of an unknown material is rejected with the file, the type and the id") {
  dem::World world;
  const dem::MaterialId m = world.addMaterial({});
  // A radius no other field holds, to find the type's record in the file.
  const double radius = 1.2345678901e-3;
  world.addClump(world.addClumpType({{Eigen::Vector3d::Zero()}, {radius}}, m), dem::ClumpInit{});
  const std::string path = tempPath("repose_dem_restart_bad_material.bin");
  world.saveRestart(path);
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::size_t at = bytes.find(std::string(reinterpret_cast<const char*>(&radius), sizeof radius));
  REQUIRE(at != std::string::npos);
  // Before the radius: its count, the centre and its count, then the type's material id.
  const std::size_t materialAt = at - 8 - sizeof(Eigen::Vector3d) - 8 - sizeof(dem::MaterialId);
  dem::MaterialId stored = 99;
  bytes.copy(reinterpret_cast<char*>(&stored), sizeof stored, materialAt);
  REQUIRE(stored == m);
  const dem::MaterialId unknown = 7;
  bytes.replace(materialAt, sizeof unknown, reinterpret_cast<const char*>(&unknown), sizeof unknown);
  { std::ofstream(path, std::ios::binary) << bytes; }
  const std::string expected = path + ": clump type 0: unknown material id 7";
  CHECK_THROWS_WITH_AS(dem::World::loadRestart(path), doctest::Contains(expected.c_str()), std::runtime_error);
  std::remove(path.c_str());
}

// tests/data/dem/rst3_type_c.restart: 40 clumps of 3 spheres (BedDef, r 2 mm, spacing 1.05,
// initial speed 0.5 m/s, rolling type C) after 11,619 steps, 40 touching pairs, written in format
// RST3 by libdem at 3f7627c, which printed its stateHash 5c59ecdad8bbb760.
TEST_CASE("dem restart: a format RST3 file of the previous version resumes with its rolling springs") {
  // The digest covers the tangential and the rolling springs of every contact, as in RST3.
  dem::World old = loadOldRestart("rst3_type_c.restart", 11619, 40, 0x5c59ecdad8bbb760ull);
  // Saved again (RST6) and resumed, it continues as the world read from RST3 does.
  const std::string path = tempPath("repose_dem_restart_from_rst3.bin");
  old.saveRestart(path);
  dem::World resaved = dem::World::loadRestart(path);
  CHECK(resaved.stateHash() == old.stateHash());
  for (int k = 0; k < 500; ++k) {
    old.step();
    resaved.step();
  }
  CHECK(resaved.stateHash() == old.stateHash());
  std::remove(path.c_str());
}

// tests/data/dem/rst5_clumps.restart: 40 clumps of 3 spheres (BedDef, r 2 mm, spacing 1.01, initial
// speed 1 m/s) after advance(30000), 67 touching pairs, written in format RST5 by libdem at c967896,
// which printed its stateHash 678bd861819fe8ac and, after advance(500) more, c5fc7e88ecd85fd0. RST5
// held no mass properties: the types are integrated again on loading, as their writer made them.
TEST_CASE("dem restart: a format RST5 file of clumps goes on bit for bit as its writer did") {
  dem::World old = loadOldRestart("rst5_clumps.restart", 30000, 67, 0x678bd861819fe8acull, false);
  const std::string path = tempPath("repose_dem_restart_from_rst5.bin");
  old.saveRestart(path);
  dem::World resaved = dem::World::loadRestart(path);
  CHECK(resaved.stateHash() == old.stateHash());
  old.advance(500);
  resaved.advance(500);
  CHECK(old.stateHash() == 0xc5fc7e88ecd85fd0ull);
  CHECK(resaved.stateHash() == old.stateHash());
  std::remove(path.c_str());
}

TEST_CASE("dem restart: scaled clump types resume bit for bit, with their scaled mass properties") {
  dem::WorldDef def;
  dem::World world(def);
  const auto m = world.addMaterial({8.4e6, 0.35, 461});
  world.setPairProperties(m, m, {0.41, 0.4, 0.05});
  dem::ClumpShape base;
  base.centres = {{-1.2e-3, 0, 0}, {0, 0.2e-3, 0}, {1.2e-3, 0, 0.1e-3}};
  base.radii = {1.0e-3, 1.3e-3, 0.9e-3};
  const std::vector<double> factors{0.9, 1.0, 1.13, 1.27};
  const std::vector<dem::ClumpTypeId> types = world.addScaledClumpTypes(base, factors, m);
  world.addPlane({Eigen::Vector3d::Zero(), {0, 0, 1}, m, Eigen::Vector3d::Zero()});
  for (std::size_t i = 0; i < 12; ++i) {
    const Eigen::Vector3d at(6e-3 * static_cast<double>(i % 3), 4e-3 * static_cast<double>((i / 3) % 2),
                             3e-3 + 6e-3 * static_cast<double>(i / 6));
    world.addClump(types[i % types.size()],
                   dem::Pose{at, Eigen::Quaterniond(Eigen::AngleAxisd(0.3 * i, Eigen::Vector3d::UnitY()))});
  }
  world.advance(30000);
  CHECK(world.contactCount() > 0);
  const std::string path = tempPath("repose_dem_restart_scaled.bin");
  world.saveRestart(path);
  dem::World resumed = dem::World::loadRestart(path);
  REQUIRE(resumed.clumpTypeCount() == types.size());
  for (const dem::ClumpTypeId t : types) {
    CAPTURE(t);
    checkSameBits(world.clumpTypeMassProperties(t), resumed.clumpTypeMassProperties(t));
  }
  CHECK(resumed.stateHash() == world.stateHash());
  world.advance(1000);
  resumed.advance(1000);
  CHECK(resumed.stateHash() == world.stateHash());
  std::remove(path.c_str());
}

// tests/data/dem/rst4_single_spheres.restart: 60 single spheres (BedDef, r 3 mm, spacing 1.02,
// initial speed 2 m/s, rolling type A) after advance(1500), 15 touching pairs, written in format
// RST4 by libdem at 5a5e2f2, which printed its stateHash 2da31810870ce5d3 and, after advance(500)
// more, 0724ce49bb41dd3d. That build integrated every orientation. Its state after those 500
// steps is in rst4_single_spheres_after500.txt. Since the contact pass sums a body's column terms
// apart from its own terms (docs/DEM.md, "Determinism and threads") the run goes on to rounding,
// no longer to the bit: over the 500 steps the differences were at most 0 in the positions,
// 3e-17 m/s in the velocities, 5e-15 rad/s in the angular velocities (of up to 75 rad/s) and
// 1e-16 in the quaternions; the tolerances below are about a thousand times those.
TEST_CASE("dem restart: a format RST4 file of single spheres goes on as its writer did, orientations included") {
  dem::World old = loadOldRestart("rst4_single_spheres.restart", 1500, 15, 0x2da31810870ce5d3ull);
  old.advance(500);
  std::ifstream in(std::string(REPOSE_TEST_DATA_DIR) + "/dem/rst4_single_spheres_after500.txt");
  REQUIRE(in);
  std::string line;
  std::size_t bodies = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    std::size_t b = 0;
    Eigen::Vector3d x, v, w;
    Eigen::Quaterniond q;
    row >> b >> x.x() >> x.y() >> x.z() >> v.x() >> v.y() >> v.z() >> w.x() >> w.y() >> w.z() >> q.w() >> q.x() >>
        q.y() >> q.z();
    REQUIRE(row);
    REQUIRE(b < old.bodyCount());
    CAPTURE(b);
    CHECK((old.bodyCentreOfMass(b) - x).cwiseAbs().maxCoeff() <= 1e-13);
    CHECK((old.bodyVelocity(b) - v).cwiseAbs().maxCoeff() <= 1e-13);
    CHECK((old.bodyAngularVelocity(b) - w).cwiseAbs().maxCoeff() <= 1e-11);
    CHECK((old.bodyPose(b).orientation.coeffs() - q.coeffs()).cwiseAbs().maxCoeff() <= 1e-13);
    ++bodies;
  }
  CHECK(bodies == old.bodyCount());
}

TEST_CASE("dem restart: a world saved before its first step resumes exactly too") {
  dem::BedDef def;
  def.bodies = 40;
  def.initialSpeed = 0.5;
  dem::World world = dem::makeBoxBed(def);
  const std::string path = tempPath("repose_dem_restart_fresh.bin");
  world.saveRestart(path);
  dem::World resumed = dem::World::loadRestart(path);
  for (int k = 0; k < 300; ++k) {
    world.step();
    resumed.step();
  }
  CHECK(resumed.stateHash() == world.stateHash());
  std::remove(path.c_str());
}

TEST_CASE("dem restart: single spheres resume with their orientation integrated or not, as saved") {
  for (const bool sphereOrientation : {false, true}) {
    dem::BedDef def;
    def.bodies = 60;
    def.initialSpeed = 2.0;
    def.spacing = 1.02;
    def.world.contact.rolling = "type_a";
    def.world.sphereOrientation = sphereOrientation;
    dem::World world = dem::makeBoxBed(def);
    world.advance(400);
    const std::string path = tempPath("repose_dem_restart_orientation.bin");
    world.saveRestart(path);
    dem::World resumed = dem::World::loadRestart(path);
    CHECK(resumed.definition().sphereOrientation == sphereOrientation);
    world.advance(600);
    resumed.advance(600);
    CHECK(resumed.stateHash() == world.stateHash());  // the hash covers the orientations
    std::remove(path.c_str());
  }
}
