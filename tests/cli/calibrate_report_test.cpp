// repose calibrate's target photos, image response and the report's heap pictures, on the bundled
// synthetic photos (samples/photos) and a tiny heap test (150 seeds, short stages): with every
// design stage skipped, the photo tests run no simulation and the rendered one runs two.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "run_command.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// 'path', for a shell command line (built by appending: GCC 12 warns falsely on "'" + string).
std::string quoted(const fs::path& p) {
  std::string q = "'";
  q += p.string();
  q += '\'';
  return q;
}

struct CalibrateScratch {
  fs::path dir;
  explicit CalibrateScratch(const std::string& name)
      : dir(fs::temp_directory_path() / ("repose-calib-report-" + name + "-" + std::to_string(::getpid()))) {
    fs::remove_all(dir);
    fs::create_directories(dir / "photos");
  }
  ~CalibrateScratch() { fs::remove_all(dir); }
  // Copies bundled synthetic photos into DIR/photos.
  void copyPhotos(std::initializer_list<const char*> names) const {
    for (const char* n : names)
      fs::copy_file(fs::path(REPOSE_SOURCE_DIR) / "samples" / "photos" / n, dir / "photos" / n);
  }
  fs::path config(const json& c) const {
    const auto file = dir / "calibrate.json";
    std::ofstream(file) << c.dump(2);
    return file;
  }
  CommandResult calibrate(const json& c, const std::string& flags = "--json") const {
    return runRepose("calibrate " + quoted(config(c)) + " --workdir " + quoted(dir / "work") + " " + flags);
  }
};

// One factor, screening, ascent and surface skipped: only the verification (when not skipped)
// simulates anything. One viewing plane for the geometric angle, as in calibrate_command_test.cpp.
json photoCalibration(const json& photos) {
  json c = json::parse(R"({
    "simulation": {"name": "tiny", "seed": {"spheres": 5}, "fill": {"count": 150},
                   "measure": {"azimuth_slices": 1},
                   "stages": {"settle": {"min_time_s": 0.02, "max_time_s": 0.15},
                              "heap_settle": {"min_time_s": 0.02, "max_time_s": 0.2}},
                   "output": {"render": false}, "camera": {"azimuths_deg": [0, 90]}, "solver": {"threads": 1}},
    "factors": [{"name": "A", "key": "/seed_seed/static_friction", "low": 0.3, "high": 0.5}],
    "screening": {"skip": true, "significant": ["A"]},
    "surface": {"skip": true, "ranges": {"A": [0.3, 0.5]}},
    "verification": {"skip": true, "repeats": 2, "point": {"A": 0.4}},
    "executor": {"jobs": 2}})");
  c["target"] = {{"photos", photos}};
  return c;
}

// Two photos as the target, the image angle as the response (the default), and a verification of
// 2 runs.
json imageCalibration(const CalibrateScratch& s) {
  s.copyPhotos({"sh361-like-clean.png", "sh363-like-plate.jpg"});
  auto c = photoCalibration("photos");
  c["verification"]["skip"] = false;
  return c;
}

json measureSummary(const std::string& args) {
  const auto r = runRepose("measure " + args + " --json");
  REQUIRE_MESSAGE(r.exitCode == 0, r.err);
  return json::parse(r.out)["summary"]["mean_deg"];
}

void checkTargetEquals(const json& target, const json& summary) {
  CHECK(target["n"] == summary["n"]);
  CHECK(target["mean_deg"].get<double>() == doctest::Approx(summary["mean"].get<double>()).epsilon(1e-12));
  CHECK(target["sd_deg"].get<double>() == doctest::Approx(summary["sd"].get<double>()).epsilon(1e-12));
}

}  // namespace

