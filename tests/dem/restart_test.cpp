// A run saved to a restart file and resumed continues bit for bit.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <doctest/doctest.h>

#include "repose/dem/scenarios.h"

namespace {

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / name).string();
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
  CHECK_THROWS_WITH_AS(dem::World::loadRestart(path), doctest::Contains("format RST2, this build reads RST3"),
                       std::runtime_error);
  std::remove(path.c_str());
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
