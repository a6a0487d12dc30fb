// Canonical analysis, steepest ascent, the target curve of Eq. 19 and desirability.
#include <cmath>
#include <limits>

#include <doctest/doctest.h>

#include "doe_test_data.h"
#include "repose/doe/analysis.h"
#include "repose/doe/optimize.h"
#include "repose/doe/surface.h"

using namespace repose;

namespace {

doe::ResponseModel table11Model(const std::string& variety) {
  const auto t = doe_test::readPaperTable("response_surface_table11.csv");
  const auto A = t.numbers(variety + "_A"), B = t.numbers(variety + "_B"), y = t.numbers(variety + "_deg");
  doe::Matrix x;
  for (std::size_t i = 0; i < A.size(); ++i) x.push_back({A[i], B[i]});
  const auto a = doe::analyze(x, y, doe::factorsFromRuns({"A", "B"}, x), doe::ModelTerms::quadratic({"A", "B"}));
  return doe::responseModel(a, variety + "_deg", y);
}

}  // namespace

TEST_CASE("canonical analysis of the SH361 surface matches the recomputed stationary point") {
  const auto& ref = doe_test::referenceCase("paper_rsm_SH361")["expected"];
  const auto m = table11Model("SH361");
  const auto c = doe::canonicalAnalysis(doe::quadraticForm(m.terms, m.coded));
  CHECK(c.stationaryPoint(0) == doctest::Approx(ref["stationary_point_coded"][0].get<double>()).epsilon(1e-9));
  CHECK(c.stationaryPoint(1) == doctest::Approx(ref["stationary_point_coded"][1].get<double>()).epsilon(1e-9));
  CHECK(c.stationaryValue == doctest::Approx(ref["stationary_value"].get<double>()).epsilon(1e-9));
  CHECK(c.eigenvalues(0) == doctest::Approx(ref["canonical_eigenvalues"][0].get<double>()).epsilon(1e-9));
  CHECK(c.eigenvalues(1) == doctest::Approx(ref["canonical_eigenvalues"][1].get<double>()).epsilon(1e-9));
  CHECK(c.kind == "saddle point");
  CHECK_THROWS_AS(doe::canonicalAnalysis(doe::quadraticForm(doe::ModelTerms::linear({"A"}), Eigen::Vector2d(1, 2))),
                  std::invalid_argument);
}

TEST_CASE("steepest ascent follows the first-order coefficients from the centre") {
  // Table 9 SH361 coded coefficients: A 6.634, B 3.5525, C −0.2008, D −1.1558.
  const auto terms = doe::ModelTerms::linear({"A", "B", "C", "D"});
  Eigen::VectorXd b(5);
  b << 25.18, 6.634, 3.5525, -0.2008, -1.1558;
  const auto path = doe::steepestAscent(doe::quadraticForm(terms, b), 0.5, 4);
  REQUIRE(path.size() == 4);
  CHECK(path[0] == std::vector<double>{0, 0, 0, 0});
  const double norm = std::sqrt(6.634 * 6.634 + 3.5525 * 3.5525 + 0.2008 * 0.2008 + 1.1558 * 1.1558);
  CHECK(path[2][0] == doctest::Approx(1.0 * 6.634 / norm));
  CHECK(path[2][3] == doctest::Approx(-1.0 * 1.1558 / norm));
  const auto down = doe::steepestAscent(doe::quadraticForm(terms, b), 0.5, 2, true);
  CHECK(down[1][1] == doctest::Approx(-0.5 * 3.5525 / norm));
}

TEST_CASE("Eq. 19: the Y = 19.54 target curve within the bounds passes by A = 0.34, B = 0.02") {
  const auto m = table11Model("SH361");
  const std::vector<doe::Range> bounds{{0.27, 0.402}, {0.0, 0.08}};
  const auto curve = doe::targetCurve(m, 19.54, bounds);
  REQUIRE(curve.branches.size() == 1);
  const auto& pts = curve.branches.front();
  REQUIRE(pts.size() > 100);
  for (const auto& p : pts) {
    CHECK(m.predict(p) == doctest::Approx(19.54).epsilon(1e-11));
    CHECK(p[0] >= 0.27);
    CHECK(p[0] <= 0.402);
    CHECK(p[1] >= 0.0);
    CHECK(p[1] <= 0.08);
  }
  // The point on the curve at B = 0.04 is the recomputed root of Eq. 17 in A.
  const double ref = doe_test::referenceCase("paper_target_solve_SH361")["expected"]["A"];
  bool seen = false;
  for (const auto& p : pts)
    if (std::abs(p[1] - 0.04) < 1e-12) {
      CHECK(p[0] == doctest::Approx(ref).epsilon(1e-9));
      seen = true;
    }
  CHECK(seen);
  // The paper's pick (A 0.34, B 0.02) lies next to the curve: at B = 0.02 the curve has A ≈ 0.3394.
  double nearest = std::numeric_limits<double>::infinity();
  for (const auto& p : pts) nearest = std::min(nearest, std::hypot((p[0] - 0.34) / 0.132, (p[1] - 0.02) / 0.08));
  CHECK(nearest < 0.01);
  CHECK(std::abs(m.predict({0.34, 0.02}) - 19.54) < 0.05);
}

