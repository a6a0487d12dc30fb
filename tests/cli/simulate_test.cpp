#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "run_command.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// A heap small enough for a unit test: 200 five-sphere seeds, short stage limits, one viewing
// plane for the geometric angle. A heap this small is a low mound with a flat top: in quarter
// wedges (two planes) one side in about eight random fills had only 2 profile points in the fit
// window, too few for a slope; the half planes of one view had 5-10 in each of eight.
fs::path tinyConfig(const fs::path& dir, const json& extra = json::object()) {
  fs::create_directories(dir);
  json c = {{"name", "tiny"},
            {"seed", {{"spheres", 5}}},
            {"fill", {{"count", 200}}},
            {"measure", {{"azimuth_slices", 1}}},
            {"stages",
             {{"settle", {{"ke_per_particle_j", 1e-8}, {"min_time_s", 0.02}, {"max_time_s", 0.4}}},
              {"heap_settle", {{"ke_per_particle_j", 1e-8}, {"min_time_s", 0.05}, {"max_time_s", 0.6}}}}},
            {"camera", {{"azimuths_deg", {0}}, {"px_per_mm", 2}}}};
  c.merge_patch(extra);
  const auto file = dir / "tiny.json";
  std::ofstream(file) << c.dump(2);
  return file;
}

fs::path scratch(const char* name) {
  const auto d = fs::temp_directory_path() / (std::string("repose-sim-") + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

}  // namespace

TEST_CASE("simulate: a tiny heap runs every stage and writes its result, state and view") {
  const auto dir = scratch("run");
  const auto cfg = tinyConfig(dir);
  const auto out = dir / "out";
  const auto r = runRepose("simulate '" + cfg.string() + "' --out '" + out.string() + "' --threads 1 --json");
  REQUIRE_MESSAGE(r.exitCode == 0, r.err);
  const json res = json::parse(r.out);
  CHECK(res["complete"] == true);
  CHECK(res["seeds"] == 200);
  CHECK(res["spheres"] == 1000);
  REQUIRE(res["stages"].size() == 4);
  CHECK(res["stages"][0]["name"] == "fill");
  CHECK(res["stages"][2]["name"] == "lift");
  CHECK(res["stages"][2]["ended_by"] == "criterion");
  // Each stage's own profile: its steps, and where their time went (a count fill places its
  // seeds without a step; the settle stage then settles them).
  for (const auto& stage : res["stages"]) {
    CAPTURE(stage["name"]);
    CHECK(stage["profile"]["steps"] == stage["steps"]);
    if (stage["steps"] == 0) continue;
    CHECK(stage["profile"]["contacts_s"].get<double>() > 0);
    CHECK(stage["profile"]["pair_contacts"].get<double>() > 0);
  }
  CHECK(res["measure_wall_s"].get<double>() > 0);
  const double mean = res["geometric"]["mean_deg"];
  CHECK(mean > 1);
  CHECK(mean < 60);
  CHECK(res["config"]["fill"]["count"] == 200);
  CHECK(json::parse(readWhole(out / "result.json")) == res);
  CHECK(readWhole(out / "final_state.csv").rfind("x,y,z,radius,vx,vy,vz,clump", 0) == 0);
  CHECK(fs::exists(out / "final.pvd"));
  if (res["image"].contains("views")) {
    CHECK(res["image"]["views"].size() == 1);
    CHECK(fs::exists(out / "heap_0.png"));
    CHECK(fs::exists(out / "heap_0_overlay.png"));
  } else {
    MESSAGE("no rendered view: " << res["image"].dump());
  }

  // Nothing is overwritten: the same --out again is refused.
  const auto again = runRepose("simulate '" + cfg.string() + "' --out '" + out.string() + "'");
  CHECK(again.exitCode == 2);
  CHECK(again.err.find("already holds a result.json") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("simulate: an interrupted run leaves an incomplete result and resumes to the end") {
  const auto dir = scratch("resume");
  // A long settle (at least 0.6 s simulated, seconds of wall time); the interrupt comes 0.3 s
  // after the fill's restart file appears, so it lands in the settle however fast or loaded the
  // machine is (a fixed delay did not: the fill's wall time varies several-fold with the load).
  const auto cfg = tinyConfig(dir, {{"stages", {{"settle", {{"min_time_s", 0.6}, {"max_time_s", 1.0}}}}}});
  const auto out = dir / "out";
  const fs::path script = dir / "interrupt.sh";
  {
    std::ofstream sh(script);
    sh << "'" << REPOSE_EXE << "' simulate '" << cfg.string() << "' --out '" << out.string()
       << "' --threads 1 >/dev/null 2>&1 &\npid=$!\nfor i in $(seq 2400); do [ -f '"
       << (out / "stage_fill.restart").string()
       << "' ] && break; sleep 0.05; done\nsleep 0.3\nkill -INT $pid\nwait $pid\n";
  }
  const int status = std::system(("bash '" + script.string() + "'").c_str());
  CHECK(WEXITSTATUS(status) == 1);
  const json partial = json::parse(readWhole(out / "result.json"));
  CHECK(partial["complete"] == false);
  CHECK(partial["interrupted_in"] == "settle");
  CHECK(fs::exists(out / "partial_state.csv"));
  CHECK(fs::exists(out / "stage_fill.restart"));

  const auto plain = runRepose("simulate '" + cfg.string() + "' --out '" + out.string() + "'");
  CHECK(plain.exitCode == 2);
  CHECK(plain.err.find("--resume") != std::string::npos);

  // The same interrupted run, as if an older build with another restart format had written it:
  // the resume starts it again and says why, instead of failing on the file.
  const auto old = dir / "old";
  fs::copy(out, old);
  {
    std::fstream f(old / "stage_fill.restart", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(14);
    f.put('2');
  }
  const auto restarted = runRepose("simulate '" + cfg.string() + "' --out '" + old.string() + "' --resume --json");
  REQUIRE_MESSAGE(restarted.exitCode == 0, restarted.err);
  const json again = json::parse(restarted.out);
  CHECK(again["complete"] == true);
  CHECK_FALSE(fs::exists(old / "partial_state.csv"));
  CHECK_FALSE(fs::exists(old / "interrupted.restart"));
  CHECK(again.contains("resumed_after") == false);
  CHECK(again["stages"].size() == 4);
  CHECK(again["warnings"].dump().find("written by another version of Repose") != std::string::npos);

  const auto resumed = runRepose("simulate '" + cfg.string() + "' --out '" + out.string() + "' --resume --json");
  REQUIRE_MESSAGE(resumed.exitCode == 0, resumed.err);
  const json res = json::parse(resumed.out);
  CHECK(res["complete"] == true);
  CHECK(res["resumed_after"] == "fill");
  CHECK(res["stages"].size() == 4);
  // A finished run keeps no state of its interruption.
  CHECK_FALSE(fs::exists(out / "partial_state.csv"));
  CHECK_FALSE(fs::exists(out / "interrupted.restart"));
  CHECK(fs::exists(out / "final_state.csv"));
  fs::remove_all(dir);
}

TEST_CASE("simulate: a non-physical or unknown config key stops before any work") {
  const auto dir = scratch("bad");
  const auto cfg = tinyConfig(dir, {{"seed_steel", {{"restitution", 0}}}});
  const auto r = runRepose("simulate '" + cfg.string() + "' --out '" + (dir / "out").string() + "'");
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("/seed_steel/restitution = 0: must be in (0") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "out"));
  const auto s = runRepose("simulate '" + cfg.string() + "' --set seed_seed.friction=0.3");
  CHECK(s.exitCode == 2);  // how the command was called
  CHECK(s.err.find("unknown key /seed_seed/friction") != std::string::npos);
  fs::remove_all(dir);
}

namespace {

// The numbers of a result that the physics decides (not the wall clock): per stage the steps,
// simulated time and end, and the fill and heap measurements.
json physicsOf(json result) {
  json out{{"fill", result["fill"]}, {"geometric", result["geometric"]}, {"bed_height_mm", result["bed_height_mm"]}};
  out["fill"].erase("wall_s");
  for (auto& s : result["stages"]) {
    s.erase("wall_s");
    s.erase("profile");  // timings, and a resumed stage's first list build
    out["stages"].push_back(s);
  }
  return out;
}

}  // namespace

TEST_CASE("simulate: a heap too small for its wedges says which settings give a side more points") {
  const auto dir = scratch("wedges");
  // 60 seeds in wedges of 2°: some side has fewer than 3 radial bins in the fit window.
  const auto cfg = tinyConfig(
      dir, {{"fill", {{"count", 60}}}, {"measure", {{"azimuth_slices", 90}}}, {"output", {{"render", false}}}});
  const auto r = runRepose("simulate '" + cfg.string() + "' --out '" + (dir / "out").string() + "' --threads 1");
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("heap not measurable: no heap slope") != std::string::npos);
  CHECK(r.err.find("with /measure/azimuth_slices = 90 each side is a wedge of 180°/90: fewer slices") !=
        std::string::npos);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);  // one line
  const json partial = json::parse(readWhole(dir / "out" / "result.json"));
  CHECK(partial["complete"] == false);
  CHECK(partial["error"].get<std::string>().find("/measure/window_low") != std::string::npos);
  CHECK(fs::exists(dir / "out" / "final_state.csv"));
  fs::remove_all(dir);
}

