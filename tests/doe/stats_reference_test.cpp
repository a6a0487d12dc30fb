// Data-driven checks of libdoe's statistics against tests/data/reference/reference_cases.json
// (R 4.2.2, nortest 1.0-4 and NIST StRD answers). Every case of the kinds below is run, each to
// the tolerance the case states.
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "repose/doe/stats.h"

using namespace repose;
using nlohmann::json;

namespace {

const json& referenceCases() {
  static const json cases = [] {
    std::ifstream in(std::string(REPOSE_TEST_DATA_DIR) + "/reference/reference_cases.json");
    REQUIRE(in.good());
    return json::parse(in)["cases"];
  }();
  return cases;
}

std::vector<const json*> casesOfKind(const std::string& kind) {
  std::vector<const json*> out;
  for (const auto& c : referenceCases())
    if (c["kind"] == kind) out.push_back(&c);
  REQUIRE_MESSAGE(!out.empty(), "no reference case of kind " << kind);
  return out;
}

std::vector<double> numbers(const json& j) {
  return j.get<std::vector<double>>();
}

// |actual − expected| <= rel · |expected| (or <= rel when expected is 0).
void checkRel(double actual, double expected, double rel, const std::string& what) {
  INFO(what << ": actual " << actual << ", expected " << expected);
  CHECK(std::fabs(actual - expected) <= rel * std::max(std::fabs(expected), expected == 0 ? 1.0 : 0.0));
}

void checkAbs(double actual, double expected, double tol, const std::string& what) {
  INFO(what << ": actual " << actual << ", expected " << expected);
  CHECK(std::fabs(actual - expected) <= tol);
}

}  // namespace

TEST_CASE("stats reference: Shapiro-Wilk W and p match R shapiro.test") {
  for (const json* c : casesOfKind("shapiro_wilk")) {
    const std::string id = (*c)["id"];
    const auto r = doe::shapiroWilk(numbers((*c)["inputs"]["x"]));
    checkAbs(r.W, (*c)["expected"]["W"], (*c)["tolerance"]["W_abs"], id + " W");
    checkAbs(r.p, (*c)["expected"]["p"], (*c)["tolerance"]["p_abs"], id + " p");
  }
}

TEST_CASE("stats reference: Lilliefors D and p match nortest::lillie.test") {
  for (const json* c : casesOfKind("lilliefors")) {
    const std::string id = (*c)["id"];
    const auto r = doe::lilliefors(numbers((*c)["inputs"]["x"]));
    checkAbs(r.D, (*c)["expected"]["D"], (*c)["tolerance"]["D_abs"], id + " D");
    checkAbs(r.p, (*c)["expected"]["p"], (*c)["tolerance"]["p_abs"], id + " p");
  }
}

TEST_CASE("stats reference: one-sample Kolmogorov-Smirnov D and exact/asymptotic p match R ks.test") {
  for (const json* c : casesOfKind("ks_one_sample")) {
    const std::string id = (*c)["id"];
    const auto& in = (*c)["inputs"];
    REQUIRE(in["dist"] == "normal");
    const auto x = numbers(in["x"]);
    const auto exact = doe::ksOneSampleNormal(x, in["mean"], in["sd"], {.method = doe::KsMethod::Exact});
    const auto asym = doe::ksOneSampleNormal(x, in["mean"], in["sd"], {.method = doe::KsMethod::Asymptotic});
    const double tolD = (*c)["tolerance"]["D_abs"], tolP = (*c)["tolerance"]["p_abs"];
    checkAbs(exact.D, (*c)["expected"]["D"], tolD, id + " D");
    checkAbs(exact.p, (*c)["expected"]["p_exact"], tolP, id + " p exact");
    checkAbs(asym.p, (*c)["expected"]["p_asymptotic"], tolP, id + " p asymptotic");
    CHECK(exact.exact);
    CHECK_FALSE(asym.exact);
  }
}

TEST_CASE("stats reference: Welch and Student t-tests match R t.test") {
  for (const char* kind : {"welch_t", "student_t"}) {
    for (const json* c : casesOfKind(kind)) {
      const std::string id = (*c)["id"];
      const auto x = numbers((*c)["inputs"]["x"]), y = numbers((*c)["inputs"]["y"]);
      const auto r = std::string(kind) == "welch_t" ? doe::welchTTest(x, y) : doe::pooledTTest(x, y);
      const auto& e = (*c)["expected"];
      const double rel = (*c)["tolerance"]["rel"];
      checkRel(r.t, e["t"], rel, id + " t");
      checkRel(r.df, e["df"], rel, id + " df");
      checkRel(r.pTwoSided, e["p_two_sided"], rel, id + " p");
      checkRel(r.confidenceInterval[0], e["conf_int_95"][0], rel, id + " CI low");
      checkRel(r.confidenceInterval[1], e["conf_int_95"][1], rel, id + " CI high");
    }
  }
}