TEST_CASE("target curve: none inside the bounds when the target is out of reach, bad bounds are errors") {
  const auto m = table11Model("SH361");
  CHECK(doe::targetCurve(m, 100, {{0.27, 0.402}, {0.0, 0.08}}).pointCount() == 0);
  CHECK_THROWS_WITH_AS(doe::targetCurve(m, 19.54, {{0.3, 0.2}, {0.0, 0.08}}), "bounds of A: low must be below high",
                       std::invalid_argument);
}

TEST_CASE("Derringer-Suich individual desirabilities") {
  const doe::ResponseGoal max{doe::Goal::maximize, 10, 20};
  CHECK(doe::desirability(max, 5) == 0);
  CHECK(doe::desirability(max, 15) == doctest::Approx(0.5));
  CHECK(doe::desirability(max, 25) == 1);
  doe::ResponseGoal tgt{doe::Goal::target, 10, 20, 12};
  tgt.weightHigh = 2;
  CHECK(doe::desirability(tgt, 11) == doctest::Approx(0.5));
  CHECK(doe::desirability(tgt, 12) == doctest::Approx(1));
  CHECK(doe::desirability(tgt, 16) == doctest::Approx(0.25));
  CHECK(doe::desirability(tgt, 21) == 0);
  const doe::ResponseGoal min{doe::Goal::minimize, 10, 20, 0, 0.5};
  CHECK(doe::desirability(min, 15) == doctest::Approx(std::sqrt(0.5)));
}

TEST_CASE("desirability: the SH361 target is met, and two responses trade off at a local optimum") {
  const auto m = table11Model("SH361");
  const std::vector<doe::Range> bounds{{0.27, 0.402}, {0.0, 0.08}};
  const doe::ResponseGoal hit{doe::Goal::target, m.observedMin, m.observedMax, 19.54};
  const auto sols = doe::maximizeDesirability({m}, {hit}, bounds);
  REQUIRE(!sols.empty());
  CHECK(sols.front().overall == doctest::Approx(1).epsilon(1e-6));
  CHECK(sols.front().responses.front() == doctest::Approx(19.54).epsilon(1e-6));

  // Second response: prefer small B (cheap rolling friction), y2 = B itself.
  doe::ResponseModel cheap{"B", m.factors, doe::ModelTerms::linear({"A", "B"}), Eigen::Vector3d(0.04, 0, 0.04),
                           0,   0.08};
  const doe::ResponseGoal small{doe::Goal::minimize, 0, 0.08};
  const auto both = doe::maximizeDesirability({m, cheap}, {hit, small}, bounds);
  REQUIRE(!both.empty());
  const auto& best = both.front();
  CHECK(best.overall > 0.9);
  auto overall = [&](double a, double b) {
    return std::sqrt(doe::desirability(hit, m.predict({a, b})) * doe::desirability(small, cheap.predict({a, b})));
  };
  for (double da : {-1e-3, 1e-3})
    for (double db : {-1e-3, 1e-3}) {
      const double a = std::clamp(best.settings[0] + da, 0.27, 0.402), b = std::clamp(best.settings[1] + db, 0.0, 0.08);
      CHECK(overall(a, b) <= best.overall + 1e-9);
    }
}

TEST_CASE("Eq. 20: the SH363 Y = 22.44 target curve passes by the paper's A = 0.41, B = 0.03") {
  const auto m = table11Model("SH363");
  const auto curve = doe::targetCurve(m, 22.44, {{0.37, 0.454}, {0.0, 0.08}});
  REQUIRE(curve.branches.size() == 1);
  double nearest = std::numeric_limits<double>::infinity();
  for (const auto& p : curve.branches.front()) {
    CHECK(m.predict(p) == doctest::Approx(22.44).epsilon(1e-11));
    nearest = std::min(nearest, std::hypot((p[0] - 0.41) / 0.084, (p[1] - 0.03) / 0.08));
  }
  CHECK(nearest < 0.05);
}
