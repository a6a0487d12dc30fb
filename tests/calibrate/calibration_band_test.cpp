// The band of settings consistent with the target, as both strategies write it: its rule on a
// model worked by hand, and the paper strategy's band on Table 11's surface.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "calibration_band.h"
#include "calibration_stages.h"
#include "calibration_uncertainty.h"
#include "csv_table.h"
#include "repose/doe/prediction.h"
#include "repose/doe/stats_distributions.h"

using namespace repose;
using nlohmann::json;

TEST_CASE("calibration band: the rule |mean − target| <= q √(sd² + SE²) on a model worked by hand") {
  // mean = 20 + 10 x, sd 0.51, q 2, SE 0: in the band where |x| <= 0.102, the grid's 5 points
  // −0.1 … 0.1 (step 0.05); the other factor, y, is held at the chosen 0.3.
  const std::vector<doe::Factor> box{{"x", -1, 1}, {"y", 0, 1}};
  const cli::BandPredictor predict = [](const std::vector<double>& p) {
    CHECK(p[1] == doctest::Approx(0.3));
    return cli::BandPrediction{20 + 10 * p[0], 0.51};
  };
  const json band = cli::bandJson(box, {0}, {0.2, 0.3}, predict, {20.0, 0.0, 2.0, 0.95});
  CHECK(band["plane"] == json::array({"x"}));
  CHECK(band["fixed"]["y"] == 0.3);
  REQUIRE(band["axes"][0].size() == 41);
  REQUIRE(band["in_band"].size() == 1);
  CHECK(band["points"].size() == 5);
  for (const auto& p : band["points"]) CHECK(std::abs(p[0].get<double>()) < 0.101);
  // The target's own standard error widens it: √(0.51² + 0.5²) · 2 = 1.43, |x| <= 0.143.
  const json wider = cli::bandJson(box, {0}, {0.2, 0.3}, predict, {20.0, 0.5, 2.0, 0.95});
  CHECK(wider["points"].size() == 5);
  const json wider2 = cli::bandJson(box, {0}, {0.2, 0.3}, predict, {20.0, 0.9, 2.0, 0.95});  // 2.07: |x| <= 0.207
  CHECK(wider2["points"].size() == 9);
}

TEST_CASE("calibration band: the paper strategy's band on Table 11's surface follows its target curve") {
  const auto t = cli::CsvTable::read(std::string(REPOSE_TEST_DATA_DIR) + "/wang2022/response_surface_table11.csv");
  doe::Matrix actual;
  std::vector<double> y;
  for (std::size_t r = 0; r < t.rowCount(); ++r) {
    actual.push_back({std::stod(t.cell(r, 3)), std::stod(t.cell(r, 4))});
    y.push_back(std::stod(t.cell(r, 5)));
  }
  const std::vector<doe::Factor> surface{{"A", 0.270, 0.402}, {"B", 0.0, 0.08}};
  cli::SolveRule rule;
  rule.closestTo = {0.34, std::nullopt};
  const auto s = cli::analyzeSurface(surface, actual, y, 19.54, rule);
  const double se = 1.72 / std::sqrt(5.0);
  const json band = cli::surfaceBandJson(s, 19.54, se);
  REQUIRE(band.is_object());
  CHECK(band["plane"] == json::array({"A", "B"}));
  const auto atChosen = doe::predictWithIntervals(s.analysis, s.chosen);
  const double q = doe::studentTQuantile(0.975, static_cast<double>(atChosen.df));
  CHECK(band["quantile"].get<double>() == doctest::Approx(q));
  // Every band point obeys the rule; some of the box is in it and some not.
  REQUIRE(band["points"].size() > 20);
  CHECK(band["points"].size() < 41 * 41);
  for (const auto& p : band["points"]) {
    const auto pr = doe::predictWithIntervals(s.analysis, {p[0].get<double>(), p[1].get<double>()});
    CHECK(std::abs(pr.mean - 19.54) <= q * std::hypot(pr.seMean, se) + 1e-9);
  }
  // The target curve runs inside the band: the grid point nearest each curve point is in it
  // unless the band is thinner there than the grid's step.
  std::size_t inside = 0;
  for (const auto& c : s.curve) {
    const auto ix = static_cast<std::size_t>(std::lround((c[0] - 0.270) / (0.132 / 40)));
    const auto iy = static_cast<std::size_t>(std::lround(c[1] / (0.08 / 40)));
    inside += band["in_band"][iy][ix].get<bool>() ? 1 : 0;
  }
  CHECK(inside == s.curve.size());
}
