#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <opencv2/imgcodecs.hpp>

#include "repose/image/synthetic_heap.h"
#include "run_command.h"

using namespace repose;

namespace fs = std::filesystem;

namespace {

const std::string kSample = std::string(REPOSE_SOURCE_DIR) + "/samples/material-sh361";

double round2(double v) {
  return std::round(v * 100) / 100;
}

// A scratch directory with the given CSV files and a tests.json naming them.
struct TestDir {
  fs::path dir;
  explicit TestDir(const std::string& name) {
    dir = fs::temp_directory_path() / ("repose-material-" + std::to_string(::getpid()) + "-" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~TestDir() { fs::remove_all(dir); }
  void write(const std::string& file, const std::string& text) const { std::ofstream(dir / file) << text; }
  /// The directory quoted for the shell.
  std::string path() const {
    std::string quoted = "'";
    quoted += dir.string();
    quoted += '\'';
    return quoted;
  }
  std::string file(const std::string& f) const { return (dir / f).string(); }
};

std::string runError(const TestDir& d) {
  const auto r = runRepose("material " + d.path() + " -o " + d.path() + "/out.json");
  CHECK(r.exitCode == 1);
  CHECK(!fs::exists(d.dir / "out.json"));
  return r.err;
}

}  // namespace

TEST_CASE("repose material on the SH361 sample reproduces the paper's Tables 2-5") {
  const auto dir = fs::temp_directory_path() / ("repose-material-good-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const auto r = runRepose("material '" + kSample + "' -o '" + (dir / "material.json").string() + "' --report '" +
                           (dir / "report.md").string() + "' --json");
  REQUIRE(r.exitCode == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j == nlohmann::json::parse(readWhole(dir / "material.json")));
  CHECK(j["format"] == "repose-material/1");
  CHECK(j["name"] == "SH361");
  // The keys repose simulate reads, at the paper's values (§2.1, §3.1, Tables 2-5).
  CHECK(round2(j["density_kg_m3"].get<double>()) == 461.52);
  CHECK(j["poisson_ratio"].get<double>() == 0.35);
  CHECK(std::round(j["youngs_modulus_pa"].get<double>() / 1e4) == 2269);
  CHECK(std::round(j["shear_modulus_pa"].get<double>() / 1e4) == 840);
  CHECK(round2(j["restitution"]["seed_seed"].get<double>()) == 0.41);
  CHECK(round2(j["restitution"]["seed_steel"].get<double>()) == 0.49);
  CHECK(round2(j["static_friction"]["seed_seed"].get<double>()) == 0.44);
  CHECK(round2(j["static_friction"]["seed_steel"].get<double>()) == 0.41);
  CHECK(j["volume_distribution"]["type"] == "normal");
  CHECK(round2(j["volume_distribution"]["mean_mm3"].get<double>()) == 299.55);
  CHECK(round2(j["volume_distribution"]["sd_mm3"].get<double>()) == 64.94);
  CHECK(round2(j["size"]["length_mm"].get<double>()) == 22.34);
  CHECK(round2(j["size"]["width_mm"].get<double>()) == 9.30);
  CHECK(round2(j["size"]["thickness_mm"].get<double>()) == 4.64);
  CHECK(round2(j["repose_angle"]["mean_deg"].get<double>()) == 19.54);
  CHECK(round2(j["repose_angle"]["sd_deg"].get<double>()) == 1.72);
  CHECK(j["repose_angle"]["n"] == 5);

  // Table 2. The constructed compression rows were built for E's mean, SD, min and max; G's four
  // numbers then follow from eq. 14 alone and agree with the paper's SH361 row.
  const auto& s = j["statistics"];
  const auto row = [&](const char* key) {
    const auto& q = s[key];
    return std::array<double, 4>{round2(q["mean"]), round2(q["sd"]), round2(q["min"]), round2(q["max"])};
  };
  CHECK(row("youngs_modulus_mpa") == std::array<double, 4>{22.69, 5.93, 15.98, 35.93});
  CHECK(row("shear_modulus_mpa") == std::array<double, 4>{8.40, 2.20, 5.92, 13.31});
  CHECK(row("restitution_seed_seed") == std::array<double, 4>{0.41, 0.10, 0.23, 0.61});  // Table 3
  CHECK(row("restitution_seed_steel") == std::array<double, 4>{0.49, 0.13, 0.24, 0.66});
  CHECK(row("static_friction_seed_seed") == std::array<double, 4>{0.44, 0.10, 0.27, 0.60});  // Table 4
  CHECK(row("static_friction_seed_steel") == std::array<double, 4>{0.41, 0.08, 0.27, 0.57});
  CHECK(row("repose_left_deg") == std::array<double, 4>{19.37, 2.88, 16.67, 22.74});  // Table 5
  CHECK(row("repose_right_deg") == std::array<double, 4>{19.72, 2.88, 15.91, 23.38});
  CHECK(row("repose_mean_deg") == std::array<double, 4>{19.54, 1.72, 17.77, 22.18});
  // The sample's interior shapes were tuned (scripts/make_material_samples.py --tune) for these
  // SW p values to come out as the paper's; this checks that tuning still holds.
  const auto swP = [&](const char* key) { return std::round(s[key]["shapiro_wilk_p"].get<double>() * 1000) / 1000; };
  CHECK(swP("youngs_modulus_mpa") == 0.007);
  CHECK(swP("shear_modulus_mpa") == 0.007);  // G = E/2.7: same p, as the paper's SH361 row
  CHECK(swP("restitution_seed_seed") == 0.089);
  CHECK(swP("static_friction_seed_seed") == 0.067);
  CHECK(swP("static_friction_seed_steel") == 0.098);
  CHECK(s["volume_mm3"]["lilliefors_p"].get<double>() >= 0.2);  // SPSS prints "0.200" for p >= 0.2
  CHECK(s["volume_mm3"]["n"] == 100);
  CHECK(s["youngs_modulus_mpa"]["n"] == 30);

  const std::string report = readWhole(dir / "report.md");
  CHECK(report.find("# Material SH361") == 0);
  CHECK(report.find("| Young's modulus E [MPa] | 30 | 22.69 | 5.93 | 15.98 | 35.93 |") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("repose material reads a directory of CSV files without tests.json") {
  TestDir d("plain");
  d.write("restitution.csv", "contact,drop_height_mm,rebound_height_mm\nseed,170,28.577\nsteel,170,40.817\n");
  d.write("friction.csv", "contact,angle_deg\nseed,23.75\nsteel,45\n");
  const auto r = runRepose("material " + d.path() + " -o " + d.path() + "/m.json --json");
  REQUIRE(r.exitCode == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["restitution"]["seed_seed"].get<double>() == doctest::Approx(0.41).epsilon(1e-5));
  CHECK(j["restitution"]["seed_steel"].get<double>() == doctest::Approx(0.49).epsilon(1e-5));
  CHECK(j["static_friction"]["seed_steel"].get<double>() == doctest::Approx(1.0));
  CHECK(!j.contains("density_kg_m3"));
  CHECK(j["not_measured"] == nlohmann::json{"size.csv", "density.csv", "compression.csv", "repose.csv"});
}

TEST_CASE("repose material names the file, row and column of bad input") {
  SUBCASE("missing column") {
    TestDir d("missing");
    d.write("density.csv", "mass_g,volume\n1,2\n");
    CHECK(runError(d) ==
          "repose: error: " + d.file("density.csv") + ": no column 'displaced_volume_cm3' (columns: mass_g, volume)\n");
  }
  SUBCASE("non-numeric cell") {
    TestDir d("nonnumeric");
    d.write("size.csv", "length_mm,width_mm,thickness_mm\n22,9,4\n21,9.1x,4\n");
    CHECK(runError(d) == "repose: error: " + d.file("size.csv") + ": row 3, column 'width_mm': not a number: '9.1x'\n");
  }
  SUBCASE("rebound above the drop height") {
    TestDir d("rebound");
    d.write("restitution.csv", "contact,drop_height_mm,rebound_height_mm\nseed,170,30\nsteel,170,171.5\n");
    CHECK(runError(d) == "repose: error: " + d.file("restitution.csv") +
                             ": row 3, column 'rebound_height_mm': rebound height 171.5 mm is above the drop height "
                             "170 mm (h' <= h)\n");
  }
  SUBCASE("negative deformation") {
    TestDir d("deformation");
    d.write("compression.csv",
            "length_mm,width_mm,thickness_mm,load_n,deformation_mm\n22,9,4.5,40,0.8\n22,9,4.5,40,-0.2\n");
    CHECK(runError(d) == "repose: error: " + d.file("compression.csv") +
                             ": row 3, column 'deformation_mm': deformation must be > 0, got -0.2\n");
  }
  SUBCASE("incline at 90 degrees") {
    TestDir d("angle");
    d.write("friction.csv", "contact,angle_deg\nseed,24\nseed,90\n");
    CHECK(runError(d) == "repose: error: " + d.file("friction.csv") +
                             ": row 3, column 'angle_deg': angle must be in [0, 90) degrees, got 90\n");
  }
  SUBCASE("unknown contact material") {
    TestDir d("contact");
    d.write("friction.csv", "contact,angle_deg\nQ235,24\n");
    CHECK(runError(d) == "repose: error: " + d.file("friction.csv") +
                             ": row 2, column 'contact': unknown contact material 'Q235' (valid: seed, steel)\n");
  }
  SUBCASE("repose angle out of range") {
    TestDir d("repose");
    d.write("repose.csv", "left_deg,right_deg\n19,20\n19,95\n");
    CHECK(runError(d) == "repose: error: " + d.file("repose.csv") +
                             ": row 3, column 'right_deg': angle must be in (0, 90) degrees, got 95\n");
  }
  SUBCASE("unknown key in tests.json") {
    TestDir d("key");
    d.write("tests.json", R"({"name": "x", "densty": "density.csv"})");
    CHECK(runError(d) == "repose: error: " + d.file("tests.json") +
                             ": /densty: unknown key (valid: name, poisson_ratio, size, density, compression, "
                             "restitution, friction, repose, comment)\n");
  }
  SUBCASE("a file tests.json names is missing") {
    TestDir d("nofile");
    d.write("tests.json", R"({"density": "density.csv"})");
    CHECK(runError(d) ==
          "repose: error: " + d.file("tests.json") + ": /density: no such file: " + d.file("density.csv") + "\n");
  }
  SUBCASE("empty directory") {
    TestDir d("empty");
    CHECK(runError(d).find("no tests.json and none of size.csv") != std::string::npos);
  }
}

TEST_CASE("repose material leaves an existing material file alone when the input is bad") {
  TestDir d("keep");
  d.write("out.json", "previous");
  d.write("friction.csv", "contact,angle_deg\nseed,-1\n");
  const auto r = runRepose("material " + d.path() + " -o " + d.path() + "/out.json");
  CHECK(r.exitCode == 1);
  CHECK(readWhole(d.dir / "out.json") == "previous");
  CHECK(runRepose("material").exitCode == 2);
}

TEST_CASE("repose material measures heap photos through the image pipeline") {
  // Five synthetic heap photos with known side angles (libimage's generator), named in a
  // repose.csv `photo` column instead of left_deg/right_deg.
  TestDir d("photos");
  const double angles[][2] = {{18.0, 21.0}, {20.5, 19.0}, {17.5, 22.5}, {21.0, 18.5}, {19.5, 20.0}};
  std::string csv = "photo\n";
  double sumLeft = 0, sumRight = 0;
  for (int i = 0; i < 5; ++i) {
    image::SyntheticHeapOptions o;
    o.width = 800, o.height = 600;
    o.leftDeg = angles[i][0], o.rightDeg = angles[i][1];
    o.noiseSigma = 4;
    o.seed = static_cast<std::uint32_t>(i + 1);
    const std::string name = "heap" + std::to_string(i + 1) + ".png";
    REQUIRE(cv::imwrite(d.file(name), image::drawSyntheticHeap(o).image));
    csv += name + "\n";
    sumLeft += angles[i][0];
    sumRight += angles[i][1];
  }
  d.write("repose.csv", csv);
  const auto r = runRepose("material " + d.path() + " -o " + d.path() + "/m.json --json");
  REQUIRE(r.exitCode == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["repose_angle"]["n"] == 5);
  CHECK(std::abs(j["repose_angle"]["left_deg"].get<double>() - sumLeft / 5) < 0.3);
  CHECK(std::abs(j["repose_angle"]["right_deg"].get<double>() - sumRight / 5) < 0.3);
  CHECK(std::abs(j["repose_angle"]["mean_deg"].get<double>() - (sumLeft + sumRight) / 10) < 0.3);

  d.write("repose.csv", "photo\nheap1.png\nmissing.png\n");
  const auto bad = runRepose("material " + d.path() + " -o " + d.path() + "/m2.json");
  CHECK(bad.exitCode == 1);
  CHECK(bad.err.find(d.file("repose.csv") + ": row 3, column 'photo': ") != std::string::npos);
  CHECK(bad.err.find("missing.png") != std::string::npos);
}