TEST_CASE("simulate: a rain fill generates every seed under the top face and reproduces from its random seed") {
  const auto dir = scratch("rain");
  // The tiny heap filled by the particle factory, no rendering: 200 seeds at 1000 per second
  // appear under the top face of a 100 mm cylinder and fall. Softer seeds (G = 0.5 MPa) and
  // 30 % of the Rayleigh step cut the steps about sixfold: this test is about the factory, not
  // the angle.
  const json rain = {{"fill", {{"method", "rain"}, {"rain_rate_per_s", 1000}}},
                     {"cylinder", {{"height_mm", 100}}},
                     {"seed_material", {{"shear_modulus_pa", 5e5}}},
                     {"solver", {{"time_step_fraction", 0.3}}},
                     {"output", {{"render", false}}}};
  const auto cfg = tinyConfig(dir, rain);
  const auto run = [&](const fs::path& out, const std::string& extra = "") {
    const auto r = runRepose("simulate '" + cfg.string() + "' --out '" + out.string() + "' --threads 1 --json" + extra);
    REQUIRE_MESSAGE(r.exitCode == 0, r.err);
    return json::parse(r.out);
  };
  const json a = run(dir / "a");
  CHECK(a["complete"] == true);
  const json& fill = a["fill"];
  CHECK(fill["method"] == "rain");
  CHECK(fill["seeds"] == 200);  // every requested seed was generated...
  CHECK(fill["spheres"] == 1000);
  CHECK(a["seeds"] == 200);  // ...and none was lost on the way to the heap
  // Seeds are generated under the top face of the cylinder, whose wall keeps the config's height.
  CHECK(fill["cylinder_wall_height_mm"].get<double>() == doctest::Approx(100));
  CHECK(fill["column_top_mm"].get<double>() <= 100 + 1e-9);
  // At most one seed per interval 1/rate, so the fill lasts at least count / rate = 0.2 s.
  CHECK(fill["simulated_s"].get<double>() >= 200.0 / 1000 - 1e-9);
  CHECK(fill["steps"].get<long>() > 0);
  REQUIRE(a["stages"].size() == 4);
  CHECK(a["stages"][0]["name"] == "fill");
  CHECK(a["stages"][0]["steps"] == fill["steps"]);
  // After falling and settling, the bed lies inside the cylinder, under its top face.
  CHECK(a["bed_height_mm"].get<double>() > 0);
  CHECK(a["bed_height_mm"].get<double>() < 100);
  // Every sphere of the final heap is on or above the plate: nothing fell through.
  std::istringstream csv(readWhole(dir / "a" / "final_state.csv"));
  std::string line;
  std::getline(csv, line);
  int spheres = 0;
  double lowest = 1;  // [m], the lowest point of any sphere
  for (; std::getline(csv, line); ++spheres) {
    double x, y, z, r;
    char comma;
    std::istringstream(line) >> x >> comma >> y >> comma >> z >> comma >> r;
    lowest = std::min(lowest, z - r);
  }
  CHECK(spheres == 1000);
  CHECK(lowest > -1e-4);  // contact overlaps with the plate are micrometres

  // The same config (random seed 1) again: the same numbers and the same final state.
  const json b = run(dir / "b");
  CHECK(physicsOf(b) == physicsOf(a));
  CHECK(readWhole(dir / "b" / "final_state.csv") == readWhole(dir / "a" / "final_state.csv"));
  // Another random seed draws other seeds at other places.
  const json c = run(dir / "c", " --set fill.random_seed=2");
  CHECK(c["fill"]["mean_seed_volume_mm3"] != a["fill"]["mean_seed_volume_mm3"]);
  CHECK(readWhole(dir / "c" / "final_state.csv") != readWhole(dir / "a" / "final_state.csv"));
  fs::remove_all(dir);
}

