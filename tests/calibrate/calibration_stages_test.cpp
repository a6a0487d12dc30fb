// The calibration's stage decisions on the paper's own tables (Wang et al. 2022, Tables 7-14):
// the stage analysis is a pure function of (design, responses), so no simulation is needed.
#include <algorithm>
#include <cmath>
#include <utility>

#include <doctest/doctest.h>

#include "calibration_stages.h"
#include "csv_table.h"

using namespace repose;
using repose::cli::analyzeScreening;
namespace {

// Table 7, SH361 levels.
std::vector<doe::Factor> sh361Factors() {
  return {{"A", 0.27, 0.60}, {"B", 0.0, 0.20}, {"C", 0.27, 0.57}, {"D", 0.0, 0.20}};
}

// The table's rows as text cells (header left out), read by the CLI's CSV reader.
std::vector<std::vector<std::string>> readCsv(const std::string& name) {
  const auto t = repose::cli::CsvTable::read(std::string(REPOSE_TEST_DATA_DIR) + "/wang2022/" + name);
  std::vector<std::vector<std::string>> rows(t.rowCount());
  for (std::size_t r = 0; r < t.rowCount(); ++r)
    for (std::size_t c = 0; c < t.columns().size(); ++c) rows[r].push_back(t.cell(r, c));
  return rows;
}

// Table 11's response-surface runs: the points (A, B) and their angles.
std::pair<doe::Matrix, std::vector<double>> table11() {
  doe::Matrix actual;
  std::vector<double> y;
  for (const auto& r : readCsv("response_surface_table11.csv")) {
    actual.push_back({std::stod(r[3]), std::stod(r[4])});
    y.push_back(std::stod(r[5]));
  }
  return {actual, y};
}

}  // namespace

TEST_CASE("calibrate stages: Table 8 screening finds A and B significant (Table 9)") {
  doe::Matrix coded;
  std::vector<double> y;
  for (const auto& r : readCsv("plackett_burman_table8.csv")) {
    coded.push_back({std::stod(r[1]), std::stod(r[2]), std::stod(r[3]), std::stod(r[4])});
    y.push_back(std::stod(r[5]));
  }
  const auto factors = sh361Factors();
  const auto s = analyzeScreening(factors, doe::decode(coded, factors), y, 0.05);
  CHECK(s.significant == std::vector<std::size_t>{0, 1});
  // Table 9's standardized effect of A.
  const auto a =
      std::find_if(s.analysis.effects.begin(), s.analysis.effects.end(), [](auto& e) { return e.term == "A"; });
  REQUIRE(a != s.analysis.effects.end());
  CHECK(a->effect == doctest::Approx(13.27).epsilon(0.001));
  // A stricter alpha keeps only A (B's p is 0.0040 in Table 9).
  CHECK(analyzeScreening(factors, doe::decode(coded, factors), y, 0.001).significant == std::vector<std::size_t>{0});
}

TEST_CASE("calibrate stages: steepest-ascent path and best step as Table 10") {
  const auto factors = sh361Factors();
  const auto path = repose::cli::ascentPath(factors, {0, 1}, 5);
  const auto rows = readCsv("steepest_ascent_table10.csv");
  REQUIRE(path.size() == 6);
  std::vector<double> y;
  for (std::size_t i = 0; i < 6; ++i) {
    CHECK(path[i][0] == doctest::Approx(std::stod(rows[i][3])));
    CHECK(path[i][1] == doctest::Approx(std::stod(rows[i][4])));
    CHECK(path[i][2] == doctest::Approx(0.42));  // C, not significant: held at its centre (Table 13)
    CHECK(path[i][3] == doctest::Approx(0.10));
    y.push_back(std::stod(rows[i][5]));
  }
  const auto choice = repose::cli::chooseAscentStep(y, 19.54);
  CHECK(choice.best == 1);  // step 2
  for (std::size_t i : {0u, 2u, 3u, 4u, 5u})
    CHECK(choice.relativeErrorPct[i] == doctest::Approx(std::stod(rows[i][6])).epsilon(0.002));
  // Table 10 prints 5.23 % for step 2, but |19.96 - 19.54| / 19.54 = 2.15 %: a misprint
  // (docs/CALIBRATE.md); the choice of step 2 stands either way.
  CHECK(choice.relativeErrorPct[1] == doctest::Approx(2.149).epsilon(0.001));

  // Table 11: a 3x3 grid centred on step 2 with +-1 step.
  const auto surface = repose::cli::surfaceFactors(factors, {0, 1}, path, 1);
  REQUIRE(surface.size() == 2);
  CHECK(surface[0].low == doctest::Approx(0.270));
  CHECK(surface[0].high == doctest::Approx(0.402));
  CHECK(surface[1].low == doctest::Approx(0.0).epsilon(1e-12));
  CHECK(surface[1].high == doctest::Approx(0.08));
  const auto design = repose::cli::surfaceDesign(surface, "grid", 0);
  CHECK(design.size() == 9);
  for (const auto& r : readCsv("response_surface_table11.csv")) {
    const double a = std::stod(r[3]), b = std::stod(r[4]);
    CHECK(std::any_of(design.begin(), design.end(),
                      [&](auto& d) { return std::abs(d[0] - a) < 1e-9 && std::abs(d[1] - b) < 1e-9; }));
  }
  // At the box's edge the range slides inside instead of going negative.
  const auto edge = repose::cli::surfaceFactors(factors, {0, 1}, path, 0);
  CHECK(edge[1].low == doctest::Approx(0.0).epsilon(1e-12));
  CHECK(edge[1].high == doctest::Approx(0.08));
}