TEST_CASE("calibrate report: a folder of photos as the target is repose measure's batch summary") {
  CalibrateScratch s("photos");
  s.copyPhotos(
      {"sh361-like-clean.png", "sh363-like-plate.jpg", "steep-light-heap.png", "clutter.jpg", "shallow-gradient.jpg"});
  auto r = s.calibrate(photoCalibration("photos"));  // a folder, relative to the config
  REQUIRE_MESSAGE(r.exitCode == 0, r.err);
  auto report = json::parse(r.out);
  const json folder = measureSummary(quoted(s.dir / "photos"));
  REQUIRE(folder["n"] == 5);
  checkTargetEquals(report["target"], folder);
  CHECK(report["target"]["values_deg"].size() == 5);
  CHECK(report["target"]["photos"]["results"].size() == 5);
  CHECK(fs::exists(s.dir / "work" / "plots" / "photo-5.png"));
  const std::string md = readWhole(s.dir / "work" / "report.md");
  CHECK(md.find("## Target photos") != std::string::npos);
  CHECK(md.find("photo clutter.jpg: ") != std::string::npos);
  CHECK(md.find("measured from photos") != std::string::npos);

  // A glob picks the PNGs only; its summary is measure's on the same two files.
  r = s.calibrate(photoCalibration("photos/*.png"));
  REQUIRE_MESSAGE(r.exitCode == 0, r.err);
  report = json::parse(r.out);
  checkTargetEquals(report["target"], measureSummary(quoted(s.dir / "photos" / "sh361-like-clean.png") + " " +
                                                     quoted(s.dir / "photos" / "steep-light-heap.png")));
  CHECK(report["target"]["n"] == 2);
}

TEST_CASE("calibrate report: a target photo that does not measure is a one-line error naming it") {
  CalibrateScratch s("badphoto");
  s.copyPhotos({"sh361-like-clean.png"});
  std::ofstream(s.dir / "photos" / "broken.png") << "not a png";
  auto r = s.calibrate(photoCalibration("photos"));
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("/target/photos") != std::string::npos);
  CHECK(r.err.find("broken.png") != std::string::npos);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK_FALSE(fs::exists(s.dir / "work" / "report.json"));

  r = s.calibrate(photoCalibration("nothing/*.jpg"));
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("no photo matches") != std::string::npos);

  fs::remove(s.dir / "photos" / "broken.png");  // one photo left: no SD
  r = s.calibrate(photoCalibration("photos"));
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("at least 2 photos") != std::string::npos);
}

TEST_CASE("calibrate report: the image response is refused when the runs do not render") {
  CalibrateScratch s("noimage");
  auto c = imageCalibration(s);
  auto r = s.calibrate(c);  // the simulation does not render, nor does the verification
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("/verification/render") != std::string::npos);
  CHECK(r.err.find("\"image\"") != std::string::npos);
  c["ascent"] = {{"steps", 2}};
  c["surface"].erase("ranges");  // now the ascent runs too, unrendered
  r = s.calibrate(c);
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("/response") != std::string::npos);
  CHECK(r.err.find("output/render") != std::string::npos);
  c["response"] = "images";
  r = s.calibrate(c);
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("\"geometric\" or \"image\"") != std::string::npos);
  CHECK_FALSE(fs::exists(s.dir / "work" / "runs"));  // nothing was run
}

