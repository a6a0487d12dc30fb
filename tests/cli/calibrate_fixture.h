#pragma once
// The tiny calibration the calibrate tests run (150 seeds of 5 spheres, short stages), and
// helpers to write its config and read what a workdir holds.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "run_command.h"

namespace calibrate_fixture {

namespace fs = std::filesystem;
using nlohmann::json;

inline fs::path freshDir(const std::string& name) {
  const auto d = fs::temp_directory_path() / ("repose-calib-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// One viewing plane for the geometric angle: quarter wedges of a heap this small can hold too few
// profile points for a slope (tests/cli/simulate_test.cpp, tinyConfig).
inline const json kTinySimulation = json::parse(R"({
  "name": "tiny", "seed": {"spheres": 5}, "fill": {"count": 150}, "measure": {"azimuth_slices": 1},
  "stages": {"settle": {"min_time_s": 0.02, "max_time_s": 0.15},
             "heap_settle": {"min_time_s": 0.02, "max_time_s": 0.2}},
  "output": {"render": false}, "solver": {"threads": 1}})");

// A calibration of the seed-seed static friction alone that runs only the ascent (3 steps) and a
// verification of 2 repeats at a given point: 5 runs, unrendered, so on the geometric angle.
inline json tinyCalibration() {
  return {
      {"simulation", kTinySimulation},
      {"response", "geometric"},
      {"target", {{"mean_deg", 20.0}, {"sd_deg", 1.5}, {"n", 5}}},
      {"factors", json::array({{{"name", "A"}, {"key", "/seed_seed/static_friction"}, {"low", 0.3}, {"high", 0.5}}})},
      {"screening", {{"skip", true}, {"significant", {"A"}}}},
      {"ascent", {{"steps", 2}}},
      {"surface", {{"skip", true}}},
      {"verification", {{"repeats", 2}, {"point", {{"A", 0.4}}}}},
      {"executor", {{"jobs", 2}}}};
}

inline fs::path writeConfig(const fs::path& dir, const json& config) {
  const auto file = dir / "calibrate.json";
  std::ofstream(file) << config.dump(2);
  return file;
}

// Writes `config` into `dir` and runs `repose calibrate` on it in `workdir`, with `flags`.
inline CommandResult calibrate(const fs::path& dir, const json& config, const fs::path& workdir,
                               const std::string& flags = "") {
  return runRepose("calibrate '" + writeConfig(dir, config).string() + "' --workdir '" + workdir.string() + "'" +
                   flags);
}

inline std::map<std::string, fs::file_time_type> finishedRuns(const fs::path& workdir) {
  std::map<std::string, fs::file_time_type> done;
  if (!fs::exists(workdir / "runs")) return done;
  for (const auto& e : fs::directory_iterator(workdir / "runs")) {
    const auto r = e.path() / "result.json";
    if (!fs::exists(r)) continue;
    std::ifstream in(r);
    if (json::parse(in, nullptr, false).value("complete", false)) done[e.path().filename()] = fs::last_write_time(r);
  }
  return done;
}

}  // namespace calibrate_fixture

using namespace calibrate_fixture;
