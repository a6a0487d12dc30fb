// Non-finite targets, limits and bounds are refused by the library before GSL sees them, and the
// target curve says the range of predictions it searched.
#include <cmath>
#include <limits>

#include <doctest/doctest.h>

#include "doe_test_data.h"
#include "repose/doe/analysis.h"
#include "repose/doe/optimize.h"

using namespace repose;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

doe::ResponseModel sh361Model() {
  const auto t = doe_test::readPaperTable("response_surface_table11.csv");
  const auto A = t.numbers("SH361_A"), B = t.numbers("SH361_B"), y = t.numbers("SH361_deg");
  doe::Matrix x;
  for (std::size_t i = 0; i < A.size(); ++i) x.push_back({A[i], B[i]});
  const auto a = doe::analyze(x, y, doe::factorsFromRuns({"A", "B"}, x), doe::ModelTerms::quadratic({"A", "B"}));
  return doe::responseModel(a, "SH361_deg", y);
}

}  // namespace

TEST_CASE("optimisation refuses a non-finite target, limit or bound") {
  const auto m = sh361Model();
  const std::vector<doe::Range> box{{0.27, 0.402}, {0.0, 0.08}};
  CHECK_THROWS_WITH_AS(doe::targetCurve(m, kNaN, box), "target curve: the target must be finite",
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(doe::targetCurve(m, kInf, box), "target curve: the target must be finite",
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(doe::targetCurve(m, 19.54, {{-kInf, kInf}, {0.0, 0.08}}), "bounds of A must be finite",
                       std::invalid_argument);
  doe::ResponseGoal hit{doe::Goal::target, 15, 25, kNaN};
  CHECK_THROWS_WITH_AS(doe::maximizeDesirability({m}, {hit}, box),
                       "desirability: the limits and the target must be finite", std::invalid_argument);
  hit.target = 19.54;
  hit.high = kInf;
  CHECK_THROWS_AS(doe::maximizeDesirability({m}, {hit}, box), std::invalid_argument);
  hit.high = 25;
  CHECK_THROWS_WITH_AS(doe::maximizeDesirability({m}, {hit}, {{0.27, 0.402}, {kNaN, 0.08}}),
                       "bounds of B must be finite", std::invalid_argument);
  CHECK(doe::maximizeDesirability({m}, {hit}, box).front().overall == doctest::Approx(1));
}

TEST_CASE("target curve: the predictions it searched bound the targets it can reach") {
  const auto m = sh361Model();
  const std::vector<doe::Range> box{{0.27, 0.402}, {0.0, 0.08}};
  const auto reach = doe::targetCurve(m, 19.54, box);
  REQUIRE(reach.lowest < 19.54);
  REQUIRE(reach.highest > 19.54);
  // Every grid value lies in [lowest, highest]: just outside it there is no curve, just inside one.
  CHECK(doe::targetCurve(m, reach.highest + 1e-9, box).branches.empty());
  CHECK(doe::targetCurve(m, reach.lowest - 1e-9, box).branches.empty());
  CHECK_FALSE(doe::targetCurve(m, reach.highest - 1e-3, box).branches.empty());
  CHECK_FALSE(doe::targetCurve(m, reach.lowest + 1e-3, box).branches.empty());
  // The box's corners are grid points.
  CHECK(reach.highest >= m.predict({0.402, 0.08}));
  CHECK(reach.lowest <= m.predict({0.27, 0.0}));
}