TEST_CASE("calibrate stages: Table 11 surface and target curve through Table 13's A 0.34, B 0.02") {
  const auto [actual, y] = table11();
  const std::vector<doe::Factor> surface{{"A", 0.270, 0.402}, {"B", 0.0, 0.08}};
  repose::cli::SolveRule rule;
  rule.closestTo = {0.34, std::nullopt};
  const auto s = repose::cli::analyzeSurface(surface, actual, y, 19.54, rule);
  CHECK(s.curve.size() > 10);
  CHECK(s.predicted == doctest::Approx(19.54).epsilon(1e-6));
  CHECK(s.chosen[0] == doctest::Approx(0.34).epsilon(0.01));
  // The paper rounds B to 0.02 (Table 13).
  CHECK(std::abs(s.chosen[1] - 0.02) < 0.005);
  for (const auto& p : s.curve) CHECK(s.model.predict(p) == doctest::Approx(19.54).epsilon(1e-6));
  // With no rule the point nearest the design centre is chosen; it is on the curve too.
  const auto centre = repose::cli::analyzeSurface(surface, actual, y, 19.54, {});
  CHECK(centre.model.predict(centre.chosen) == doctest::Approx(19.54).epsilon(1e-6));
  // A target outside what the box can reach is an error that names the reachable range.
  CHECK_THROWS_WITH_AS(repose::cli::analyzeSurface(surface, actual, y, 40.0, rule),
                       doctest::Contains("does not reach the target 40"), std::runtime_error);
}

TEST_CASE("calibrate stages: verification statistics on Table 14's SH361 repeats") {
  const std::vector<double> sim{19.59, 19.67, 19.96, 19.89, 20.01};
  repose::cli::TargetSample phys{19.54, std::sqrt(2.94128), 5, {}};
  const auto v = repose::cli::verify(sim, phys, 0.05);
  const double mean = 19.824, var = 0.03398;  // Table 14's five values (Table 15 prints 0.44498, see docs/STATS.md)
  CHECK(v.mean == doctest::Approx(mean));
  CHECK(v.sd * v.sd == doctest::Approx(var).epsilon(1e-3));
  CHECK(v.F == doctest::Approx(var / 2.94128).epsilon(1e-3));
  CHECK(v.t == doctest::Approx((mean - 19.54) / std::sqrt(var / 5 + 2.94128 / 5)).epsilon(1e-3));
  CHECK_FALSE(v.meanDiffers);
  CHECK(v.varianceDiffers);  // 0.034 against 2.94: the simulation scatters far less than the test rig
  CHECK(v.meanRelativeErrorPct == doctest::Approx(100 * (mean - 19.54) / 19.54));
  CHECK(v.relativeErrorPct[0] == doctest::Approx(0.256).epsilon(0.01));  // Table 14 prints 0.26
}

TEST_CASE(
    "calibrate stages: a round's target beyond the surface's box is solved in the box widened within the limits") {
  const auto [actual, y] = table11();
  const std::vector<doe::Factor> box{{"A", 0.270, 0.402}, {"B", 0.0, 0.08}};
  const std::vector<doe::Factor> limits{sh361Factors()[0], sh361Factors()[1]};  // Table 7
  // Half a width more on each side, except where Table 7's range ends.
  const auto wide = repose::cli::widenedBox(box, limits);
  CHECK(wide[0].low == doctest::Approx(0.27));
  CHECK(wide[0].high == doctest::Approx(0.468));
  CHECK(wide[1].low == doctest::Approx(0.0));
  CHECK(wide[1].high == doctest::Approx(0.12));

  const auto fitted = repose::cli::analyzeSurface(box, actual, y, 19.54, {});
  auto largest = [&](const std::vector<doe::Factor>& b) {
    double m = -1e300;
    for (int i = 0; i <= 200; ++i)
      for (int j = 0; j <= 200; ++j)
        m = std::max(m, fitted.model.predict({b[0].low + (b[0].high - b[0].low) * i / 200,
                                              b[1].low + (b[1].high - b[1].low) * j / 200}));
    return m;
  };
  const double inBox = largest(box), inWide = largest(wide);
  REQUIRE(inWide > inBox + 0.5);  // the widened box reaches higher angles than the design's

  // A target the box reaches is solved in the box, as before.
  auto s = fitted;
  CHECK_FALSE(repose::cli::solveForRound(s, box, limits, 19.54, {}));
  CHECK(s.predicted == doctest::Approx(19.54).epsilon(1e-6));

  // One between the two maxima only in the widened box: the chosen point lies outside the design's
  // box and inside the widened one, on the target.
  const double beyond = 0.5 * (inBox + inWide);
  s = fitted;
  CHECK_THROWS_AS(repose::cli::solveSurface(s, box, beyond, {}), std::runtime_error);
  s = fitted;
  CHECK(repose::cli::solveForRound(s, box, limits, beyond, {}));
  CHECK(s.predicted == doctest::Approx(beyond).epsilon(1e-6));
  bool outside = false;
  for (std::size_t k = 0; k < 2; ++k) {
    CHECK(s.chosen[k] >= wide[k].low - 1e-12);
    CHECK(s.chosen[k] <= wide[k].high + 1e-12);
    outside = outside || s.chosen[k] < box[k].low || s.chosen[k] > box[k].high;
  }
  CHECK(outside);

  // Out of reach of both: the error names the widened box too.
  s = fitted;
  CHECK_THROWS_WITH_AS(repose::cli::solveForRound(s, box, limits, inWide + 5, {}),
                       doctest::Contains("nor inside the box widened by half its width on each side (A 0.27 to 0.468"),
                       std::runtime_error);
  // A box already at its limits is not widened: the box's own error.
  s = fitted;
  CHECK_THROWS_WITH_AS(repose::cli::solveForRound(s, box, box, beyond, {}),
                       doctest::Contains("inside the design's box"), std::runtime_error);
}
