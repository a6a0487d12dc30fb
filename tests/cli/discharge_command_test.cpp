// `repose discharge` as a user runs it: scale logs of known steady rates, their summary, the
// plot, and the logs it refuses with the file and row named.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "run_command.h"
#include "scratch_dir.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// A log sampled every 0.05 s: nothing until 1 s, a start-up to 10 g at 1.5 s, then `rate` g/s
// up to 200 g, a scale's wobble of ±0.3 g; in kilograms when `kg`.
fs::path writeLog(const fs::path& dir, const std::string& name, double rate, bool kg = false) {
  const auto file = dir / name;
  std::ofstream out(file);
  out << "time_s," << (kg ? "mass_kg" : "mass_g") << "\n";
  for (int i = 0; i <= 160; ++i) {
    const double t = 0.05 * i;
    double m = t <= 1 ? 0 : t <= 1.5 ? 10 * (t - 1) * (t - 1) / 0.25 : 10 + rate * (t - 1.5);
    m = std::min(m, 200.0) + 0.3 * std::sin(7.3 * i);
    out << t << ',' << (kg ? m / 1000 : m) << '\n';
  }
  return file;
}

// Built by appending: GCC 12 warns (-Wrestrict, a false positive) on "'" + s + "'" inlined here.
std::string quoted(const fs::path& p) {
  std::string s(1, '\'');
  s += p.string();
  s += '\'';
  return s;
}

}  // namespace

TEST_CASE("discharge: the steady rates of three logs, their mean and SD, and a plot per log") {
  const ScratchDir dir("repose-discharge-");
  const auto a = writeLog(dir.path(), "a.csv", 40), b = writeLog(dir.path(), "b.csv", 41, true),
             c = writeLog(dir.path(), "c.csv", 39.5);
  auto r = runRepose("discharge " + quoted(a) + " " + quoted(b) + " " + quoted(c) + " --json --plot " +
                     quoted(dir.path() / "plots"));
  REQUIRE(r.exitCode == 0);
  const json out = json::parse(r.out);
  REQUIRE(out["logs"].size() == 3);
  CHECK(out["logs"][0]["rate_g_s"].get<double>() == doctest::Approx(40).epsilon(0.005));
  CHECK(out["logs"][1]["rate_g_s"].get<double>() == doctest::Approx(41).epsilon(0.005));  // read in kg
  CHECK(out["logs"][2]["rate_g_s"].get<double>() == doctest::Approx(39.5).epsilon(0.005));
  for (const auto& log : out["logs"]) {
    CHECK(log["ci_g_s"][0].get<double>() < log["rate_g_s"].get<double>());
    CHECK(log["ci_g_s"][1].get<double>() > log["rate_g_s"].get<double>());
    CHECK(log["window_s"][0].get<double>() > 2.0);  // after the start-up
    CHECK(log["window_s"][1].get<double>() < 5.5);  // before the plateau
  }
  CHECK(out["summary"]["n"] == 3);
  CHECK(out["summary"]["mean_g_s"].get<double>() == doctest::Approx((40 + 41 + 39.5) / 3).epsilon(0.005));
  CHECK(out["summary"]["sd_g_s"].get<double>() == doctest::Approx(0.7638).epsilon(0.02));
  CHECK(fs::exists(dir.path() / "plots" / "a_discharge.png"));
  CHECK(fs::exists(dir.path() / "plots" / "c_discharge.png"));
  // The text form: a row per log and the summary line.
  r = runRepose("discharge " + quoted(a) + " " + quoted(c));
  CHECK(r.exitCode == 0);
  CHECK(r.out.find("a.csv") != std::string::npos);
  CHECK(r.out.find("2 logs: mean 39.7") != std::string::npos);
  // A narrower window reads the same rate where the flow is steady.
  r = runRepose("discharge " + quoted(a) + " --json --window 0.4 0.6");
  CHECK(json::parse(r.out)["logs"][0]["rate_g_s"].get<double>() == doctest::Approx(40).epsilon(0.01));
}

TEST_CASE("discharge: bad logs and options are refused, naming the file, row or option") {
  const ScratchDir dir("repose-discharge-bad-");
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir.path() / name) << text;
    return quoted(dir.path() / name);
  };
  auto r = runRepose("discharge " + write("back.csv", "time_s,mass_g\n0,0\n1,5\n0.5,7\n2,9\n"));
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("back.csv: row 4: the time does not increase (1 s, then 0.5 s)") != std::string::npos);
  r = runRepose("discharge " + write("flat.csv", "time_s,mass_g\n0,5\n1,5\n2,4\n3,5\n"));
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("flat.csv: the mass never rises") != std::string::npos);
  r = runRepose("discharge " + write("cols.csv", "t,weight\n0,5\n1,6\n2,7\n3,8\n"));
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("cols.csv: no column 'mass_g' (columns: t, weight)") != std::string::npos);
  r = runRepose("discharge " + write("unit.csv", "time_s,weight\n0,5\n1,6\n2,7\n3,8\n") + " --mass-column weight");
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("the unit of column 'weight' is not known") != std::string::npos);
  r = runRepose("discharge " + write("text.csv", "time_s,mass_g\n0,5\n1,x\n2,7\n3,8\n"));
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("text.csv: row 3, column 'mass_g': not a number: 'x'") != std::string::npos);
  r = runRepose("discharge " + write("ok.csv", "time_s,mass_g\n0,0\n1,1\n2,2\n3,3\n4,4\n5,5\n") + " --window 0.8 0.2");
  CHECK(r.exitCode == 2);
  CHECK(r.err.find("--window") != std::string::npos);
  r = runRepose("discharge " + quoted(dir.path() / "missing.csv"));
  CHECK(r.exitCode != 0);
  CHECK(r.err.find("missing.csv") != std::string::npos);
}
