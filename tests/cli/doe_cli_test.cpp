// repose design / analyze / optimize as a user runs them, on the paper's tables.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "csv_table.h"
#include "run_command.h"
#include "scratch_dir.h"

namespace {

const std::string kData = std::string(REPOSE_TEST_DATA_DIR) + "/wang2022/";

std::filesystem::path scratch(const std::string& name) {
  static const ScratchDir dir("repose-doe-cli-");
  return dir.path() / name;
}

void writeText(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
}

// The usability review's 11-run design in A and B with its run columns (a face-centred CCD).
const std::string kCcdResponses =
    "std,run,A,B,angle\n1,1,0.2,0.0,10.586\n2,2,0.6,0.0,16.235\n3,3,0.2,0.2,22.62\n4,4,0.6,0.2,28.771\n"
    "5,5,0.4,0.1,20.872\n6,6,0.4,0.1,21.209\n7,7,0.4,0.1,20.893\n8,8,0.2,0.1,16.969\n9,9,0.6,0.1,23.46\n"
    "10,10,0.4,0.0,13.84\n11,11,0.4,0.2,26.764\n";

// The quadratic model of kCcdResponses, saved for `repose optimize`.
std::string ccdModel() {
  const auto data = scratch("ccd_resp.csv"), model = scratch("ccd_model.json");
  writeText(data, kCcdResponses);
  const auto r =
      runRepose("analyze " + data.string() + " --response angle --model quadratic --save-model " + model.string());
  REQUIRE(r.exitCode == 0);
  return model.string();
}

const nlohmann::json& referenceCase(const std::string& id) {
  static const nlohmann::json cases = [] {
    std::ifstream in(std::string(REPOSE_TEST_DATA_DIR) + "/reference/reference_cases.json");
    return nlohmann::json::parse(in)["cases"];
  }();
  for (const auto& c : cases)
    if (c["id"] == id) return c;
  throw std::runtime_error("no reference case " + id);
}

double relativeError(double x, double certified) {
  return std::abs(x - certified) / std::abs(certified);
}

}  // namespace

TEST_CASE("repose design pb --runs 12 --center 1 prints Table 8's design as CSV") {
  const auto r = runRepose("design pb --runs 12 --factors A,B,C,D --center 1");
  REQUIRE(r.exitCode == 0);
  const auto got = repose::cli::CsvTable::parse(r.out, "stdout");
  const auto paper = repose::cli::CsvTable::read(kData + "plackett_burman_table8.csv");
  REQUIRE(got.rowCount() == 13);
  CHECK(got.columns() == std::vector<std::string>{"std", "run", "A", "B", "C", "D"});
  for (const char* f : {"A", "B", "C", "D"}) CHECK(got.numbers(f) == paper.numbers(f));
}

TEST_CASE("repose design: a seed randomises the run order reproducibly, levels give actual settings") {
  const auto a = runRepose("design pb --runs 12 -k 4 --center 1 --seed 5");
  const auto b = runRepose("design pb --runs 12 -k 4 --center 1 --seed 5");
  REQUIRE(a.exitCode == 0);
  CHECK(a.out == b.out);
  const auto t = repose::cli::CsvTable::parse(a.out, "stdout");
  auto std_ = t.numbers("std");
  CHECK(t.numbers("run") == std::vector<double>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13});
  CHECK(std_ != t.numbers("run"));
  std::sort(std_.begin(), std_.end());
  CHECK(std_ == t.numbers("run"));

  const auto levels = scratch("levels.csv");
  writeText(levels, "factor,low,high\nA,0.27,0.60\nB,0,0.2\n");
  const auto j = runRepose("design bbd --factors A,B,C --center 3 --json --levels " + levels.string());
  CHECK(j.exitCode == 1);  // C has no levels
  CHECK(j.err.find("no levels for factor 'C'") != std::string::npos);
  const auto ff = runRepose("design ff --factors A,B --three-level --json --levels " + levels.string());
  REQUIRE(ff.exitCode == 0);
  const auto js = nlohmann::json::parse(ff.out);
  REQUIRE(js["runs"].size() == 9);
  CHECK(js["runs"][0]["coded"] == std::vector<double>{-1, -1});
  CHECK(js["runs"][4]["actual"][0].get<double>() == doctest::Approx(0.435));
  CHECK(js["runs"][8]["actual"][1].get<double>() == doctest::Approx(0.2));
}

