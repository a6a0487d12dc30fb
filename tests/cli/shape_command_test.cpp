// `repose shape` refuses seed sizes its model cannot fill before any work: swapped axes, sizes
// outside what a particle can be, a thickness the voxel grid cannot resolve.
#include <filesystem>
#include <fstream>
#include <string>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "run_command.h"

namespace fs = std::filesystem;

namespace {

fs::path scratch(const char* name) {
  const auto d = fs::temp_directory_path() / (std::string("repose-shape-") + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

}  // namespace

TEST_CASE("shape: axes out of order are refused before any file is written, from flags and from a config") {
  const auto dir = scratch("axes");
  const auto out = dir / "swap.json";
  // The review's probe: 14.6 s, a 107-MB STL and a -40 % clump, exit 0.
  const auto r = runRepose("shape --length-mm 4 --width-mm 9 --thickness-mm 22 --spheres 10 -o '" + out.string() + "'");
  CHECK(r.exitCode == 2);
  CHECK(r.err ==
        "repose: error: --length-mm 4, --width-mm 9, --thickness-mm 22 mm: the length must be the longest side and the "
        "thickness the shortest (L >= W >= T)\n");
  CHECK(fs::is_empty(dir));
  const auto config = dir / "seed.json";
  std::ofstream(config) << nlohmann::json{{"seed", {{"length_mm", 22}, {"width_mm", 4}, {"thickness_mm", 9}}}}.dump();
  const auto c = runRepose("shape '" + config.string() + "' --spheres 10 -o '" + out.string() + "'");
  CHECK(c.exitCode == 1);
  CHECK(c.err.find(config.string() + ": /seed/length_mm 22, /seed/width_mm 4, /seed/thickness_mm 9 mm: the length") !=
        std::string::npos);
  CHECK_FALSE(fs::exists(out));
  fs::remove_all(dir);
}

TEST_CASE("shape: sizes are bounded, with a short message, and the thickness must span the voxel grid") {
  const auto dir = scratch("sizes");
  const auto out = dir / "s.json";
  // The review's probe: "error +52481315528642.48 %", exit 0: the 4.64 mm thickness spans no voxel.
  const auto huge =
      runRepose("shape --length-mm 1e9 --width-mm 9.3 --thickness-mm 4.64 --spheres 10 -o '" + out.string() + "'");
  CHECK(huge.exitCode == 2);
  CHECK(huge.err.find("--length-mm: Value 1e9 not in range") != std::string::npos);
  const auto needle =
      runRepose("shape --length-mm 800 --width-mm 9.3 --thickness-mm 4.64 --spheres 10 -o '" + out.string() + "'");
  CHECK(needle.exitCode == 2);
  CHECK(needle.err ==
        "repose: error: --thickness-mm 4.64 mm spans 0.696 of the 120 voxels along the length (at least 2 needed): "
        "raise the voxel count (at most 400) or give a less elongated seed\n");
  // A negative size: one short line (CLI::PositiveNumber printed DBL_MAX in 309 digits).
  const auto negative =
      runRepose("shape --length-mm 22 --width-mm 9 --thickness-mm -1 --spheres 10 -o '" + out.string() + "'");
  CHECK(negative.exitCode == 2);
  CHECK(negative.err.find("--thickness-mm: Value -1 not in range") != std::string::npos);
  CHECK(negative.err.size() < 120);
  CHECK(fs::is_empty(dir));
  fs::remove_all(dir);
}
