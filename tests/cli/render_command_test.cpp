#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "repose/image/cone_heap.h"
#include "run_command.h"
#include "view_files.h"

using namespace repose;

namespace {

namespace fs = std::filesystem;

// A scratch directory with a DEM state CSV of a 32° cone (extra columns after clump, as the
// solver writes them).
struct RenderScratch {
  fs::path dir = fs::temp_directory_path() / ("repose-render-" + std::to_string(::getpid()));
  fs::path state = dir / "state.csv";
  RenderScratch() {
    fs::remove_all(dir);
    fs::create_directories(dir);
    image::ConeHeap h;
    h.leftAngleDeg = h.rightAngleDeg = 32;
    h.heightM = 0.03;
    h.spacingM = 0.0008;
    std::ofstream out(state);
    out << "x,y,z,radius,vx,vy,vz,clump,material\n";
    int i = 0;
    for (const auto& s : image::coneHeapSpheres(h))
      out << s.x << ',' << s.y << ',' << s.z << ',' << s.r << ",0,0,0," << i++ << ",seed\n";
  }
  ~RenderScratch() { fs::remove_all(dir); }
  // Quoted for the shell; append() because g++ 12 warns falsely (-Wrestrict) on "'" + string.
  std::string q(const fs::path& p) const { return std::string("'").append(p.string()).append("'"); }
};

}  // namespace

TEST_CASE("repose render writes one image per view, named by azimuth") {
  RenderScratch s;
  const auto r = runRepose("render " + s.q(s.state) +
                           " --views 0,45,90,135 --px-per-mm 4 --width 600 --height 300 -o " + s.q(s.dir / "heap.png"));
  REQUIRE(r.exitCode == 0);
  for (const char* name : {"heap_0.png", "heap_45.png", "heap_90.png", "heap_135.png"}) {
    CAPTURE(name);
    const cv::Mat img = cv::imread((s.dir / name).string());
    CHECK(img.cols == 600);
    CHECK(img.rows == 300);
    CHECK(r.out.find(name) != std::string::npos);
  }
  CHECK_FALSE(fs::exists(s.dir / "heap.png"));
  const auto one = runRepose("render " + s.q(s.state) + " --views 30 --px-per-mm 4 --width 600 --height 300 -o " +
                             s.q(s.dir / "single.png"));
  CHECK(one.exitCode == 0);
  CHECK(fs::exists(s.dir / "single.png"));  // one view: the name as given
}

TEST_CASE("repose render --measure --json reports every view and the mean") {
  RenderScratch s;
  const auto r = runRepose("render " + s.q(s.state) + " --views 0,90 --px-per-mm 4 --width 600 --height 300 -o " +
                           s.q(s.dir / "heap.png") + " --measure --overlay --json");
  REQUIRE(r.exitCode == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["image"]["views"].size() == 2);
  CHECK(j["image"]["views"][1]["azimuth_deg"] == 90.0);
  for (const auto& v : j["image"]["views"]) {
    CHECK(std::abs(v["left_deg"].get<double>() - 32) < 0.5);
    CHECK(std::abs(v["right_deg"].get<double>() - 32) < 0.5);
    CHECK(v["left_se_deg"].get<double>() > 0);
    CHECK(v["right_se_deg"].get<double>() > 0);
    CHECK(v["mean_se_deg"].get<double>() ==
          doctest::Approx(0.5 * std::hypot(v["left_se_deg"].get<double>(), v["right_se_deg"].get<double>())));
  }
  CHECK(std::abs(j["image"]["mean_deg"].get<double>() - 32) < 0.5);
  CHECK(j["files"][0]["file"] == (s.dir / "heap_0.png").string());
  CHECK(j["spheres"].get<int>() > 1000);
  CHECK(fs::exists(s.dir / "heap_90_overlay.png"));
}

TEST_CASE("repose render rejects bad state files with one line naming file and column") {
  RenderScratch s;
  const auto bad = s.dir / "bad.csv";
  std::ofstream(bad) << "x,y,z,vx\n0,0,0.01,0\n";
  auto r = runRepose("render " + s.q(bad) + " -o " + s.q(s.dir / "h.png"));
  CHECK(r.exitCode == 1);
  CHECK(r.err == "repose: error: " + bad.string() + ": no column 'radius' (columns: x, y, z, vx)\n");
  std::ofstream(bad) << "x,y,z,radius\n0,0,0.01,0.001\n0,0,0.02,-0.001\n";
  r = runRepose("render " + s.q(bad) + " -o " + s.q(s.dir / "h.png"));
  CHECK(r.exitCode == 1);
  CHECK(r.err == "repose: error: " + bad.string() + ": row 3, column 'radius': must be > 0, got -0.001\n");
  r = runRepose("render " + s.q(s.dir / "missing.csv"));
  CHECK(r.exitCode == 2);
  r = runRepose("render " + s.q(s.state) + " --width 100 --height 100 --views 0 -o " + s.q(s.dir / "noext"));
  CHECK(r.exitCode == 2);
  CHECK(r.err == "repose: error: --output: renders are written as PNG, name a .png file (got '" +
                     (s.dir / "noext").string() + "')\n");
  CHECK_FALSE(fs::exists(s.dir / "h.png"));
  // A repeated azimuth would write one file twice.
  r = runRepose("render " + s.q(s.state) + " --views 0,45,0 -o " + s.q(s.dir / "h.png"));
  CHECK(r.exitCode == 2);
  CHECK(r.err == "repose: error: --views: azimuth 0 is given twice\n");
  CHECK_FALSE(fs::exists(s.dir / "h_0.png"));
}

TEST_CASE("render view file names: azimuth joined to the stem, single view unchanged") {
  using repose::cli::viewImagePath;
  CHECK(viewImagePath("out/heap.png", 45, true) == fs::path("out/heap_45.png"));
  CHECK(viewImagePath("heap.png", 22.5, true, "_overlay") == fs::path("heap_22.5_overlay.png"));
  CHECK(viewImagePath("heap.png", 45, false) == fs::path("heap.png"));
  CHECK(viewImagePath("heap.png", -30, true) == fs::path("heap_-30.png"));
}