TEST_CASE("repose design bbd, ccd, frac, lhs and steepest") {
  const auto bbd = runRepose("design bbd -k 3 --center 3");
  REQUIRE(bbd.exitCode == 0);
  CHECK(repose::cli::CsvTable::parse(bbd.out, "bbd").rowCount() == 15);
  const auto ccd = runRepose("design ccd -k 2 --center 4 --axial-center 4 --json");
  REQUIRE(ccd.exitCode == 0);
  const auto cj = nlohmann::json::parse(ccd.out);
  CHECK(cj["runs"].size() == 16);
  CHECK(cj["runs"][8]["coded"][0].get<double>() == doctest::Approx(-std::sqrt(2.0)));
  const auto frac = runRepose("design frac -k 4 --generators D=ABC");
  REQUIRE(frac.exitCode == 0);
  const auto ft = repose::cli::CsvTable::parse(frac.out, "frac");
  for (std::size_t r = 0; r < ft.rowCount(); ++r)
    CHECK(ft.numbers("D")[r] == ft.numbers("A")[r] * ft.numbers("B")[r] * ft.numbers("C")[r]);
  const auto lhs = runRepose("design lhs --runs 8 -k 3 --seed 2");
  REQUIRE(lhs.exitCode == 0);
  CHECK(repose::cli::CsvTable::parse(lhs.out, "lhs").rowCount() == 8);

  // Table 10 from the paper's step sizes.
  const auto out = scratch("path.csv");
  const auto st =
      runRepose("design steepest --factors A,B --start 0.27,0 --step 0.066,0.04 --steps 6 -o " + out.string());
  REQUIRE(st.exitCode == 0);
  const auto path = repose::cli::CsvTable::read(out);
  const auto t10 = repose::cli::CsvTable::read(kData + "steepest_ascent_table10.csv");
  for (std::size_t s = 0; s < 6; ++s) {
    CHECK(path.numbers("A")[s] == doctest::Approx(t10.numbers("A")[s]));
    CHECK(path.numbers("B")[s] == doctest::Approx(t10.numbers("B")[s]));
  }
  const auto bad = runRepose("design pb --runs 10 -k 4");
  CHECK(bad.exitCode == 1);
  CHECK(bad.err == "repose: error: Plackett-Burman designs have 8, 12, 16, 20 or 24 runs, not 10\n");
  CHECK(runRepose("design nope -k 2").exitCode == 2);
}

TEST_CASE("repose analyze --json on Table 11 gives Table 12 with the documented keys") {
  const auto r = runRepose("analyze " + kData +
                           "response_surface_table11.csv --response SH363_deg --factors SH363_A,SH363_B "
                           "--model quadratic --json");
  REQUIRE(r.exitCode == 0);
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"coefficients", "coefficients_actual", "anova", "fit"}) CHECK(j.contains(key));
  for (const char* key : {"term", "estimate", "std_error", "t", "p"}) CHECK(j["coefficients"][0].contains(key));
  for (const char* key : {"source", "ss", "df", "ms", "F", "p"}) CHECK(j["anova"][0].contains(key));
  for (const char* key : {"r2", "r2_adj", "r2_pred", "press", "cv_pct", "adeq_precision", "residual_sd", "n", "p"})
    CHECK(j["fit"].contains(key));
  CHECK(j["fit"]["r2"].get<double>() == doctest::Approx(0.9432).epsilon(1e-4));
  CHECK(j["fit"]["adeq_precision"].get<double>() == doctest::Approx(9.2008).epsilon(1e-5));
  CHECK(j["fit"]["n"] == 9);
  CHECK(j["fit"]["p"] == 6);
  CHECK(j["anova"][0]["source"] == "Model");
  CHECK(j["anova"][0]["F"].get<double>() == doctest::Approx(9.97).epsilon(1e-3));
  CHECK(j["coefficients_actual"][3]["term"] == "SH363_A*SH363_B");
  CHECK(j["coefficients_actual"][3]["estimate"].get<double>() == doctest::Approx(-488.09524).epsilon(1e-7));
  CHECK(j["anova"].back()["ms"].is_null());
  CHECK(j["canonical"]["kind"] == "saddle point");
  CHECK(j["canonical"]["stationary_point_coded"].contains("SH363_A"));
}