TEST_CASE("stats reference: F-test of variances matches R var.test") {
  for (const json* c : casesOfKind("f_test_variances")) {
    const std::string id = (*c)["id"];
    const auto r = doe::varianceFTest(numbers((*c)["inputs"]["x"]), numbers((*c)["inputs"]["y"]));
    const auto& e = (*c)["expected"];
    const double rel = (*c)["tolerance"]["rel"];
    checkRel(r.F, e["F"], rel, id + " F");
    checkRel(r.df1, e["df1"], rel, id + " df1");
    checkRel(r.df2, e["df2"], rel, id + " df2");
    checkRel(r.pTwoSided, e["p_two_sided"], rel, id + " p two-sided");
    checkRel(r.pLower, e["p_lower"], rel, id + " p lower");
    checkRel(r.pUpper, e["p_upper"], rel, id + " p upper");
    checkRel(r.confidenceInterval[0], e["conf_int"][0], rel, id + " CI low");
    checkRel(r.confidenceInterval[1], e["conf_int"][1], rel, id + " CI high");
  }
}

TEST_CASE("stats reference: box-plot fences and outliers match R fivenum, boxplot.stats and quantile") {
  for (const json* c : casesOfKind("boxplot_outliers")) {
    const std::string id = (*c)["id"];
    const auto x = numbers((*c)["inputs"]["x"]);
    const double coef = (*c)["inputs"]["coef"], tol = (*c)["tolerance"]["abs"];
    const auto& e = (*c)["expected"];
    const auto five = doe::fiveNumber(x);
    const std::vector<double> got{five.min, five.lowerHinge, five.median, five.upperHinge, five.max};
    for (std::size_t i = 0; i < 5; ++i) checkAbs(got[i], e["fivenum"][i], tol, id + " fivenum");

    const auto hinges = doe::tukeyFences(x, {.tukeyHinges = true, .innerCoefficient = coef});
    // boxplot.stats: whiskers, hinges and median; out = values beyond the fences.
    checkAbs(hinges.lowerWhisker, e["boxplot_stats"][0], tol, id + " lower whisker");
    checkAbs(hinges.q1, e["boxplot_stats"][1], tol, id + " lower hinge");
    checkAbs(hinges.q3, e["boxplot_stats"][3], tol, id + " upper hinge");
    checkAbs(hinges.upperWhisker, e["boxplot_stats"][4], tol, id + " upper whisker");
    REQUIRE(hinges.outliers.size() == 1);
    CHECK(x[hinges.outliers[0]] == e["boxplot_outliers"].get<double>());

    for (const auto& [type, key] :
         {std::pair{doe::QuantileType::R7, std::string("7")}, std::pair{doe::QuantileType::R6, std::string("6")}}) {
      const auto f = doe::tukeyFences(x, {.quantileType = type, .innerCoefficient = coef});
      checkAbs(f.q1, e["q_type" + key][0], tol, id + " q1 type " + key);
      checkAbs(f.q3, e["q_type" + key][1], tol, id + " q3 type " + key);
      checkAbs(f.lowerInner, e["fences_type" + key][0], tol, id + " lower fence type " + key);
      checkAbs(f.upperInner, e["fences_type" + key][1], tol, id + " upper fence type " + key);
      REQUIRE(f.outliers.size() == 1);
      CHECK(x[f.outliers[0]] == e["outliers_type" + key].get<double>());
    }
  }
}

