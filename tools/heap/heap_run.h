#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "heap_config.h"
#include "repose/dem/clump_shape.h"

namespace repose::cli {

/// Where a running heap test is, for a progress display.
struct HeapProgress {
  std::string stage;                ///< "fill", "settle", "lift", "heap_settle"
  double stageTime = 0;             ///< simulated time in this stage [s]
  double stageLimit = 0;            ///< the stage's time limit [s]
  double kineticEnergyPerSeed = 0;  ///< [J]
};

struct HeapRunControl {
  std::filesystem::path outDir;  ///< result.json, final state, restart files
  bool resume = false;           ///< continue after the last finished stage of an earlier run in outDir
  int threads = -1;              ///< OpenMP threads; −1 = the config's
  std::function<void(const HeapProgress&)> progress;  ///< called every few hundred steps
  const std::atomic<bool>* interrupted = nullptr;     ///< set from a signal handler: stop cleanly
};

/// The seed's multi-sphere shape for a config: its template file, or the parametric seed of
/// the config's size filled with its sphere count.
dem::ClumpShape seedShapeFor(const HeapConfig& config);

/// Runs the bottomless-cylinder test (fill → settle → lift → heap settle) and measures the heap.
/// Writes outDir/result.json (atomically; "complete": false when interrupted), the final state
/// (final_state.csv, final_0.vtp + final.pvd) and a restart file after each stage. Returns the
/// result JSON. Throws on bad input or an unstable run (the message names the config key that sets
/// the step); a fresh run checks its time step (requireUsableTimeStep) before it writes anything.
nlohmann::json runHeapTest(const HeapConfig& config, const HeapRunControl& control);

/// Thrown when HeapRunControl::interrupted stopped the run; result.json says what was done.
struct HeapInterrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Thrown when HeapRunControl::resume finds in outDir a run of another configuration.
struct HeapOutDirMismatch : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace repose::cli