TEST_CASE("repose analyze on Table 8 prints the screening table with curvature") {
  const auto r = runRepose("analyze " + kData + "plackett_burman_table8.csv --response SH361_deg --factors A,B,C,D");
  REQUIRE(r.exitCode == 0);
  CHECK(r.out.find("Curvature") != std::string::npos);
  CHECK(r.out.find("Standardized effects") != std::string::npos);
  const auto j = nlohmann::json::parse(
      runRepose("analyze " + kData + "plackett_burman_table8.csv --response SH361_deg --factors A,B,C,D --json").out);
  CHECK(j["anova"][0]["F"].get<double>() == doctest::Approx(20.30).epsilon(1e-3));
  CHECK(j["effects"][0]["effect"].get<double>() == doctest::Approx(13.27).epsilon(1e-3));
  CHECK(j["curvature_tested"] == true);
  CHECK(j["canonical"].is_null());  // a first-order model has no stationary point
}

TEST_CASE("repose analyze --save-model then optimize --target 19.54 reports the target curve") {
  const auto model = scratch("sh361.json");
  const auto a = runRepose("analyze " + kData + "response_surface_table11.csv --response SH361_deg --factors " +
                           "SH361_A,SH361_B --model quadratic --save-model " + model.string());
  REQUIRE(a.exitCode == 0);
  const auto o = runRepose("optimize " + model.string() + " --target 19.54 --json --points 15");
  REQUIRE(o.exitCode == 0);
  const auto j = nlohmann::json::parse(o.out);
  REQUIRE(j["curve"]["branches"].size() == 1);
  const auto& pts = j["curve"]["branches"][0];
  CHECK(pts.size() == 15);
  double nearest = 1e9;
  for (const auto& p : pts) {
    CHECK(p["predicted"].get<double>() == doctest::Approx(19.54).epsilon(1e-10));
    nearest = std::min(
        nearest, std::hypot((p["SH361_A"].get<double>() - 0.34) / 0.132, (p["SH361_B"].get<double>() - 0.02) / 0.08));
  }
  CHECK(nearest < 0.05);
  CHECK(j["solutions"][0]["overall_desirability"].get<double>() == doctest::Approx(1).epsilon(1e-6));

  const auto bounded = runRepose("optimize " + model.string() + " --target 19.54 --bounds SH361_B=0.01:0.03 --json");
  REQUIRE(bounded.exitCode == 0);
  const auto bj = nlohmann::json::parse(bounded.out);
  REQUIRE(bj["curve"]["branches"].size() == 1);
  for (const auto& p : bj["curve"]["branches"][0]) {
    CHECK(p["SH361_B"].get<double>() >= 0.01);
    CHECK(p["SH361_B"].get<double>() <= 0.03);
  }
  // The PB screening model steers a steepest-ascent path.
  const auto pb = scratch("pb.json");
  REQUIRE(runRepose("analyze " + kData + "plackett_burman_table8.csv --response SH361_deg --factors A,B,C,D " +
                    "--save-model " + pb.string())
              .exitCode == 0);
  const auto path = runRepose("design steepest --model " + pb.string() + " --steps 3 --json");
  REQUIRE(path.exitCode == 0);
  const auto pj = nlohmann::json::parse(path.out);
  CHECK(pj["runs"][1]["coded"][0].get<double>() > pj["runs"][1]["coded"][1].get<double>());
  CHECK(pj["runs"][1]["coded"][3].get<double>() < 0);

  CHECK(runRepose("optimize " + model.string() + " --target 19.54 --bounds Q=0:1").exitCode == 2);
  CHECK(runRepose("optimize " + model.string()).exitCode == 2);
}

