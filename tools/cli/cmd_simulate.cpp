#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "errors.h"
#include "heap_config.h"
#include "heap_run.h"
#include "interrupt.h"
#include "json_config.h"

namespace repose::cli {

namespace fs = std::filesystem;

namespace {

struct SimulateOptions {
  std::string config;
  std::vector<std::string> sets;
  std::string out;
  int threads = -1;
  bool resume = false;
  bool json = false;
};

// "[lift] 0.212 / 0.96 s  KE/seed 3.1e-06 J  ETA 12 s" on one rewritten terminal line.
class ProgressLine {
 public:
  explicit ProgressLine(bool enabled) : enabled_(enabled) {}
  ~ProgressLine() {
    if (shown_) std::fputc('\n', stderr);
  }
  void operator()(const HeapProgress& p) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (p.stage != stage_) stage_ = p.stage, stageStart_ = now;
    if (now - last_ < std::chrono::milliseconds(200)) return;
    last_ = now;
    const double wall = std::chrono::duration<double>(now - stageStart_).count();
    const double eta = p.stageTime > 0 ? wall / p.stageTime * (p.stageLimit - p.stageTime) : 0;
    std::fprintf(stderr, "\r[%s] %.3f / %.2f s  KE/seed %.2e J  at most %.0f s left in stage   ", p.stage.c_str(),
                 p.stageTime, p.stageLimit, p.kineticEnergyPerSeed, eta);
    std::fflush(stderr);
    shown_ = true;
  }

 private:
  bool enabled_, shown_ = false;
  std::string stage_;
  std::chrono::steady_clock::time_point stageStart_{}, last_{};
};

// A `--set` the config cannot take is a mistake in the command, like an unknown option.
HeapConfig loadConfig(const SimulateOptions& o) {
  try {
    return loadHeapConfig(o.config, o.sets);
  } catch (const OverrideError& e) {
    throw UsageError(e.what());
  }
}

// Removes `dir` if it holds no file (a run that failed before writing one leaves no trace).
void removeIfNoFiles(const fs::path& dir) {
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec))
    if (!it->is_directory()) return;
  if (!ec) fs::remove_all(dir, ec);
}

// The rendered views' angle beside the geometric one, with each view's fit warnings: the image
// angle is what a calibration on photos compares, and a view that fits badly says why it differs.
void printImageAngle(const nlohmann::json& result) {
  if (!result.contains("image")) {
    std::printf("image repose angle: not rendered (output/render is false)\n");
    return;
  }
  const auto& image = result["image"];
  if (image.contains("error")) {
    std::printf("image repose angle: not measured (%s)\n", image["error"].get<std::string>().c_str());
    return;
  }
  const auto number = [&](const char* key) { return image[key].is_number() ? image[key].get<double>() : std::nan(""); };
  std::printf("image repose angle: mean %.2f° over %zu views (SD %.2f°, SE %.2f°, span %.2f°)\n", number("mean_deg"),
              image["n_views"].get<std::size_t>(), number("sd_deg"), number("se_deg"), number("span_deg"));
  for (const auto& v : image["views"])
    for (const auto& w : v["warnings"])
      std::printf("warning: view at %g°: %s\n", v["azimuth_deg"].get<double>(), w.get<std::string>().c_str());
}

void runSimulate(const SimulateOptions& o) {
  const HeapConfig config = loadConfig(o);
  const fs::path out = o.out.empty() ? fs::path(config.name + "-out") : fs::path(o.out);
  if (!o.resume && fs::exists(out / "result.json"))
    throw UsageError(out.string() + " already holds a result.json; choose another --out, or --resume");
  if (!o.resume && fs::exists(out / "progress.json"))
    throw UsageError(out.string() + " holds an unfinished run; add --resume to continue it");
  if (o.resume && !fs::exists(out / "progress.json"))
    std::fprintf(stderr, "repose: warning: %s holds no run to resume; starting a fresh one\n", out.c_str());
  const bool outExisted = fs::exists(out);

  // SIGINT/SIGTERM end the stage at a checkpoint (--resume goes on from there), also when the
  // run was started with SIGINT ignored. The guard ends with this function.
  const InterruptGuard interrupts;
  ProgressLine progress(!o.json && ::isatty(STDERR_FILENO));
  HeapRunControl control;
  control.outDir = out;
  control.resume = o.resume;
  control.threads = o.threads;
  control.interrupted = &InterruptGuard::flag();
  control.progress = [&](const HeapProgress& p) { progress(p); };
  nlohmann::json result;
  try {
    result = runHeapTest(config, control);
  } catch (const HeapOutDirMismatch& e) {
    throw UsageError(e.what());
  } catch (...) {
    if (!outExisted) removeIfNoFiles(out);
    throw;
  }

  if (o.json) {
    std::cout << result.dump(2) << '\n';
    return;
  }
  const auto& g = result["geometric"];
  std::printf("\n%s: %d seeds, %d spheres, dt %.3g s, %.3f s simulated in %.1f s\n", config.name.c_str(),
              result["seeds"].get<int>(), result["spheres"].get<int>(), result["time_step_s"].get<double>(),
              result["simulated_s"].get<double>(), result["wall_s"].get<double>());
  for (const auto& s : result["stages"])
    std::printf("  %-12s %9lld steps  %7.3f s simulated  %7.1f s wall  ended by %s\n",
                s["name"].get<std::string>().c_str(), s["steps"].get<long long>(), s["simulated_s"].get<double>(),
                s["wall_s"].get<double>(), s["ended_by"].get<std::string>().c_str());
  std::printf("geometric repose angle: left %.2f°, right %.2f°, mean %.2f° (SD over slices %.2f°)\n",
              g["left_deg"].get<double>(), g["right_deg"].get<double>(), g["mean_deg"].get<double>(),
              g["sd_deg"].get<double>());
  printImageAngle(result);
  for (const auto& w : result["warnings"]) std::printf("warning: %s\n", w.get<std::string>().c_str());
  std::printf("results in %s\n", (out / "result.json").c_str());
}

}  // namespace

void addSimulateCommand(CLI::App& app) {
  auto o = std::make_shared<SimulateOptions>();
  auto* sub = app.add_subcommand("simulate", "Simulate the bottomless-cylinder heap test and measure the heap");
  sub->add_option("config", o->config, "heap-test config (JSON; docs/CONFIG.md)")->required()->check(CLI::ExistingFile);
  sub->add_option("--set", o->sets, "override one config key: key=value (repeatable)");
  sub->add_option("--out", o->out, "output folder (default: <name>-out, <name> being the config's name or file stem)");
  sub->add_option("--threads", o->threads, "OpenMP threads (default: the config's solver/threads)")
      ->check(CLI::Range(0, 1024));
  sub->add_flag("--resume", o->resume, "continue an interrupted run in --out after its last finished stage");
  sub->add_flag("--json", o->json, "print result.json");
  sub->callback([o] { runSimulate(*o); });
}

}  // namespace repose::cli