TEST_CASE("simulate: a bad rain rate or fill method stops before any work") {
  const auto dir = scratch("badrain");
  const auto cfg = tinyConfig(dir, {{"fill", {{"method", "rain"}, {"rain_rate_per_s", 0}}}});
  const auto r = runRepose("simulate '" + cfg.string() + "' --out '" + (dir / "out").string() + "'");
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("/fill/rain_rate_per_s = 0: must be > 0") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "out"));
  const auto m = runRepose("simulate '" + cfg.string() + "' --set fill.rain_rate_per_s=3000 --set fill.method=drop" +
                           " --out '" + (dir / "out").string() + "'");
  CHECK(m.exitCode == 1);
  CHECK(m.err.find("/fill/method = \"drop\": must be one of place, rain") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

namespace {

// A tiny heap filled to a height instead of a count; returns its result.
json fillToHeight(const fs::path& dir, const std::string& method, double heightMm, int count) {
  const auto cfg = tinyConfig(dir, {{"fill", {{"method", method}, {"count", count}, {"height_mm", heightMm}}}});
  const auto out =
      dir / ("out-" + method + "-" + std::to_string(static_cast<int>(heightMm)) + "-" + std::to_string(count));
  const auto r = runRepose("simulate '" + cfg.string() + "' --out '" + out.string() + "' --threads 1 --json");
  REQUIRE_MESSAGE(r.exitCode == 0, r.err);
  return json::parse(r.out);
}

}  // namespace

TEST_CASE("simulate: a fill to a height stops at the height, not the count, placed or rained") {
  const auto dir = scratch("height");
  // A settled seed is about 4 mm thick: the level lands within one seed of the height.
  const json low = fillToHeight(dir, "place", 40, 400);
  CHECK(low["complete"] == true);
  CHECK(low["fill"]["height_mm"] == 40.0);
  CHECK(low["fill"]["batches"].get<int>() >= 2);  // the first batch stays under the height
  CHECK(low["seeds"].get<int>() < 400);
  CHECK(std::abs(low["bed_level_mm"].get<double>() - 40) < 4);
  const json high = fillToHeight(dir, "place", 55, 400);
  CHECK(std::abs(high["bed_level_mm"].get<double>() - 55) < 4);
  CHECK(high["seeds"].get<int>() > low["seeds"].get<int>());
  const json rain = fillToHeight(dir, "rain", 40, 400);
  CHECK(rain["fill"]["method"] == "rain");
  CHECK(rain["seeds"].get<int>() < 400);
  CHECK(std::abs(rain["bed_level_mm"].get<double>() - 40) < 4);
  fs::remove_all(dir);
}

TEST_CASE(
    "simulate: a fill to a height that its count cannot reach says so, and a height above the cylinder is refused") {
  const auto dir = scratch("heightcap");
  // 150 seeds stay below 40 mm. With 100 the heap was so small that, after the eleventh session's
  // change of the last bits, it had too few profile points on one side to be measured.
  const json capped = fillToHeight(dir, "place", 40, 150);
  CHECK(capped["seeds"] == 150);
  CHECK(capped["bed_level_mm"].get<double>() < 40);
  REQUIRE(capped["warnings"].size() >= 1);
  CHECK(capped["warnings"][0].get<std::string>().find("/fill/height_mm: all 150 seeds") != std::string::npos);
  const auto cfg = tinyConfig(dir, {{"fill", {{"height_mm", 210}}}});
  const auto r = runRepose("simulate '" + cfg.string() + "' --out '" + (dir / "out").string() + "'");
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("/fill/height_mm = 210: must be below /cylinder/height_mm (210.0 mm)") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

TEST_CASE("simulate: a --set the config cannot take exits 2, in a calibrate config's set list 1") {
  const auto dir = scratch("usage");
  const auto cfg = tinyConfig(dir);
  for (const char* set : {"=5", "key", "seed_seed.friction=0.3", "fill.count=\"many\""}) {
    CAPTURE(set);
    const auto r =
        runRepose("simulate '" + cfg.string() + "' --out '" + (dir / "out").string() + "' --set '" + set + "'");
    CHECK(r.exitCode == 2);
    CHECK(r.err.rfind("repose: error: --set ", 0) == 0);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  }
  CHECK_FALSE(fs::exists(dir / "out"));
  // The same assignment in a config file is a mistake in the file.
  const auto calibrate = dir / "calibrate.json";
  std::ofstream(calibrate) << json{{"simulation", "tiny.json"},
                                   {"set", {"seed_seed.friction=0.3"}},
                                   {"target", {{"mean_deg", 20}, {"sd_deg", 1}, {"n", 5}}}}
                                  .dump();
  const auto c = runRepose("calibrate '" + calibrate.string() + "' --workdir '" + (dir / "w").string() + "' --plan");
  CHECK(c.exitCode == 1);
  CHECK(c.err.find("unknown key /seed_seed/friction") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("simulate: an --out folder holding a run of another configuration is a usage error, like a finished one") {
  const auto dir = scratch("otherconfig");
  const auto cfg = tinyConfig(dir);
  fs::create_directories(dir / "out");
  std::ofstream(dir / "out" / "progress.json") << json{{"config_hash", "0000000000000000"}}.dump();
  const auto r = runRepose("simulate '" + cfg.string() + "' --out '" + (dir / "out").string() + "' --resume");
  CHECK(r.exitCode == 2);
  CHECK(r.err ==
        "repose: error: " + (dir / "out").string() + ": holds a run of a different configuration; cannot resume\n");
  fs::remove_all(dir);
}

TEST_CASE("simulate: a name that is not a plain label is refused, without a name the label is the file's stem") {
  const auto dir = scratch("label");
  const auto cfg = tinyConfig(dir);
  fs::create_directories(dir / "cwd");
  const auto inCwd = [&](const std::string& args) {
    return runRepose("simulate '" + cfg.string() + "' --threads 1 " + args + " --set output.render=false");
  };
  const auto escaped = inCwd("--set name=../NAME_ESCAPED");
  CHECK(escaped.exitCode == 1);
  CHECK(escaped.err.find("/name = \"../NAME_ESCAPED\": must be a plain label") != std::string::npos);
  const auto absolute = inCwd("--set name=" + (dir / "abs").string());
  CHECK(absolute.exitCode == 1);
  CHECK_FALSE(fs::exists(dir / "abs-out"));
  // Without a name, the default --out is <stem>-out in the working folder: found here by the
  // refusal to overwrite the result it already holds.
  json unnamed = json::parse(readWhole(cfg));
  unnamed.erase("name");
  std::ofstream(dir / "cwd" / "my-heap.json") << unnamed.dump();
  fs::create_directories(dir / "cwd" / "my-heap-out");
  std::ofstream(dir / "cwd" / "my-heap-out" / "result.json") << "{}";
  const int status = std::system(
      ("cd '" + (dir / "cwd").string() + "' && '" + REPOSE_EXE + "' simulate my-heap.json 2>err.txt").c_str());
  CHECK(WEXITSTATUS(status) == 2);
  CHECK(readWhole(dir / "cwd" / "err.txt") ==
        "repose: error: my-heap-out already holds a result.json; choose another --out, or --resume\n");
  CHECK_FALSE(fs::exists(dir / "cwd" / "sh361-out"));
  fs::remove_all(dir);
}

TEST_CASE("simulate: the summary shows the image angle of the views next to the geometric one, and the warnings") {
  const auto dir = scratch("summary");
  const auto cfg = tinyConfig(dir, {{"camera", {{"views", 2}, {"azimuths_deg", nullptr}}}});
  const auto out = dir / "out";
  const auto r = runRepose("simulate '" + cfg.string() + "' --out '" + out.string() + "' --threads 1");
  REQUIRE_MESSAGE(r.exitCode == 0, r.err);
  const json res = json::parse(readWhole(out / "result.json"));
  char geometric[64];
  std::snprintf(geometric, sizeof geometric, "mean %.2f°", res["geometric"]["mean_deg"].get<double>());
  CHECK(r.out.find(std::string("geometric repose angle: left ")) != std::string::npos);
  CHECK(r.out.find(geometric) != std::string::npos);
  const json& image = res["image"];
  if (image.contains("error")) {
    CHECK(r.out.find("image repose angle: not measured (" + image["error"].get<std::string>() + ")") !=
          std::string::npos);
  } else {
    char line[160];
    std::snprintf(line, sizeof line, "image repose angle: mean %.2f° over 2 views (SD %.2f°, SE %.2f°, span %.2f°)",
                  image["mean_deg"].get<double>(), image["sd_deg"].get<double>(), image["se_deg"].get<double>(),
                  image["span_deg"].get<double>());
    CHECK(r.out.find(line) != std::string::npos);
    for (const auto& v : image["views"])
      for (const auto& w : v["warnings"]) CHECK(r.out.find(w.get<std::string>()) != std::string::npos);
  }
  for (const auto& w : res["warnings"]) CHECK(r.out.find("warning: " + w.get<std::string>()) != std::string::npos);
  // Unrendered, the summary says so rather than leaving the image angle out.
  const auto plain = runRepose("simulate '" + cfg.string() + "' --out '" + (dir / "plain").string() +
                               "' --threads 1 --set output.render=false");
  REQUIRE_MESSAGE(plain.exitCode == 0, plain.err);
  CHECK(plain.out.find("image repose angle: not rendered (output/render is false)") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("simulate: a time step the stages cannot use is refused before any work, naming its key") {
  const auto dir = scratch("timestep");
  const auto cfg = tinyConfig(dir);
  const auto out = dir / "out";
  // The softest and densest plausible seed: a Rayleigh step of milliseconds, beyond a 4 ms settle.
  const auto slow = runRepose("simulate '" + cfg.string() + "' --out '" + out.string() +
                              "' --set seed_material.shear_modulus_pa=1e3 --set seed_material.density_kg_m3=30000"
                              " --set stages.settle.min_time_s=0.001 --set stages.settle.max_time_s=0.004");
  CHECK(slow.exitCode == 1);
  CHECK(slow.err.find("/solver/time_step_fraction = 0.2: a time step of ") != std::string::npos);
  CHECK(slow.err.find("is longer than the shortest stage time limit (0.004 s)") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
  // A fraction that makes steps of femtoseconds.
  const auto tiny =
      runRepose("simulate '" + cfg.string() + "' --out '" + out.string() + "' --set solver.time_step_fraction=1e-9");
  CHECK(tiny.exitCode == 1);
  CHECK(tiny.err.find("/solver/time_step_fraction = 1e-09: a time step of ") != std::string::npos);
  CHECK(tiny.err.find("is below 1e-12 s") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
  // The review's probe: a modulus of 1e300 Pa ran every stage for 0 steps "to its time limit".
  const auto stiff = runRepose("simulate '" + cfg.string() + "' --out '" + out.string() +
                               "' --set seed_material.shear_modulus_pa=1e300");
  CHECK(stiff.exitCode == 1);
  CHECK(stiff.err.find("/seed_material/shear_modulus_pa = 1e+300: must be in [1000, 1e+12] Pa") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
  fs::remove_all(dir);
}

TEST_CASE("simulate: an unstable run names /solver/time_step_s, not libdem's WorldDef") {
  const auto dir = scratch("unstable");
  // 2 ms is about fifty Rayleigh steps of these seeds: the first contacts overlap far too much.
  const auto cfg = tinyConfig(dir, {{"solver", {{"time_step_s", 2e-3}}}, {"output", {{"render", false}}}});
  const auto r = runRepose("simulate '" + cfg.string() + "' --out '" + (dir / "out").string() + "' --threads 1");
  CHECK(r.exitCode == 1);
  CHECK(r.err.rfind("repose: error: the run went unstable in stage ", 0) == 0);
  CHECK(r.err.find("; lower /solver/time_step_s (now 0.002 s)") != std::string::npos);
  CHECK(r.err.find("WorldDef") == std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("simulate: running out of memory says what ran out and leaves no empty --out folder") {
  const auto dir = scratch("memory");
  // A cylinder of 2 m holds ten million seeds; an address space of 1.5 GB does not.
  const auto cfg = tinyConfig(dir, {{"fill", {{"count", 10'000'000}}},
                                    {"cylinder", {{"diameter_mm", 2000}, {"height_mm", 2000}}},
                                    {"plate", {{"size_mm", 2500}}}});
  const auto out = dir / "out";
  const int status = std::system(("ulimit -v 1500000; '" + std::string(REPOSE_EXE) + "' simulate '" + cfg.string() +
                                  "' --out '" + out.string() + "' --threads 1 2>'" + (dir / "err.txt").string() + "'")
                                     .c_str());
  CHECK(WEXITSTATUS(status) == 1);
  const std::string err = readWhole(dir / "err.txt");
  CHECK(err.rfind("repose: error: not enough memory for the heap test (stage fill", 0) == 0);
  CHECK(err.find("/fill/count = 10000000") != std::string::npos);
  CHECK(err.find("bad_alloc") == std::string::npos);
  CHECK_FALSE(fs::exists(out));
  fs::remove_all(dir);
}

TEST_CASE("simulate: --resume on a folder without a run says it starts afresh") {
  const auto dir = scratch("fresh");
  const auto cfg = tinyConfig(dir, {{"output", {{"render", false}}}});
  const auto r =
      runRepose("simulate '" + cfg.string() + "' --out '" + (dir / "out").string() + "' --threads 1 --resume --json");
  REQUIRE_MESSAGE(r.exitCode == 0, r.err);
  CHECK(r.err.find("repose: warning: " + (dir / "out").string() + " holds no run to resume; starting a fresh one") !=
        std::string::npos);
  const json res = json::parse(r.out);
  CHECK(res["complete"] == true);
  CHECK_FALSE(res.contains("image"));
  fs::remove_all(dir);
}