TEST_CASE("repose analyze: bad cells, constant responses, too few runs and aliased terms are one-line errors") {
  const auto bad = scratch("bad.csv");
  writeText(bad, "A,B,y\n-1,-1,1\n1,x,2\n-1,1,3\n1,1,4\n");
  auto r = runRepose("analyze " + bad.string() + " --response y");
  CHECK(r.exitCode == 1);
  CHECK(r.err == "repose: error: " + bad.string() + ": row 3, column 'B': not a number: 'x'\n");

  const auto flat = scratch("flat.csv");
  writeText(flat, "A,B,y\n-1,-1,2\n1,-1,2\n-1,1,2\n1,1,2\n");
  r = runRepose("analyze " + flat.string() + " --response y");
  CHECK(r.exitCode == 1);
  CHECK(r.err.find("the response is constant") != std::string::npos);

  const auto few = scratch("few.csv");
  writeText(few, "A,B,y\n-1,-1,2\n1,-1,3\n-1,1,5\n1,1,4\n");
  r = runRepose("analyze " + few.string() + " --response y --model quadratic");
  CHECK(r.exitCode == 1);
  CHECK(r.err == "repose: error: 4 runs cannot fit 6 model terms (need at least 6 runs)\n");

  // Saturated (4 runs, 4 terms): it fits, with no residual left for F tests.
  r = runRepose("analyze " + few.string() + " --response y --model A+B+AB --json");
  REQUIRE(r.exitCode == 0);
  CHECK(nlohmann::json::parse(r.out)["anova"][0]["F"].is_null());
  // In a 2^2 factorial A² is 1 in every run, the same column as the intercept.
  r = runRepose("analyze " + few.string() + " --response y --model A+B+A^2");
  CHECK(r.exitCode == 1);
  CHECK(r.err ==
        "repose: error: the runs cannot estimate every model term (rank 3 of 4): A^2 is aliased with "
        "Intercept\n");

  r = runRepose("analyze " + few.string() + " --response y --model A+Q");
  CHECK(r.exitCode == 2);
  CHECK(r.err.find("unknown factor 'Q'") != std::string::npos);
}

TEST_CASE("repose analyze --no-intercept fits through the actual origin: NIST StRD NoInt1 and NoInt2 certified") {
  for (const char* id : {"nist_lls_noint1", "nist_lls_noint2"}) {
    INFO(std::string(id));
    const auto& c = referenceCase(id);
    std::ostringstream csv;
    csv.precision(17);
    csv << "x,y\n";
    for (std::size_t i = 0; i < c["inputs"]["y"].size(); ++i)
      csv << c["inputs"]["x"][i][0].get<double>() << ',' << c["inputs"]["y"][i].get<double>() << '\n';
    const auto data = scratch(std::string(id) + ".csv");
    writeText(data, csv.str());
    const auto r = runRepose("analyze " + data.string() + " --response y --factors x --no-intercept --json");
    REQUIRE(r.exitCode == 0);
    const auto j = nlohmann::json::parse(r.out);
    const auto& ex = c["expected"];
    CHECK(j["no_intercept_origin"] == "actual");
    REQUIRE(j["coefficients_actual"].size() == 1);
    const auto& b = j["coefficients_actual"][0];
    CHECK(b["term"] == "x");
    // NIST certifies 15 digits; 1e-14 leaves one for the arithmetic.
    CHECK(relativeError(b["estimate"], ex["coef"][0]) < 1e-14);
    CHECK(relativeError(b["std_error"], ex["se"][0]) < 1e-14);
    CHECK(relativeError(j["fit"]["residual_sd"], ex["resid_sd"]) < 1e-14);
    CHECK(relativeError(j["fit"]["r2"], ex["r_squared"]) < 1e-14);
    CHECK(relativeError(j["anova"][0]["ss"], ex["anova"]["reg_SS"]) < 1e-14);
    CHECK(relativeError(j["anova"][0]["F"], ex["anova"]["F"]) < 1e-14);
  }
  const auto plain =
      runRepose("analyze " + scratch("nist_lls_noint1.csv").string() + " --response y --factors x --no-intercept");
  REQUIRE(plain.exitCode == 0);
  CHECK(plain.out.find("no intercept: through the origin of the actual units") != std::string::npos);
  CHECK(plain.out.find("ANOVA (partial sums of squares, actual units)") != std::string::npos);
  CHECK(plain.out.find("y = 2.07438*x\n") != std::string::npos);
}