TEST_CASE("stats reference: Mahalanobis distances and cut-offs match R mahalanobis") {
  for (const json* c : casesOfKind("mahalanobis")) {
    const std::string id = (*c)["id"];
    const auto rows = (*c)["inputs"]["X"].get<std::vector<std::vector<double>>>();
    Eigen::MatrixXd X(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(rows[0].size()));
    for (std::size_t i = 0; i < rows.size(); ++i)
      for (std::size_t j = 0; j < rows[i].size(); ++j)
        X(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = rows[i][j];
    const auto& e = (*c)["expected"];
    const double rel = (*c)["tolerance"]["rel"];
    const auto chi = doe::mahalanobisOutliers(X);
    for (Eigen::Index j = 0; j < X.cols(); ++j) {
      checkRel(chi.center(j), e["center"][static_cast<std::size_t>(j)], rel, id + " centre");
      for (Eigen::Index k = 0; k < X.cols(); ++k)
        checkRel(chi.covariance(j, k), e["cov"][static_cast<std::size_t>(j)][static_cast<std::size_t>(k)], rel,
                 id + " cov");
    }
    for (Eigen::Index i = 0; i < X.rows(); ++i)
      checkRel(chi.distanceSquared(i), e["D2"][static_cast<std::size_t>(i)], rel, id + " D2");
    checkRel(chi.cutoff, e["chisq_0.975_cutoff"], rel, id + " chi-square cut-off");
    CHECK(chi.flagged.size() == e["flagged_chisq_0.975"].size());
    const auto beta = doe::mahalanobisOutliers(X, {.cutoff = doe::MahalanobisCutoff::Beta});
    checkRel(beta.cutoff, e["beta_0.975_cutoff"], rel, id + " beta cut-off");
    // Row 21 (D² 10.60) lies beyond the beta cut-off 9.19 though within the chi-square one.
    REQUIRE(beta.flagged.size() == 1);
    CHECK(beta.flagged[0] == 20);
  }
}

TEST_CASE("stats reference: t, F, normal and chi-square distribution functions match R") {
  // The cases' "sf_at_40.78" were computed (R: pf(40.78261986222837, ...)) at the unrounded F of
  // Table 12's SH361 term A, which the case paper_rsm_SH361 holds; at 40.78 itself R gives
  // 0.00777554 for F(1, 3), not 0.00777483. The check uses the unrounded F (docs/STATS.md).
  double fTable12A = 0;
  for (const json* c : casesOfKind("rsm_quadratic_anova"))
    if ((*c)["id"] == "paper_rsm_SH361") fTable12A = (*c)["expected"]["anova_coded"]["A"]["F"];
  REQUIRE(std::fabs(fTable12A - 40.78) < 0.005);
  for (const json* c : casesOfKind("distributions")) {
    const auto& e = (*c)["expected"];
    const double rel = (*c)["tolerance"]["rel"];
    for (const auto& [key, v] : e.items()) {
      if (key.rfind("t_df", 0) == 0) {
        const double df = v["df"];
        checkRel(doe::studentTQuantile(0.975, df), v["q975"], rel, key + " q975");
        checkRel(doe::studentTQuantile(0.95, df), v["q95"], rel, key + " q95");
        checkRel(doe::studentTCdf(2, df), v["p_at_2"], rel, key + " P(T<=2)");
        checkRel(doe::studentTCdf(0.36298, df), v["p_at_0.36298"], rel, key + " P(T<=0.36298)");
      } else if (key.rfind("F_", 0) == 0) {
        const double d1 = v["df1"], d2 = v["df2"];
        checkRel(doe::fisherFQuantile(0.95, d1, d2), v["q95"], rel, key + " q95");
        checkRel(doe::fisherFQuantile(0.05, d1, d2), v["q05"], rel, key + " q05");
        checkRel(doe::fisherFSurvival(2, d1, d2), v["sf_at_2"], rel, key + " P(F>2)");
        checkRel(doe::fisherFSurvival(fTable12A, d1, d2), v["sf_at_40.78"], rel, key + " P(F>40.7826)");
      }
    }
    checkRel(doe::normalQuantile(0.975), e["normal"]["q975"], rel, "normal q975");
    checkRel(doe::normalCdf(-1.5), e["normal"]["p_at_m1.5"], rel, "normal P(Z<=-1.5)");
    checkRel(doe::normalQuantile(1e-10), e["normal"]["q_1e_10"], rel, "normal q(1e-10)");
    checkRel(doe::chiSquareQuantile(0.975, 4), e["chisq"]["q975_df4"], rel, "chi-square q975 df 4");
    checkRel(doe::chiSquareQuantile(0.95, 2), e["chisq"]["q95_df2"], rel, "chi-square q95 df 2");
    checkRel(doe::chiSquareSurvival(10, 3), e["chisq"]["sf_at_10_df3"], rel, "chi-square P(X>10) df 3");
  }
}

TEST_CASE("stats reference: one-way ANOVA matches NIST StRD certified values") {
  for (const json* c : casesOfKind("oneway_anova")) {
    const std::string id = (*c)["id"];
    const auto y = numbers((*c)["inputs"]["y"]);
    std::vector<std::string> group;
    for (const auto& g : (*c)["inputs"]["group"]) group.push_back(g.dump());
    const auto r = doe::oneWayAnova(y, group);
    const auto& e = (*c)["expected"];
    const double rel = (*c)["tolerance"]["rel"];
    checkRel(r.between.df, e["between_df"], rel, id + " between df");
    checkRel(r.within.df, e["within_df"], rel, id + " within df");
    checkRel(r.between.sumOfSquares, e["between_SS"], rel, id + " between SS");
    checkRel(r.within.sumOfSquares, e["within_SS"], rel, id + " within SS");
    checkRel(r.between.meanSquare, e["between_MS"], rel, id + " between MS");
    checkRel(r.within.meanSquare, e["within_MS"], rel, id + " within MS");
    checkRel(r.F, e["F"], rel, id + " F");
    checkRel(r.rSquared, e["r_squared"], rel, id + " R²");
    checkRel(r.residualSd, e["resid_sd"], rel, id + " residual SD");
  }
}
