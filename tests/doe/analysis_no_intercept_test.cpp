// A model without an intercept passes through the origin of the actual units, as R's y ~ x - 1
// and NIST StRD define it: NoInt1 and NoInt2 through doe::analyze, which codes the runs.
#include <algorithm>
#include <cmath>
#include <string>

#include <doctest/doctest.h>

#include "doe_test_data.h"
#include "repose/doe/analysis.h"

using namespace repose;

namespace {

// Log relative error −log10(|x − c|/|c|), capped at 15 (McCullough 1998).
double lre(double x, double certified) {
  if (x == certified) return 15;
  return std::min(15.0, -std::log10(std::abs(x - certified) / std::abs(certified)));
}

struct NoInterceptCase {
  doe::Matrix x;
  std::vector<double> y;
  const nlohmann::json& certified;
};

NoInterceptCase nistCase(const std::string& id) {
  const auto& c = doe_test::referenceCase(id);
  return {c["inputs"]["x"].get<doe::Matrix>(), c["inputs"]["y"].get<std::vector<double>>(), c["expected"]};
}

doe::Analysis analyzeWithoutIntercept(const NoInterceptCase& c, doe::Origin origin) {
  doe::AnalysisOptions options;
  options.origin = origin;
  return doe::analyze(c.x, c.y, doe::factorsFromRuns({"x"}, c.x), doe::ModelTerms::linear({"x"}, false), options);
}

}  // namespace

TEST_CASE("analyze without an intercept fits NIST StRD NoInt1 and NoInt2 to their certified digits") {
  // The certified values of NIST's NoInt1.dat and NoInt2.dat (tests/data/reference).
  for (const char* id : {"nist_lls_noint1", "nist_lls_noint2"}) {
    const auto c = nistCase(id);
    const auto a = analyzeWithoutIntercept(c, doe::Origin::actual);
    INFO(std::string(id));
    CHECK(a.fittedInActualUnits);
    REQUIRE(a.coefficientsActual.size() == 1);  // y = b x: no intercept comes back in actual units
    CHECK(a.coefficientsActual[0].term == "x");
    const auto& ex = c.certified;
    const auto& anova = ex["anova"];
    const auto& model = a.anova.front();
    const auto& residual =
        *std::find_if(a.anova.begin(), a.anova.end(), [](const auto& r) { return r.source == "Residual"; });
    CHECK(model.source == "Model");
    CHECK(model.df == anova["reg_df"].get<std::size_t>());
    CHECK(residual.df == anova["res_df"].get<std::size_t>());
    const double digits[] = {
        lre(a.coefficientsActual[0].estimate, ex["coef"][0]),
        lre(a.coefficientsActual[0].stdError, ex["se"][0]),
        lre(a.statistics.residualSd, ex["resid_sd"]),
        lre(a.statistics.r2, ex["r_squared"]),  // uncentred, Σŷ²/Σy², for a model without an intercept
        lre(model.ss, anova["reg_SS"]),
        lre(model.F, anova["F"]),
        lre(residual.ss, anova["res_SS"]),
    };
    const double fewest = *std::min_element(std::begin(digits), std::end(digits));
    MESSAGE(std::string(id) << ": at least " << fewest << " digits of the certified values");
    CHECK(fewest >= 14);
    // The same line in coded units has an intercept: its value at the design centre.
    REQUIRE(a.terms.hasIntercept());
    CHECK(std::abs(a.predict({0})) < 1e-9);
    CHECK(a.coded(0) == doctest::Approx(ex["coef"][0].get<double>() * a.factors[0].centre()).epsilon(1e-13));
  }
}

TEST_CASE("analyze with Origin::coded fits through the design centre, and the actual equation has an intercept") {
  // NoInt1: y = 135 + 5 x_coded exactly (x = 60..70 coded by its range), so the fit through the
  // coded origin has the slope 5 and drops the mean: in actual units y = x − 65.
  const auto c = nistCase("nist_lls_noint1");
  const auto a = analyzeWithoutIntercept(c, doe::Origin::coded);
  CHECK_FALSE(a.fittedInActualUnits);
  REQUIRE(a.coefficients.size() == 1);
  CHECK(a.coefficients[0].estimate == doctest::Approx(5).epsilon(1e-14));
  REQUIRE(a.coefficientsActual.size() == 2);
  CHECK(a.coefficientsActual[0].term == "Intercept");
  CHECK(a.coefficientsActual[0].estimate == doctest::Approx(-65).epsilon(1e-13));
  CHECK(a.coefficientsActual[1].estimate == doctest::Approx(1).epsilon(1e-13));
}

TEST_CASE("actualToCoded inverts codedToActual") {
  const std::vector<doe::Factor> factors{{"A", 0.27, 0.6}, {"B", 0, 0.08}};
  const auto coded = doe::ModelTerms::quadratic({"A", "B"});
  doe::ModelTerms actual, back;
  const Eigen::MatrixXd toActual = doe::codedToActual(coded, factors, actual);
  const Eigen::MatrixXd toCoded = doe::actualToCoded(actual, factors, back);
  CHECK(back.terms == coded.terms);
  CHECK((toCoded * toActual - Eigen::MatrixXd::Identity(6, 6)).cwiseAbs().maxCoeff() < 1e-12);
  // Without an intercept in actual units, the coded polynomial gains one, first.
  doe::ModelTerms gained;
  const Eigen::MatrixXd T = doe::actualToCoded(doe::ModelTerms::linear({"A", "B"}, false), factors, gained);
  REQUIRE(gained.terms.size() == 3);
  CHECK(gained.terms[0].isIntercept());
  CHECK(T(0, 0) == doctest::Approx(factors[0].centre()));
  CHECK(T(0, 1) == doctest::Approx(factors[1].centre()));
}