TEST_CASE("repose analyze --no-intercept-coded fits through the design centre, and says so") {
  // NoInt1 is y = 135 + 5 x_coded: through the coded origin the slope is 5 and y = x - 65.
  const auto data = scratch("noint1_coded.csv");
  std::string csv = "x,y\n";
  for (int i = 0; i <= 10; ++i) csv += std::to_string(60 + i) + "," + std::to_string(130 + i) + "\n";
  writeText(data, csv);
  const auto r = runRepose("analyze " + data.string() + " --response y --factors x --no-intercept-coded --json");
  REQUIRE(r.exitCode == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["no_intercept_origin"] == "coded");
  REQUIRE(j["coefficients"].size() == 1);
  CHECK(j["coefficients"][0]["estimate"].get<double>() == doctest::Approx(5).epsilon(1e-13));
  REQUIRE(j["coefficients_actual"].size() == 2);
  CHECK(j["coefficients_actual"][0]["term"] == "Intercept");
  CHECK(j["coefficients_actual"][0]["estimate"].get<double>() == doctest::Approx(-65).epsilon(1e-13));
  const auto both = runRepose("analyze " + data.string() + " --response y --no-intercept --no-intercept-coded");
  CHECK(both.exitCode == 2);
  CHECK(both.err == "repose: error: --no-intercept excludes --no-intercept-coded\n");
}

TEST_CASE(
    "repose design ccd --alpha: orthogonal-blocking is rsm's and pyDOE3's orthogonal, orthogonal-quadratic dexpy's") {
  // Axial run 1 of k = 3 and k = 4 with 4 + 4 centre points (tests/data/designs).
  auto axial = [](const std::string& alpha, int k) {
    const auto r =
        runRepose("design ccd -k " + std::to_string(k) + " --center 4 --axial-center 4 --json --alpha " + alpha);
    REQUIRE(r.exitCode == 0);
    const auto j = nlohmann::json::parse(r.out);
    return -j["runs"][(1 << k) + 4]["coded"][0].get<double>();
  };
  CHECK(axial("orthogonal-blocking", 3) == doctest::Approx(1.8257418583505536).epsilon(1e-12));
  CHECK(axial("orthogonal-blocking", 4) == doctest::Approx(2.1908902300206647).epsilon(1e-12));
  CHECK(axial("orthogonal", 3) == doctest::Approx(1.8257418583505536).epsilon(1e-12));
  CHECK(axial("orthogonal-quadratic", 3) == doctest::Approx(1.622729053388396).epsilon(1e-12));
  CHECK(axial("orthogonal-quadratic", 4) == doctest::Approx(1.8203594422489096).epsilon(1e-12));
  const auto help = runRepose("design --help");
  CHECK(help.out.find("orthogonal-blocking (also 'orthogonal', as R rsm and pyDOE3 name it)") != std::string::npos);
  CHECK(help.out.find("orthogonal-quadratic") != std::string::npos);
  const auto bad = runRepose("design ccd -k 3 --alpha orthogonality");
  CHECK(bad.exitCode == 2);
  CHECK(bad.err ==
        "repose: error: --alpha: 'orthogonality' is not rotatable, orthogonal-blocking (orthogonal), "
        "orthogonal-quadratic or a positive number\n");
}

