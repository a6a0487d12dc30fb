#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <doctest/doctest.h>

#include "read_whole.h"
#include "repose/dem/atomic_file.h"
#include "repose/dem/output.h"
#include "repose/dem/scenarios.h"
#include "scratch_dir.h"

namespace fs = std::filesystem;
using namespace repose;

namespace {

dem::World smallBed() {
  dem::BedDef def;
  def.bodies = 8;
  return dem::makeBoxBed(def);
}

}  // namespace

TEST_CASE("dem atomic file: a file or directory named <path>.tmp is left alone and the write succeeds") {
  const ScratchDir dir("repose-dem-atomic-tmp-name-");
  const dem::World world = smallBed();
  // A directory where a fixed temporary name would be opened.
  const fs::path csv = dir.path() / "state.csv";
  fs::create_directory(csv.string() + ".tmp");
  dem::writeSpheresCsv(world, csv.string());
  CHECK(readWhole(csv).rfind("x,y,z,radius,vx,vy,vz,clump\n", 0) == 0);
  CHECK(fs::is_directory(csv.string() + ".tmp"));
  // A file another writer is filling under that name.
  const fs::path restart = dir.path() / "state.restart";
  const fs::path other = restart.string() + ".tmp";
  std::ofstream(other) << "another writer's bytes";
  world.saveRestart(restart.string());
  CHECK(dem::World::loadRestart(restart.string()).stateHash() == world.stateHash());
  CHECK(readWhole(other) == "another writer's bytes");
  CHECK(dir.entries() == 4);
}

TEST_CASE("dem atomic file: a write that throws leaves the old file and no temporary") {
  const ScratchDir dir("repose-dem-atomic-throw-");
  const fs::path file = dir.path() / "out.txt";
  dem::writeFileAtomically(file, "old");
  CHECK_THROWS_WITH_AS(dem::writeFileAtomically(file,
                                                [](std::ostream& out) {
                                                  out << "half of the new";
                                                  throw std::runtime_error("the writer failed");
                                                }),
                       "the writer failed", std::runtime_error);
  CHECK(readWhole(file) == "old");
  CHECK(dir.entries() == 1);
}

TEST_CASE("dem atomic file: threads writing one path each leave a whole file and no temporary") {
  const ScratchDir dir("repose-dem-atomic-threads-");
  const fs::path file = dir.path() / "shared.txt";
  const std::size_t size = 1 << 16;
  const int threads = 4, writes = 25;
  std::vector<std::string> contents;
  for (int t = 0; t < threads; ++t) contents.emplace_back(size, static_cast<char>('a' + t));
  std::vector<std::string> errors(threads);
  {
    std::vector<std::jthread> pool;
    for (int t = 0; t < threads; ++t)
      pool.emplace_back([&, t] {
        try {
          for (int k = 0; k < writes; ++k) dem::writeFileAtomically(file, contents[t]);
        } catch (const std::exception& e) {
          errors[t] = e.what();
        }
      });
  }
  for (const std::string& e : errors) CHECK(e == "");
  const std::string text = readWhole(file);
  CHECK(text.size() == size);
  CHECK(text == std::string(size, text.empty() ? 'a' : text[0]));
  CHECK(dir.entries() == 1);
}

TEST_CASE("dem atomic file: errors name the path and the reason") {
  const ScratchDir dir("repose-dem-atomic-errors-");
  CHECK_THROWS_WITH_AS(dem::writeFileAtomically(dir.path(), "x"),
                       (dir.path().string() + ": is a directory; give a file name").c_str(), std::runtime_error);
  const fs::path plain = dir.path() / "plain";
  dem::writeFileAtomically(plain, "x");
  CHECK_THROWS_WITH_AS(dem::writeFileAtomically(plain / "below.txt", "y"),
                       (plain.string() + ": cannot create directory: Not a directory").c_str(), std::runtime_error);
  // Parent directories are created.
  dem::writeFileAtomically(dir.path() / "a" / "b" / "c.txt", "z");
  CHECK(readWhole(dir.path() / "a" / "b" / "c.txt") == "z");
}
