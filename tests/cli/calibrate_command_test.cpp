// repose calibrate / run-point on a tiny heap test (150 seeds of 5 spheres, short stages): the
// run management (plan, skip, flock, kill -9 and resume, Slurm), not the physics.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>
#include <vector>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "calibrate_fixture.h"
#include "run_command.h"

namespace fs = std::filesystem;
using nlohmann::json;

TEST_CASE("calibrate: --plan writes the next stage's manifest, run-point runs one point once") {
  const auto dir = freshDir("plan");
  const auto config = writeConfig(dir, tinyCalibration());
  const auto work = dir / "work";
  auto r = runRepose("calibrate '" + config.string() + "' --workdir '" + work.string() + "' --plan --json");
  REQUIRE_MESSAGE(r.exitCode == 0, r.err);
  const auto plan = json::parse(r.out);
  CHECK(plan["pending"] == 3);
  const fs::path manifest = plan["manifest"].get<std::string>();
  CHECK(manifest == work / "manifests" / "ascent.json");
  CHECK(finishedRuns(work).empty());  // planning runs nothing

  // Two run-point processes on the same point at once: the flock lets one run it, the other
  // waits and finds it done; the result is written once.
  const std::string cmd = std::string("'") + REPOSE_EXE + "' run-point '" + manifest.string() + "' 0 --threads 1";
  const auto out1 = dir / "out1", out2 = dir / "out2";
  const int rc = std::system(
      (cmd + " >'" + out1.string() + "' 2>&1 & " + cmd + " >'" + out2.string() + "' 2>&1; s=$?; wait $! && exit $s")
          .c_str());
  REQUIRE(rc == 0);
  const std::string both = readWhole(out1) + readWhole(out2);
  CHECK(both.find("run " + json::parse(readWhole(manifest))["runs"][0].get<std::string>() + " finished") !=
        std::string::npos);
  CHECK(both.find("was finished by another process") != std::string::npos);
  const auto done = finishedRuns(work);
  REQUIRE(done.size() == 1);
  r = runRepose("run-point '" + manifest.string() + "' 0");
  CHECK(r.exitCode == 0);
  CHECK(r.out.find("done already") != std::string::npos);
  CHECK(finishedRuns(work) == done);
  r = runRepose("calibrate '" + config.string() + "' --workdir '" + work.string() + "' --plan --json");
  CHECK(json::parse(r.out)["pending"] == 2);

  r = runRepose("run-point '" + manifest.string() + "' 7");
  CHECK(r.exitCode == 2);
  CHECK(r.err.find("outside") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("calibrate: kill -9 and rerun finishes without redoing finished runs") {
  const auto dir = freshDir("resume");
  const auto config = writeConfig(dir, tinyCalibration());
  const auto work = dir / "work";
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    ::setpgid(0, 0);
    ::execl(REPOSE_EXE, REPOSE_EXE, "calibrate", config.c_str(), "--workdir", work.c_str(), "--json",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Kill the calibration (and its running points) as soon as at least one run has finished.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (finishedRuns(work).empty() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ::kill(-pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  const auto before = finishedRuns(work);
  REQUIRE(!before.empty());
  CHECK_FALSE(fs::exists(work / "report.json"));

  const auto r = runRepose("calibrate '" + config.string() + "' --workdir '" + work.string() + "' --json");
  REQUIRE_MESSAGE(r.exitCode == 0, r.err);
  const auto after = finishedRuns(work);
  CHECK(after.size() == 5);
  for (const auto& run : before) {
    const auto& hash = run.first;  // not a structured binding: clang 14 cannot capture one
    const auto& mtime = run.second;
    REQUIRE(after.count(hash) == 1);
    CHECK_MESSAGE(after.at(hash) == mtime, "run " << hash << " was recomputed");
  }
  const auto report = json::parse(r.out);
  CHECK(report["verification"]["values_deg"].size() == 2);
  CHECK(report["verification"]["seeds"] == json::array({1001, 1002}));
  CHECK(report["ascent"]["design"]["runs"].size() == 3);
  for (const char* f : {"report.json", "report.md", "report.html", "calibrated.json"}) CHECK(fs::exists(work / f));
  // The runs did not render: the report says so and how to turn it on, rather than leaving it out.
  const std::string md = readWhole(work / "report.md");
  CHECK(md.find("## Rendered heaps (verification runs)") != std::string::npos);
  CHECK(md.find("were not rendered") != std::string::npos);
  CHECK(md.find("\"verification\": {\"render\": true}") != std::string::npos);
  std::ifstream calibrated(work / "calibrated.json");
  CHECK(json::parse(calibrated)["seed_seed"]["static_friction"] == 0.4);

  // A third run finds everything done and starts no run.
  const auto again = runRepose("calibrate '" + config.string() + "' --workdir '" + work.string() + "'");
  CHECK(again.exitCode == 0);
  CHECK(again.err.find("runs to do") == std::string::npos);
  CHECK(finishedRuns(work) == after);
  fs::remove_all(dir);
}

TEST_CASE("calibrate: a bad config names the key") {
  const auto dir = freshDir("bad");
  auto c = tinyCalibration();
  c["factors"][0]["key"] = "/seed_seed/no_such_key";
  auto r = calibrate(dir, c, dir / "w");
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("/factors/0/key") != std::string::npos);
  c = tinyCalibration();
  c["screening"]["alpah"] = 0.1;
  r = calibrate(dir, c, dir / "w");
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("/screening/alpah") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("calibrate: a stage through a real single-node Slurm (--executor slurm)") {
  if (::geteuid() != 0) {
    MESSAGE("skipped: the local Slurm cluster needs root (scripts/slurm-local.sh)");
    return;
  }
  const auto dir = freshDir("slurm");
  const std::string state = (dir / "slurm").string();
  const std::string script = std::string(REPOSE_SOURCE_DIR) + "/scripts/slurm-local.sh";
  std::string started;
  {
    FILE* p = ::popen(("bash '" + script + "' start '" + state + "' 2>&1").c_str(), "r");
    REQUIRE(p != nullptr);
    char buf[512];
    while (std::fgets(buf, sizeof buf, p)) started += buf;
    if (::pclose(p) != 0) {
      MESSAGE("skipped: Slurm could not be installed or started: " << started);
      return;
    }
  }
  const auto at = started.rfind("SLURM_CONF=");
  REQUIRE(at != std::string::npos);
  const std::string conf = started.substr(at + 11, started.find('\n', at) - at - 11);
  ::setenv("SLURM_CONF", conf.c_str(), 1);  // sbatch, run by repose, finds the cluster here
  auto c = tinyCalibration();
  c["surface"] = {{"skip", true}, {"ranges", {{"A", {0.3, 0.5}}}}};  // ranges given: no ascent
  const auto config = writeConfig(dir, c);
  const auto work = dir / "work";
  const auto r =
      runRepose("calibrate '" + config.string() + "' --workdir '" + work.string() + "' --executor slurm --json");
  std::system(("bash '" + script + "' stop '" + state + "'").c_str());
  ::unsetenv("SLURM_CONF");
  REQUIRE_MESSAGE(r.exitCode == 0, r.err);
  const auto report = json::parse(r.out);
  CHECK(report["verification"]["values_deg"].size() == 2);
  CHECK(report["ascent"]["skipped"] == true);
  CHECK(fs::exists(work / "slurm" / "verification.sbatch"));
  CHECK(finishedRuns(work).size() == 2);
  fs::remove_all(dir);
}

TEST_CASE("calibrate: replicate fills run each design point once per seed, and the ascent picks on their mean") {
  const auto dir = freshDir("replicates");
  auto c = tinyCalibration();
  c["ascent"]["replicates"] = 2;
  const auto workdir = dir / "w";
  const auto r = calibrate(dir, c, workdir, " --json");
  REQUIRE_MESSAGE(r.exitCode == 0, r.err);
  const json report = json::parse(r.out);
  const auto& runs = report["ascent"]["design"]["runs"];
  REQUIRE(runs.size() == 3);
  std::vector<double> errors;
  for (const auto& p : runs) {
    REQUIRE(p["values"].size() == 2);
    CHECK(p["seeds"] == json::array({1, 2}));
    CHECK(p["values"][0] != p["values"][1]);  // two fills, two heaps
    const double mean = 0.5 * (p["values"][0].get<double>() + p["values"][1].get<double>());
    CHECK(p["y"].get<double>() == doctest::Approx(mean));
    errors.push_back(std::abs(mean - 20.0) / 20.0 * 100);
  }
  const auto best = std::min_element(errors.begin(), errors.end()) - errors.begin();
  CHECK(report["ascent"]["best_step"] == best + 1);
  CHECK(finishedRuns(workdir).size() == 3 * 2 + 2);  // 3 steps × 2 fills, 2 verification repeats
  CHECK(readWhole(workdir / "report.md").find("replicate fills [deg]") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("calibrate: bad replicates, or verification seeds among the design seeds, name the key") {
  const auto dir = freshDir("badreplicates");
  auto c = tinyCalibration();
  c["surface"]["replicates"] = 0;
  auto r = calibrate(dir, c, dir / "w");
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("/surface/replicates = 0: must be from 1 to 100") != std::string::npos);
  c = tinyCalibration();
  c["ascent"]["replicates"] = 3;
  c["verification"]["first_seed"] = 2;
  r = calibrate(dir, c, dir / "w");
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("/verification/first_seed: the verification seeds overlap the design seeds 1…3") !=
        std::string::npos);
  CHECK_FALSE(fs::exists(dir / "w" / "runs"));
  fs::remove_all(dir);
}

TEST_CASE("calibrate: every bundled calibrate sample is a valid config (--plan writes its first manifest)") {
  const auto dir = freshDir("samples");
  int checked = 0;
  for (const auto& e : fs::directory_iterator(fs::path(REPOSE_SOURCE_DIR) / "samples")) {
    const auto name = e.path().filename().string();
    if (!name.starts_with("calibrate-") || e.path().extension() != ".json") continue;
    const auto workdir = dir / name;
    const auto r = runRepose("calibrate '" + e.path().string() + "' --workdir '" + workdir.string() + "' --plan");
    INFO(name, ": ", r.err);
    CHECK(r.exitCode == 0);
    // The paper's strategy starts with screening, the sequential one with its initial design.
    const bool sequential = json::parse(readWhole(e.path())).value("strategy", std::string()) == "sequential";
    CHECK(fs::exists(workdir / "manifests" / (sequential ? "initial.json" : "screening.json")));
    ++checked;
  }
  CHECK(checked >= 4);  // quick, quick sequential, SH361, SH363
  fs::remove_all(dir);
}

TEST_CASE("calibrate: solve/closest_to must name factors and give numbers") {
  const auto dir = freshDir("closest");
  auto c = tinyCalibration();
  c["solve"]["closest_to"] = {{"Z", 0.4}};
  auto r = calibrate(dir, c, dir / "w");
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("/solve/closest_to/Z: names no factor") != std::string::npos);
  c["solve"]["closest_to"] = {{"A", "high"}};
  r = calibrate(dir, c, dir / "w");
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("/solve/closest_to/A: must be a number") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("calibrate: a verification round that misses moves the point by the offset it measured") {
  const auto dir = freshDir("rounds");
  auto c = tinyCalibration();
  c["surface"] = {{"design", "grid"}};
  c["verification"] = {{"repeats", 3}, {"rounds", 2}, {"tolerance_pct", 1e-6}};
  // Near the middle of what the tiny heap gives over A's range (the surface grid's means span
  // about 17.9–23.1° since the fit window is 0.15–0.8 of the heap height: its upper part, 0.6–0.8,
  // reads steeper on the tiny mound (A = 0.4, seed 1: 17.35° in 0.1–0.6 and in 0.15–0.6, 17.89° in
  // 0.1–0.8 and in 0.15–0.8); 17.3–20.0° with 0.1–0.6, once the seeds'
  // mass properties were scaled from their base's and the heap measured in one plane, 15.7–18.5°
  // after the twelfth session's change of the bodies' order in memory, 15–20° after the
  // eleventh's and 12–17° before: a 150-seed heap is chaotic, and the last bits of every run
  // changed), so that the target moved by the first round's offset (a few degrees with 3 tiny
  // heaps) stays in reach. At 17.5° the first round's offset once took it out of reach of the
  // 15.7–18.5° surface, and 18.7° below the 17.9–23.1° one. That surface has its minimum inside
  // the range (near A = 0.38), so a target has a root on either side: the low-A one is asked for
  // (the grid's heap at A = 0.3 read 20.3°); on the high-A side the verification heaps scattered
  // (9.7–19.2° at A = 0.47) and their offset took the second target out of reach (19.5° measured
  // 15.9°, 20.5° measured 13.7°).
  c["target"]["mean_deg"] = 19.5;
  c["solve"] = {{"closest_to", {{"A", 0.3}}}};
  // 150 seeds make a heap so small that one fill in a few has too few profile points on a side
  // to measure; this test is about the rounds, so such a run is left out, not fatal.
  c["on_failure"] = "continue";
  const auto workdir = dir / "w";
  const auto r = calibrate(dir, c, workdir, " --json");
  REQUIRE_MESSAGE(r.exitCode == 0, r.err);
  const json report = json::parse(r.out);
  const auto& rounds = report["verification"]["rounds"];
  REQUIRE(rounds.size() == 2);  // a tolerance of 1e-6 % is missed by the first round
  const double first = rounds[0]["point"][0], second = rounds[1]["point"][0];
  CHECK(first == doctest::Approx(report["surface"]["chosen"][0].get<double>()));
  CHECK(second != first);
  // The second point is where the surface predicts the target less the first round's offset.
  const double offset = rounds[0]["mean_deg"].get<double>() - rounds[0]["predicted_deg"].get<double>();
  CHECK(rounds[1]["predicted_deg"].get<double>() == doctest::Approx(19.5 - offset).epsilon(1e-6));
  // The report's verification and the calibrated config are the last round's: seeds 1004–1006,
  // less any run of that round left out (failed_runs names it by its index in the stage).
  json seeds = json::array();
  for (int i = 0; i < 3; ++i) {
    bool failed = false;
    for (const auto& f : report["failed_runs"]) failed = failed || (f["stage"] == "verification-2" && f["index"] == i);
    if (!failed) seeds.push_back(1004 + i);
  }
  CHECK(report["verification"]["seeds"] == seeds);
  CHECK(rounds[1]["n"].get<std::size_t>() == seeds.size());
  CHECK(seeds.size() >= 2);
  CHECK(report["verification"]["mean_deg"] == rounds[1]["mean_deg"]);
  CHECK(report["calibrated"]["/seed_seed/static_friction"].get<double>() == doctest::Approx(second));
  CHECK(readWhole(workdir / "report.md").find("Verification rounds") != std::string::npos);
  // Each round says whether its point lies beyond the surface design's box (its runs' extremes):
  // a second point there is the widened box's extrapolation.
  double low = 1e300, high = -1e300;
  for (const auto& run : report["surface"]["design"]["runs"]) {
    low = std::min(low, run["x"][0].get<double>());
    high = std::max(high, run["x"][0].get<double>());
  }
  for (const auto& round : rounds) {
    const double x = round["point"][0];
    CHECK(round["beyond_surface_box"].get<bool>() == (x < low - 1e-12 || x > high + 1e-12));
  }
  CHECK(readWhole(workdir / "report.md").find("point's place") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("calibrate: the surface grid reuses the ascent's runs even where centre ± step rounds differently") {
  const auto dir = freshDir("reuse");
  auto c = tinyCalibration();
  // Table 7's A range and 5 steps: 0.402 − 0.066 is 0.33599999999999997, not the step 0.336.
  c["factors"][0]["low"] = 0.27;
  c["factors"][0]["high"] = 0.60;
  c["ascent"]["steps"] = 5;
  // Within what the grid's fitted surface reaches, which the solve needs; the reuse is what this
  // test is about. The grid lies around the ascent step nearest the target, so the range moves
  // with the target and with the solver's last bits: its run means were 16.9–19.9° after the
  // eleventh session's change (the 16.5° of before fell below it), and 18.1–23.5° after the
  // twelfth's, whose fitted surface still reaches 18.0° (20.5° moved the grid to 14.7–20.1°,
  // which did not reach it). With the fit window 0.15–0.8 the ascent's six heaps read 19.6, 20.2,
  // 20.5, 23.6, 20.7 and 13.0°: 18.0° lies below all of them, 20.0° is nearest the second step,
  // whose grid (19.6–20.5°) reaches it.
  c["target"]["mean_deg"] = 20.0;
  c["surface"] = {{"design", "grid"}};
  c["verification"] = {{"skip", true}};
  const auto workdir = dir / "w";
  const auto r = calibrate(dir, c, workdir);
  REQUIRE_MESSAGE(r.exitCode == 0, r.err);
  auto hashes = [&](const char* stage) {
    std::ifstream in(workdir / "manifests" / (std::string(stage) + ".json"));
    return json::parse(in)["runs"].get<std::vector<std::string>>();
  };
  const auto ascent = hashes("ascent"), surface = hashes("surface");
  REQUIRE(surface.size() == 3);
  // The grid's three levels are the best step and its neighbours (or, at an end, the three end steps).
  for (const auto& h : surface) CHECK(std::find(ascent.begin(), ascent.end(), h) != ascent.end());
  CHECK(finishedRuns(workdir).size() == 6);
  fs::remove_all(dir);
}

TEST_CASE("run-point: a manifest's run ids cannot send its files outside the workdir") {
  const auto dir = freshDir("traversal");
  const auto work = dir / "deep" / "er" / "work";
  fs::create_directories(work / "manifests");
  const auto manifest = work / "manifests" / "screening.json";
  std::ofstream(manifest) << json{{"workdir", work.string()}, {"stage", "screening"}, {"runs", {"../../../../x"}}};
  const auto r = runRepose("run-point '" + manifest.string() + "' 0 --threads 1");
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("/runs/0 \"../../../../x\" is not a run id") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "x"));
  CHECK_FALSE(fs::exists(work / "runs"));
  fs::remove_all(dir);
}

// A stand-in sbatch first on PATH: it records its arguments, then runs each array task's script
// as Slurm would, one after the other, with SLURM_ARRAY_TASK_ID set.
TEST_CASE("calibrate: the Slurm executor passes its options as arguments, and the script runs nothing else") {
  const auto dir = freshDir("slurm-stub");
  const auto bin = dir / "bin";
  fs::create_directories(bin);
  std::ofstream(bin / "sbatch")
      << "#!/bin/sh\n"
         "for a in \"$@\"; do printf '%s\\n' \"$a\"; done > \"$(dirname \"$0\")/args\"\n"
         "for last in \"$@\"; do :; done\n"
         "array=$(printf '%s\\n' \"$@\" | sed -n 's/^--array=//p')\n"
         "echo 4242\n"
         "for i in $(echo \"$array\" | tr , ' '); do SLURM_ARRAY_TASK_ID=$i sh \"$last\" || exit 1; "
         "done\n";
  fs::permissions(bin / "sbatch", fs::perms::owner_all);
  auto c = tinyCalibration();
  c["surface"] = {{"skip", true}, {"ranges", {{"A", {0.3, 0.5}}}}};  // ranges given: no ascent
  c["executor"]["slurm_partition"] = "debug";
  const auto config = writeConfig(dir, c);
  const auto work = dir / "w'$(touch PWNED_by_workdir)' x";
  std::string quotedWork = "'";
  for (const char ch : work.string()) quotedWork += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  quotedWork += "'";
  const std::string cmd = "cd '" + dir.string() + "' && PATH='" + bin.string() + "':\"$PATH\" '" + REPOSE_EXE +
                          "' calibrate '" + config.string() + "' --workdir " + quotedWork +
                          " --executor slurm > out.txt 2> err.txt";
  REQUIRE_MESSAGE(std::system(cmd.c_str()) == 0, readWhole(dir / "err.txt"));
  CHECK(finishedRuns(work).size() == 2);
  const std::string args = readWhole(bin / "args");
  CHECK(args.find("\n--partition=debug\n") != std::string::npos);
  CHECK(args.find("\n--output=" + (work / "slurm" / "verification_%a.log").string() + "\n") != std::string::npos);
  // The script: the interpreter line, a comment, and one exec line.
  std::ifstream script(work / "slurm" / "verification.sbatch");
  std::string line;
  int lines = 0;
  while (std::getline(script, line)) {
    ++lines;
    if (lines > 2) CHECK(line.rfind("exec ", 0) == 0);
  }
  CHECK(lines == 3);
  for (const auto& e : fs::recursive_directory_iterator(dir))
    CHECK_MESSAGE(e.path().filename().string().rfind("PWNED", 0) != 0, e.path());
  fs::remove_all(dir);
}