TEST_CASE("repose analyze reads Excel's CSV UTF-8: the byte-order mark is not part of the first name") {
  const auto plain = scratch("plain.csv"), bom = scratch("bom.csv");
  writeText(plain, kCcdResponses);
  writeText(bom, "\xEF\xBB\xBF" + kCcdResponses);
  const auto a = runRepose("analyze " + plain.string() + " --response angle --model quadratic --json");
  const auto b = runRepose("analyze " + bom.string() + " --response angle --model quadratic --json");
  REQUIRE(b.exitCode == 0);
  CHECK(b.err.empty());
  const auto j = nlohmann::json::parse(b.out);
  CHECK(j["fit"]["p"] == 6);  // A and B only: std and run are not factors
  CHECK(j["factors"].size() == 2);
  CHECK(b.out == a.out);
}

TEST_CASE("repose analyze warns when a default factor column is a run index 1..n") {
  // The review's data with its std column renamed: it would be fitted as a third factor.
  std::string text = kCcdResponses;
  text.replace(0, 3, "idx");
  const auto data = scratch("indexed.csv");
  writeText(data, text);
  const auto r = runRepose("analyze " + data.string() + " --response angle --json");
  REQUIRE(r.exitCode == 0);
  const std::string warning =
      "column 'idx' is 1, 2, ..., 11 in row order, a run index, and is fitted as a factor: name the factors with "
      "--factors";
  CHECK(r.err == "repose: warning: " + warning + "\n");
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["warnings"] == std::vector<std::string>{warning});
  const auto named = runRepose("analyze " + data.string() + " --response angle --factors A,B --json");
  REQUIRE(named.exitCode == 0);
  CHECK(named.err.empty());
  CHECK(nlohmann::json::parse(named.out)["warnings"].empty());
}

TEST_CASE("repose analyze refuses an infinite value as it refuses NaN, naming the cell") {
  std::string text = kCcdResponses;
  text.replace(text.find("28.771"), 6, "inf");
  const auto data = scratch("inf.csv");
  writeText(data, text);
  const auto r = runRepose("analyze " + data.string() + " --response angle --model quadratic");
  CHECK(r.exitCode == 1);
  CHECK(r.err == "repose: error: " + data.string() + ": row 5, column 'angle': 'inf' is not a finite value\n");
  CHECK(r.out.empty());
}

TEST_CASE("repose optimize refuses non-finite targets, goals and bounds as usage errors naming the option") {
  const auto model = ccdModel();
  const std::pair<std::string, std::string> cases[] = {
      {"--target nan", "--target: 'nan' is not a finite number"},
      {"--target inf", "--target: 'inf' is not a finite number"},
      {"--goal target=nan", "--goal target=nan: 'nan' is not a finite number"},
      {"--goal range=10:inf", "--goal range=10:inf: 'inf' is not a finite number"},
      {"--target 20 --bounds A=-inf:inf", "--bounds A=-inf:inf: '-inf' is not a finite number"},
  };
  for (const auto& c : cases) {
    const auto& args = c.first;  // not a structured binding: clang 14 cannot capture one
    const auto& message = c.second;
    CAPTURE(args);
    const auto r = runRepose("optimize " + model + " " + args);
    CHECK(r.exitCode == 2);
    CHECK(r.err == "repose: error: " + message + "\n");
  }
}

