// The calibration report's first pages (summary, factors, material, uncertainty, provenance) on a
// calibration of three factors whose runs the test finishes by hand: screening finds two of them
// significant, the ascent and a 3×3 surface place the answer, three verification runs check it.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "calibrate_config.h"
#include "machine.h"
#include "parameter_names.h"
#include "report_format.h"
#include "run_store.h"
#include "workflow.h"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace repose::cli;

namespace {

// A: seed-seed static friction and B: seed-seed rolling friction move the angle; C: seed-steel
// static friction does not (the response ignores it, screening must hold it at its centre).
json reportConfig() {
  return json::parse(R"({
    "simulation": {"name": "tiny", "seed": {"spheres": 5}, "fill": {"count": 150},
                   "measure": {"azimuth_slices": 1}, "output": {"render": true}},
    "response": "geometric",
    "target": {"mean_deg": 24.0, "sd_deg": 1.5, "n": 5, "note": "by hand"},
    "factors": [{"name": "A", "key": "/seed_seed/static_friction", "low": 0.3, "high": 0.5},
                {"name": "B", "key": "/seed_seed/rolling_friction", "low": 0.0, "high": 0.1},
                {"name": "C", "key": "/seed_steel/static_friction", "low": 0.3, "high": 0.5}],
    "screening": {"runs": 8, "center_points": 1, "alpha": 0.05},
    "ascent": {"steps": 2},
    "surface": {"design": "grid"},
    "verification": {"repeats": 3},
    "executor": {"jobs": 1}})");
}

fs::path freshDir(const std::string& name) {
  const auto d = fs::temp_directory_path() / ("repose-report-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Finishes every run of a manifest as if simulated: geometric angle 50·A + 100·B plus a small
// deterministic scatter, the rendered image angle 4° above it, and the run's wall and CPU time.
void finishRuns(const fs::path& manifest) {
  const auto m = readManifest(manifest);
  const RunStore store(m.workdir);
  for (std::size_t i = 0; i < m.hashes.size(); ++i) {
    const json p = store.point(m.hashes[i]);
    const double a = p["seed_seed"]["static_friction"], b = p["seed_seed"]["rolling_friction"];
    const double angle = 50 * a + 100 * b + 0.4 * std::sin(1.7 * static_cast<double>(i) + 3 * a + 11 * b);
    const json result{{"complete", true},
                      {"geometric", {{"mean_deg", angle}}},
                      {"image", {{"mean_deg", angle + 4}, {"views", json::array()}}},
                      {"seeds", 150},
                      {"time_step_s", 1e-5},
                      {"wall_s", 2.0},
                      {"cpu_s", 1.5}};
    std::ofstream(store.runDir(m.hashes[i]) / "result.json") << result.dump();
  }
}

std::string readAll(const fs::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), {}};
}

// Plans and finishes stage after stage; returns the finished calibration's report.
json calibrateByHand(const fs::path& dir) {
  const auto file = dir / "calibrate.json";
  std::ofstream(file) << reportConfig().dump(2);
  const auto config = loadCalibrateConfig(file);
  const CalibrationOptions options{dir / "work", config.executor, true};
  for (int stage = 0; stage < 10; ++stage) {
    const auto outcome = runCalibration(config, options);
    if (!outcome.planned) return outcome.report;
    finishRuns(outcome.planned->manifest);
  }
  FAIL("the calibration did not finish in 10 stages");
  return {};
}

std::size_t at(const std::string& text, const std::string& what) {
  const auto p = text.find(what);
  CHECK_MESSAGE(p != std::string::npos, "not found: " << what);
  return p;
}

}  // namespace

