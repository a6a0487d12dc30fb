// repose calibrate's progress: the time-left arithmetic, and the log a calibration writes when
// stderr is not a terminal (one line per run, then the calibrated values and the verdict).
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "calibrate_fixture.h"
#include "calibrate_progress.h"
#include "run_command.h"

using repose::cli::etaSeconds;
using repose::cli::formatDuration;
using repose::cli::progressLine;
using repose::cli::StageTally;

TEST_CASE("calibrate progress: the time left shares the remaining runs over the jobs that run them") {
  CHECK_FALSE(etaSeconds(5, std::nullopt, 2));  // no run has ended: no estimate
  CHECK_FALSE(etaSeconds(5, std::nan(""), 2));  // no wall time known
  CHECK_FALSE(etaSeconds(5, 10.0, 0));          // jobs at a time unknown (Slurm)
  CHECK(*etaSeconds(0, 10.0, 2) == 0.0);
  CHECK(*etaSeconds(6, 10.0, 2) == doctest::Approx(30.0));  // 6 runs of 10 s, 2 at a time
  CHECK(*etaSeconds(5, 10.0, 2) == doctest::Approx(25.0));
  CHECK(*etaSeconds(1, 10.0, 4) == doctest::Approx(10.0));  // one run left takes a run's time
  CHECK(*etaSeconds(3, 12.0, 8) == doctest::Approx(12.0));  // fewer runs than jobs
  CHECK(*etaSeconds(9, 4.0, 1) == doctest::Approx(36.0));
}

TEST_CASE("calibrate progress: durations and the stage line") {
  CHECK(formatDuration(7.4) == "7 s");
  CHECK(formatDuration(185) == "3 min 05 s");
  CHECK(formatDuration(3720) == "1 h 02 min");
  CHECK(formatDuration(-1) == "0 s");

  // 9 screening runs, 2 of them finished by an earlier call; 3 of the 7 done here (10, 12, 14 s).
  StageTally t{"screening", 9, 7, 0, 0, 0, 0, std::nullopt};
  CHECK(progressLine(t, std::nullopt, 2) == "screening: 2/9 runs done");
  CHECK(progressLine(t, 20.0, 2) == "screening: 2/9 runs done, about 1 min 10 s left (from the previous stage's runs)");
  for (const double w : {10.0, 12.0, 14.0}) {
    ++t.finished;
    t.wallSum += w;
    ++t.timedRuns;
    t.lastWall = w;
  }
  ++t.failed;
  CHECK(t.done() == 5);
  CHECK(t.remaining() == 3);
  // mean 12 s, 3 runs left 2 at a time: 18 s; the previous stage's mean no longer counts.
  CHECK(progressLine(t, 20.0, 2) == "screening: 5/9 runs done, 1 failed, last 14 s, mean 12 s, about 18 s left");
  t.finished += 3;
  CHECK(progressLine(t, 20.0, 2) == "screening: 8/9 runs done, 1 failed, last 14 s, mean 12 s");
}

// What the printer wrote into a temporary file.
std::string printed(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string text;
  for (int c = std::fgetc(f); c != EOF; c = std::fgetc(f)) text += static_cast<char>(c);
  std::fclose(f);
  return text;
}

TEST_CASE("calibrate progress: a terminal gets one line rewritten in place, a log a line per run") {
  std::FILE* terminal = std::tmpfile();
  REQUIRE(terminal);
  {
    repose::cli::CalibrationProgressPrinter p(terminal, true, "local", 2);
    p.stageStarted("ascent", 2, 3);
    p.runEnded("ascent", true, 10.0);
    p.runEnded("ascent", true, 20.0);
    p.stageStarted("verification", 2, 2);
    p.runEnded("verification", false, 1.0);
  }
  CHECK(printed(terminal) ==
        "ascent: 2 of 3 runs to do (local, 2 at a time)\n"
        "\rascent: 1/3 runs done"
        "\rascent: 2/3 runs done, last 10 s, mean 10 s, about 10 s left"
        "\rascent: 3/3 runs done, last 20 s, mean 15 s                 \n"
        "verification: 2 of 2 runs to do (local, 2 at a time)\n"
        "\rverification: 0/2 runs done, about 15 s left (from the previous stage's runs)"
        "\rverification: 0/2 runs done, 1 failed, about 15 s left (from the previous stage's runs)\n");

  std::FILE* log = std::tmpfile();
  REQUIRE(log);
  {
    repose::cli::CalibrationProgressPrinter p(log, false, "slurm", 0);
    p.stageStarted("screening", 2, 2);
    p.runEnded("screening", true, std::nan(""));
    p.runEnded("screening", true, 30.0);
  }
  CHECK(printed(log) ==
        "screening: 2 of 2 runs to do (slurm)\n"
        "screening: 1/2 runs done\n"
        "screening: 2/2 runs done, last 30 s, mean 30 s\n");
}

TEST_CASE("calibrate: a log (stderr not a terminal) has a line per run, then the calibrated values") {
  const auto dir = freshDir("progress");
  const auto work = dir / "work";
  auto r = calibrate(dir, tinyCalibration(), work);
  REQUIRE_MESSAGE(r.exitCode == 0, r.err);
  CHECK(r.err.find('\r') == std::string::npos);
  std::vector<std::string> runLines;
  std::istringstream err(r.err);
  for (std::string line; std::getline(err, line);)
    if (line.find(" runs done") != std::string::npos) runLines.push_back(line);
  // The ascent's 3 steps and the verification's 2 repeats, each counted as it ends.
  REQUIRE(runLines.size() == 5);
  CHECK(runLines[0].rfind("ascent: 1/3 runs done, last ", 0) == 0);
  CHECK(runLines[0].find("left") != std::string::npos);  // 2 runs to go, from the first's time
  CHECK(runLines[1].rfind("ascent: 2/3 runs done", 0) == 0);
  CHECK(runLines[2].rfind("ascent: 3/3 runs done", 0) == 0);
  CHECK(runLines[2].find("left") == std::string::npos);
  CHECK(runLines[3].rfind("verification: 1/2 runs done", 0) == 0);
  CHECK(runLines[4].rfind("verification: 2/2 runs done", 0) == 0);

  // stdout ends with the calibrated values and the verdict, as report.json has them.
  const auto report = json::parse(readWhole(work / "report.json"));
  CHECK(r.out.find("calibrated values (response: geometric angle):") != std::string::npos);
  std::string name, key;
  double value = 0;
  std::istringstream out(r.out.substr(r.out.find("\n  A  ") + 1));
  out >> name >> key >> value;
  CHECK(name == "A");
  CHECK(key == "/seed_seed/static_friction");
  CHECK(value == 0.4);
  CHECK(report["calibrated"]["/seed_seed/static_friction"] == 0.4);
  const double error = report["verification"]["mean_relative_error_pct"].get<double>();
  const bool within = error <= report["verification"]["tolerance_pct"].get<double>();
  CHECK(r.out.find(std::string("verdict: mean ") + (within ? "within" : "outside") + " the 2 % tolerance") !=
        std::string::npos);
  CHECK(r.out.find("Welch t test: means ") != std::string::npos);

  // A rerun has no run to do, says so per stage, counts none, and still ends with the values.
  r = calibrate(dir, tinyCalibration(), work);
  REQUIRE(r.exitCode == 0);
  CHECK(r.err == "ascent: all 3 runs finished earlier\nverification: all 2 runs finished earlier\n");
  CHECK(r.out.find("calibrated values") != std::string::npos);
  fs::remove_all(dir);
}