TEST_CASE("repose optimize says the predicted range when the target is out of reach, and warns of extrapolation") {
  const auto model = ccdModel();
  const auto far = runRepose("optimize " + model + " --target 1e308 --json");
  REQUIRE(far.exitCode == 0);
  const auto j = nlohmann::json::parse(far.out);
  CHECK(j["curve"]["branches"].empty());
  const double lowest = j["curve"]["predicted_range"][0], highest = j["curve"]["predicted_range"][1];
  REQUIRE(lowest < highest);
  // The range is where the curve exists: just inside it there is one, just outside none.
  auto branches = [&](double target) {
    std::ostringstream t;
    t.precision(17);
    t << target;
    const auto r = runRepose("optimize " + model + " --json --target " + t.str());
    REQUIRE(r.exitCode == 0);
    return nlohmann::json::parse(r.out)["curve"]["branches"].size();
  };
  CHECK(branches(highest - 0.01) > 0);
  CHECK(branches(lowest + 0.01) > 0);
  CHECK(branches(highest + 0.01) == 0);
  CHECK(branches(lowest - 0.01) == 0);
  const auto text = runRepose("optimize " + model + " --target 40");
  REQUIRE(text.exitCode == 0);
  CHECK(text.out.find("inside the bounds: none: on the search grid of A and B the model predicts ") !=
        std::string::npos);

  const auto wide = runRepose("optimize " + model + " --target 20 --bounds A=0:1.4 --json");
  REQUIRE(wide.exitCode == 0);
  const std::string warning =
      "--bounds A=0:1.4 reaches beyond the model's range of A (0.2 to 0.6): the predictions there are extrapolated";
  CHECK(wide.err == "repose: warning: " + warning + "\n");
  CHECK(nlohmann::json::parse(wide.out)["warnings"] == std::vector<std::string>{warning});
  CHECK(runRepose("optimize " + model + " --target 20").err.empty());
}

TEST_CASE("repose design refuses a design beyond its stated maximum as a usage error, before making it") {
  const std::pair<std::string, std::string> cases[] = {
      {"ff -k 21", "design ff: a 2-level full factorial of 21 factors has 2097152 runs; a design has at most 1000000"},
      {"lhs --runs 4000000000 -k 2", "design lhs: a Latin hypercube has 4000000000 runs; a design has at most 1000000"},
      {"ccd -k 2 --center 1000000000",
       "design ccd: a central composite design of 2 factors and 1000000000 + 0 centre points has 1000000008 runs; a "
       "design has at most 1000000"},
      {"steepest --start 0,0 --step 1,1 --steps 4000000000",
       "design steepest: a step path has 4000000000 runs; a design has at most 1000000"},
      {"ff -k 30", "-k 30: -k names at most 26 factors (A to Z); name more with --factors"},
  };
  for (const auto& c : cases) {
    const auto& args = c.first;  // not a structured binding: clang 14 cannot capture one
    const auto& message = c.second;
    CAPTURE(args);
    const auto r = runRepose("design " + args);
    CHECK(r.exitCode == 2);
    CHECK(r.err == "repose: error: " + message + "\n");
  }
  CHECK(runRepose("design --help").out.find("A design has at most 1000000 runs and 10000000 values") !=
        std::string::npos);
}

TEST_CASE("repose design: factor names are distinct names, and -k agrees with --factors") {
  const std::pair<std::string, std::string> cases[] = {
      {"ccd --factors A,A", "--factors: 'A' is named twice"},
      {"ccd --factors A,B -k 3", "-k 3 disagrees with --factors, which names 2: give one of them"},
      {"ccd -k 2 --factors 'A B'", "--factors: 'A B' is not a name (a letter, then letters, digits or _)"},
      {"ff --factors A,2B", "--factors: '2B' is not a name (a letter, then letters, digits or _)"},
  };
  for (const auto& c : cases) {
    const auto& args = c.first;  // not a structured binding: clang 14 cannot capture one
    const auto& message = c.second;
    CAPTURE(args);
    const auto r = runRepose("design " + args);
    CHECK(r.exitCode == 2);
    CHECK(r.err == "repose: error: " + message + "\n");
    CHECK(r.out.empty());
  }
  CHECK(runRepose("design ccd --factors A,B -k 2").exitCode == 0);
  CHECK(runRepose("design ccd --factors Static_mu,rolling2").exitCode == 0);
}