TEST_CASE("calibrate report: rendered verification heaps next to the target photos, image angle as response") {
  CalibrateScratch s("heaps");
  auto c = imageCalibration(s);
  c["verification"]["render"] = true;  // the per-stage override: the simulation itself does not render
  const auto r = s.calibrate(c);
  REQUIRE_MESSAGE(r.exitCode == 0, r.err);
  const auto report = json::parse(r.out);
  const auto& v = report["verification"];
  REQUIRE(v["runs"].size() == 2);
  CHECK(v["rendered"] == true);
  const fs::path work = s.dir / "work";
  for (std::size_t i = 0; i < 2; ++i) {
    // The response is each run's rendered-image angle, not its geometric one.
    const fs::path run = work / v["runs"][i]["run"].get<std::string>();
    const auto result = json::parse(readWhole(run / "result.json"));
    CHECK(json::parse(readWhole(run / "point.json"))["output"]["render"] == true);
    CHECK(v["values_deg"][i].get<double>() == result["image"]["mean_deg"].get<double>());
    CHECK(v["values_deg"][i].get<double>() != result["geometric"]["mean_deg"].get<double>());
    REQUIRE(v["runs"][i]["views"].size() == 2);
    // Its uncertainty over the 2 views: their SD, and the standard error of their mean.
    const double left = result["image"]["views"][0]["mean_deg"], right = result["image"]["views"][1]["mean_deg"];
    CHECK(v["runs"][i]["image_sd_deg"].get<double>() == doctest::Approx(std::abs(left - right) / std::sqrt(2.0)));
    CHECK(v["runs"][i]["image_se_deg"].get<double>() == doctest::Approx(std::abs(left - right) / 2));
    for (const auto& view : v["runs"][i]["views"]) CHECK(fs::exists(work / view["file"].get<std::string>()));
  }
  const std::string html = readWhole(work / "report.html");
  CHECK(html.find("<h2>Rendered heaps (verification runs)</h2>") != std::string::npos);
  CHECK(html.find("seed 1001, view at 0°: image angle ") != std::string::npos);
  CHECK(html.find("photo sh363-like-plate.jpg: ") != std::string::npos);
  CHECK(html.find("were not rendered") == std::string::npos);
  // 2 photos and one view of each of the 2 runs, in galleries of two columns; the box plot is not one.
  std::size_t galleries = 0, thumbnails = 0;
  for (auto at = html.find("<div class=\"gallery\">"); at != std::string::npos;
       at = html.find("<div class=\"gallery\">", at + 1)) {
    ++galleries;
    const auto end = html.find("</div>", at);
    for (auto f = html.find("<figure><img", at); f < end; f = html.find("<figure><img", f + 1)) ++thumbnails;
  }
  CHECK(galleries == 2);
  CHECK(thumbnails == 4);
  // Each run's folder links to its result.json and full-size views, relative to the workdir.
  const std::string run = v["runs"][1]["run"];
  CHECK(html.find("<a href=\"" + run + "/result.json\">result.json</a>") != std::string::npos);
  CHECK(html.find("<a href=\"" + run + "/heap_90.png\">90°</a>") != std::string::npos);
  CHECK(html.find(work.string()) == std::string::npos);
  const std::string md = readWhole(work / "report.md");
  CHECK(md.find("](plots/heap-1002-0.png)") != std::string::npos);
  CHECK(md.find("[" + run + "](" + run + "/result.json)") != std::string::npos);
  CHECK(md.find("| SE of the image angle [deg] |") != std::string::npos);
  CHECK(md.find(work.string()) == std::string::npos);
  // The two runs were this call's: their CPU time (result.json cpu_s) is the stage's.
  const auto& timing = report["timing"];
  CHECK(timing["resumed"] == false);
  REQUIRE(timing["stages"].size() == 1);
  const auto& stage = timing["stages"][0];
  CHECK(stage["stage"] == "verification");
  CHECK(stage["executed"] == 2);
  double cpu = 0;
  for (const auto& r : v["runs"]) {
    const auto result = json::parse(readWhole(work / r["run"].get<std::string>() / "result.json"));
    CHECK(result["cpu_s"].get<double>() > 0);
    cpu += result["cpu_s"].get<double>();
  }
  CHECK(stage["cpu_s"].get<double>() == doctest::Approx(cpu));
  CHECK(timing["cpu_s"].get<double>() == doctest::Approx(cpu));
  CHECK(timing["wall_s"].get<double>() >= stage["wall_s"].get<double>());
  CHECK(md.find("| verification | 2 | 2 | 0 | none |") != std::string::npos);
  CHECK(fs::exists(work / "plots" / "heap-1002-0.png"));
}