TEST_CASE("calibration report: the summary names the calibrated values first, the factors and material follow") {
  const auto dir = freshDir("summary");
  const json report = calibrateByHand(dir);
  REQUIRE(report["screening"]["significant"] == json::array({"A", "B"}));
  const std::string md = readAll(dir / "work" / "report.md");
  // The summary is the first section, its values before the contents and every stage.
  CHECK(at(md, "## Summary") < at(md, "## Contents"));
  CHECK(at(md, "## Contents") < at(md, "## Factors"));
  CHECK(at(md, "## Factors") < at(md, "## Material and interactions"));
  CHECK(at(md, "## Material and interactions") < at(md, "## Screening (Plackett–Burman)"));
  CHECK(at(md, "A: seed–seed static friction | /seed_seed/static_friction") < at(md, "## Contents"));
  // A p below what four decimals show reads "p < 0.0001", not "p = < 0.0001".
  CHECK(md.find("calibrated: significant in screening (p < 0.0001 < α 0.05)") != std::string::npos);
  CHECK(md.find("p = <") == std::string::npos);
  // C did not matter: held at its centre, and the report says why, after the calibrated ones.
  const auto held = at(md,
                       "| C: seed–steel static friction | /seed_steel/static_friction | 0.4 | – | held at the "
                       "centre of its range 0.3–0.5: not significant in screening (p = ");
  CHECK(at(md, "| B: seed–seed rolling friction |") < held);
  CHECK(md.find("- [Provenance and cost](#provenance-and-cost)") != std::string::npos);
  CHECK(md.find("<a id=\"provenance-and-cost\"></a>") != std::string::npos);
  // The verdict, and the image angle of the same heaps 4° above a geometric target: flagged.
  CHECK(md.find("Verification: 3 runs at the calibrated values give ") != std::string::npos);
  CHECK(md.find("> **Note:** The image angle of the same 3 heaps is ") != std::string::npos);
  // The factor table, as Design-Expert's first page, and the columns named by it.
  CHECK(md.find("| A | seed–seed static friction | /seed_seed/static_friction | – | 0.3 | 0.4 | 0.5 |") !=
        std::string::npos);
  CHECK(md.find("| run | A (seed–seed static friction) | B (seed–seed rolling friction) | C (seed–steel static "
                "friction) |") != std::string::npos);
  CHECK(md.find("| at α = 0.05 |") != std::string::npos);
  CHECK(md.find("| not significant |") != std::string::npos);
  // The material and interaction table from calibrated.json, the calibrated and held keys marked.
  const json calibrated = json::parse(readAll(dir / "work" / "calibrated.json"));
  char rolling[32];
  std::snprintf(rolling, sizeof rolling, "%.4g", calibrated["seed_seed"]["rolling_friction"].get<double>());
  CHECK(md.find(std::string("| seed–seed | 0.41 | ")) != std::string::npos);
  CHECK(md.find(std::string(" (calibrated) | ") + rolling + " (calibrated) |") != std::string::npos);
  CHECK(md.find("| seed–steel | 0.49 | 0.4 (held at its centre) |") != std::string::npos);
  CHECK(md.find("| seed | 461.5 | 8.4e+06 | 0.35 |") != std::string::npos);
  CHECK(md.find("| time step of the verification runs [s] | 1e-05 |") != std::string::npos);
  // Diagnostics: three plots per fitted model.
  for (const char* plot :
       {"surface-normal.png", "surface-residuals.png", "surface-predicted.png", "screening-normal.png"})
    CHECK(md.find(std::string("](plots/") + plot + ")") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("calibration report: the prediction interval at the chosen point and alternatives on the target curve") {
  const auto dir = freshDir("uncertainty");
  const json report = calibrateByHand(dir);
  const json& u = report["surface"]["uncertainty"];
  const json& c = u["chosen"];
  CHECK(u["df"] == 3);  // 9 runs, 6 terms of the quadratic
  CHECK(c["predicted_deg"].get<double>() == doctest::Approx(report["surface"]["predicted_deg"].get<double>()));
  const double ci = c["ci_deg"][1].get<double>() - c["ci_deg"][0].get<double>();
  const double pi = c["pi_run_deg"][1].get<double>() - c["pi_run_deg"][0].get<double>();
  const double piMean = c["pi_mean_of_repeats_deg"][1].get<double>() - c["pi_mean_of_repeats_deg"][0].get<double>();
  CHECK(c["repeats"] == 3);
  CHECK(ci > 0);
  CHECK(ci < piMean);
  CHECK(piMean < pi);
  // A new run's SE² is the residual variance plus the mean's SE².
  const double s = report["surface"]["analysis"]["fit"]["residual_sd"];
  CHECK(c["se_run_deg"].get<double>() ==
        doctest::Approx(std::sqrt(s * s + std::pow(c["se_mean_deg"].get<double>(), 2))).epsilon(1e-9));
  // Up to 5 points spread along the curve, every one predicting the target.
  const json& alternatives = u["alternatives"];
  CHECK(alternatives.size() >= 3);
  CHECK(alternatives.size() <= 5);
  for (const auto& a : alternatives) CHECK(a["predicted_deg"].get<double>() == doctest::Approx(24.0).epsilon(0.01));
  const std::string md = readAll(dir / "work" / "report.md");
  CHECK(md.find("**Alternatives along the target curve") != std::string::npos);
  CHECK(md.find("| one new run |") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("calibration report: no absolute path, and the provenance and timing of a resumed call") {
  const auto dir = freshDir("provenance");
  const fs::path work = dir / "work";
  // A folder where a plot goes: the plot's error names its paths, relative to the workdir.
  fs::create_directories(work / "plots" / "surface-normal.png");
  const json report = calibrateByHand(dir);
  CHECK(report["plot_errors"].size() == 1);
  CHECK(readAll(work / "report.md").find("(plot not made: cannot rename plots/surface-normal.png.tmp-") !=
        std::string::npos);
  for (const char* file : {"report.md", "report.html"}) {
    const std::string text = readAll(work / file);
    CHECK_MESSAGE(text.find(work.string()) == std::string::npos, file << " names the workdir's absolute path");
    CHECK_MESSAGE(text.find(fs::temp_directory_path().string()) == std::string::npos, file << " names a temp path");
  }
  const json& p = report["provenance"];
  CHECK(p["repose_version"].get<std::string>().find("0.") == 0);
  CHECK(p["commit"].is_string());
  CHECK(p["machine"]["logical_cpus"].get<int>() >= 1);
  CHECK(p["machine"]["cpu_model"].is_string());
  // Every run was finished by hand before the last call: it resumed, executed nothing and says so.
  const json& t = report["timing"];
  CHECK(t["resumed"] == true);
  CHECK(t["finished_before"].get<int>() > 0);
  CHECK(t["cpu_s"] == 0.0);
  CHECK(t["wall_s"].get<double>() >= 0);
  json stages = json::array();
  for (const auto& s : t["stages"]) {
    stages.push_back(s["stage"]);
    CHECK(s["executed"] == 0);
    CHECK(s["found_finished"] == s["runs"]);
  }
  CHECK(stages == json::array({"screening", "ascent", "surface", "verification"}));
  const std::string md = readAll(work / "report.md");
  CHECK(md.find("This call resumed a calibration: ") != std::string::npos);
  CHECK(md.find("| all stages |") != std::string::npos);
  CHECK(md.find("commit " + p["commit"].get<std::string>()) != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("calibration report: config keys by physical name and unit, and the CPU model of /proc/cpuinfo") {
  CHECK(parameterName("/seed_seed/static_friction").name == "seed–seed static friction");
  CHECK(parameterName("/seed_seed/static_friction").unit == "–");
  CHECK(parameterName("/seed_steel/rolling_friction").name == "seed–steel rolling friction");
  CHECK(parameterName("/seed_material/density_kg_m3").name == "seed density");
  CHECK(parameterName("/seed_material/density_kg_m3").unit == "kg/m³");
  CHECK(parameterName("/steel_material/shear_modulus_pa").unit == "Pa");
  CHECK(parameterName("/fill/count").name == "seed count");
  // A key it does not know: its own words, the unit from its suffix.
  CHECK(parameterName("/cylinder/lift_speed_mm_s").name == "cylinder lift speed");
  CHECK(parameterName("/cylinder/lift_speed_mm_s").unit == "mm/s");
  CHECK(parameterName("/cylinder/height_mm").name == "cylinder height");
  const json factors = json::parse(R"([{"name": "A", "key": "/seed_seed/static_friction"},
                                       {"name": "R", "key": "/seed_material/density_kg_m3"}])");
  CHECK(factorColumn(factors, "A") == "A (seed–seed static friction)");
  CHECK(factorColumn(factors, "R") == "R (seed density) [kg/m³]");
  CHECK(factorColumn(factors, "AB") == "AB");  // a term, not a factor

  CHECK(cpuModelOf("processor\t: 0\nvendor_id\t: AuthenticAMD\nmodel name\t: AMD EPYC 7B13\nflags\t: fpu\n") ==
        "AMD EPYC 7B13");
  CHECK(cpuModelOf("processor\t: 0\nBogoMIPS\t: 50.00\nModel\t\t: Raspberry Pi 4 Model B Rev 1.4\n") ==
        "Raspberry Pi 4 Model B Rev 1.4");
  CHECK(cpuModelOf("processor\t: 0\n") == "unknown");
  CHECK(thisMachine().logicalCpus >= 1);
}

TEST_CASE("calibration report: durations in seconds, minutes and hours") {
  using repose::cli::report_format::duration;
  CHECK(duration(4.25) == "4.2 s");
  CHECK(duration(42.4) == "42 s");
  CHECK(duration(749.4) == "12 min 29 s");
  CHECK(duration(3719) == "1 h 02 min");
  CHECK(duration(7199) == "2 h 00 min");
}
