// The paper's regression tables recomputed from its data: Table 9 from Table 8, Eq. 17/18 and
// Table 12 from Table 11 (Wang et al. 2022, §4.3), each to the digits printed.
#include <cmath>
#include <string>

#include <doctest/doctest.h>

#include "doe_test_data.h"
#include "repose/doe/analysis.h"

using namespace repose;

namespace {

// A printed number holds to half a unit of its last printed digit.
void checkPrinted(double computed, const std::string& printed, const std::string& what) {
  INFO(what << ": computed " << computed << ", printed " << printed);
  if (printed.rfind('<', 0) == 0) {
    CHECK(computed < std::stod(printed.substr(1)));
    return;
  }
  const auto dot = printed.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(printed.size() - dot - 1);
  CHECK(std::abs(computed - std::stod(printed)) <= 0.5 * std::pow(10.0, -decimals) * (1 + 1e-9));
}

const doe::AnovaRow& row(const doe::Analysis& a, const std::string& source) {
  for (const auto& r : a.anova)
    if (r.source == source) return r;
  throw std::runtime_error("no ANOVA row " + source);
}

const doe::EffectRow& effect(const doe::Analysis& a, const std::string& term) {
  for (const auto& e : a.effects)
    if (e.term == term) return e;
  throw std::runtime_error("no effect " + term);
}

doe::Analysis table11Analysis(const std::string& variety) {
  const auto t = doe_test::readPaperTable("response_surface_table11.csv");
  const auto A = t.numbers(variety + "_A"), B = t.numbers(variety + "_B"), y = t.numbers(variety + "_deg");
  doe::Matrix x;
  for (std::size_t i = 0; i < A.size(); ++i) x.push_back({A[i], B[i]});
  const auto factors = doe::factorsFromRuns({"A", "B"}, x);
  return doe::analyze(x, y, factors, doe::ModelTerms::quadratic({"A", "B"}));
}

doe::Analysis table8Analysis(const std::string& variety, bool withCentre) {
  const auto t = doe_test::readPaperTable("plackett_burman_table8.csv");
  const auto y = t.numbers(variety + "_deg");
  doe::Matrix x;
  std::vector<double> response;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    std::vector<double> run;
    for (const char* f : {"A", "B", "C", "D"}) run.push_back(std::stod(t.rows[i][t.column(f)]));
    const bool centre = run == std::vector<double>{0, 0, 0, 0};
    if (centre && !withCentre) continue;
    x.push_back(run);
    response.push_back(y[i]);
  }
  std::vector<doe::Factor> coded;
  for (const char* f : {"A", "B", "C", "D"}) coded.push_back({f, -1, 1});
  return doe::analyze(x, response, coded, doe::ModelTerms::linear({"A", "B", "C", "D"}));
}

}  // namespace

TEST_CASE("Table 11 refit gives Eq. 17 and 18 in actual units to every printed digit") {
  const auto eq = doe_test::readPaperTable("regression_equations_eq17_18.csv");
  for (const auto& printed : eq.rows) {
    const std::string& variety = printed[0];
    const auto a = table11Analysis(variety);
    REQUIRE(a.actualTerms.names() == std::vector<std::string>{"Intercept", "A", "B", "AB", "A^2", "B^2"});
    const char* columns[] = {"intercept", "A", "B", "AB", "A2", "B2"};
    for (int j = 0; j < 6; ++j)
      checkPrinted(a.actual(j), printed[eq.column(columns[j])], variety + " Eq. coefficient " + columns[j]);
  }
}

TEST_CASE("Table 11 refit gives Table 12's ANOVA to every printed digit") {
  const auto t12 = doe_test::readPaperTable("response_surface_anova_table12.csv");
  for (const auto& printed : t12.rows) {
    const auto a = table11Analysis(printed[0]);
    std::string source = printed[1];
    if (source == "A2") source = "A^2";
    if (source == "B2") source = "B^2";
    if (source == "Total") source = "Cor Total";
    const auto& r = row(a, source);
    const std::string what = printed[0] + " " + source;
    checkPrinted(r.ss, printed[2], what + " SS");
    CHECK(r.df == std::stoul(printed[3]));
    if (!printed[4].empty()) checkPrinted(r.ms, printed[4], what + " MS");
    if (!printed[5].empty()) checkPrinted(r.F, printed[5], what + " F");
    if (printed.size() > 6 && !printed[6].empty()) checkPrinted(r.p, printed[6], what + " P");
  }
}

TEST_CASE("Table 11 refit gives Table 12's R2, adjusted R2, CV and adequate precision") {
  const auto stats = doe_test::readPaperTable("response_surface_fit_stats_table12.csv");
  for (const auto& printed : stats.rows) {
    const auto s = table11Analysis(printed[0]).statistics;
    checkPrinted(s.r2, printed[stats.column("R2")], printed[0] + " R2");
    checkPrinted(s.r2Adj, printed[stats.column("R2_adj")], printed[0] + " adj R2");
    checkPrinted(s.cvPct, printed[stats.column("CV_pct")], printed[0] + " CV %");
    checkPrinted(s.adeqPrecision, printed[stats.column("adeq_precision")], printed[0] + " adequate precision");
    CHECK(s.n == 9);
    CHECK(s.p == 6);
  }
}

TEST_CASE("Table 11 refit matches the recomputed reference to 1e-9 (coded coefficients, PRESS, leverage)") {
  for (const std::string variety : {"SH361", "SH363"}) {
    const auto& ref = doe_test::referenceCase("paper_rsm_" + variety)["expected"];
    const auto a = table11Analysis(variety);
    const char* keys[] = {"Intercept", "A", "B", "AB", "A2", "B2"};
    for (int j = 0; j < 6; ++j) {
      CHECK(a.coded(j) == doctest::Approx(ref["coef_coded_units"][keys[j]].get<double>()).epsilon(1e-9));
      CHECK(a.actual(j) == doctest::Approx(ref["coef_actual_units"][keys[j]].get<double>()).epsilon(1e-7));
    }
    for (const char* term : {"A", "B", "AB"}) {
      CHECK(row(a, term).ss == doctest::Approx(ref["anova_coded"][term]["SS"].get<double>()).epsilon(1e-9));
      CHECK(row(a, term).p == doctest::Approx(ref["anova_coded"][term]["P"].get<double>()).epsilon(1e-9));
    }
    CHECK(row(a, "A^2").F == doctest::Approx(ref["anova_coded"]["A2"]["F"].get<double>()).epsilon(1e-9));
    CHECK(row(a, "Model").p == doctest::Approx(ref["model_P"].get<double>()).epsilon(1e-9));
    CHECK(a.statistics.press == doctest::Approx(ref["PRESS"].get<double>()).epsilon(1e-9));
    CHECK(a.statistics.r2Pred == doctest::Approx(ref["pred_R2"].get<double>()).epsilon(1e-9));
    CHECK(a.statistics.adeqPrecision == doctest::Approx(ref["adeq_precision"].get<double>()).epsilon(1e-9));
    CHECK(a.statistics.residualSd == doctest::Approx(ref["std_dev"].get<double>()).epsilon(1e-9));
    for (int i = 0; i < 9; ++i) CHECK(a.fitted[i] == doctest::Approx(ref["fitted"][i].get<double>()).epsilon(1e-9));
    // A 3 × 3 grid: no replicated run, so no lack-of-fit test.
    for (const auto& r : a.anova) CHECK(r.source != "Lack of Fit");
  }
}

TEST_CASE("Table 8 main-effects fit gives Table 9's effects, F and P to every printed digit") {
  const auto t9 = doe_test::readPaperTable("plackett_burman_anova_table9.csv");
  for (bool withCentre : {false, true}) {
    for (const auto& printed : t9.rows) {
      const auto a = table8Analysis(printed[0], withCentre);
      CHECK(a.curvatureTested == withCentre);
      const std::string what = printed[0] + " " + printed[1] + (withCentre ? " (13 runs, curvature)" : " (12 runs)");
      const auto& r = row(a, printed[1]);
      checkPrinted(r.F, printed[t9.column("F")], what + " F");
      checkPrinted(r.p, printed[t9.column("P")], what + " P");
      if (printed[1] != "Model")
        checkPrinted(effect(a, printed[1]).effect, printed[t9.column("standardized_effect")], what + " effect");
    }
  }
}

TEST_CASE("Table 8 fit matches the recomputed reference: SS, contribution over the 12 runs, curvature") {
  for (const std::string variety : {"SH361", "SH363"}) {
    const auto& ref = doe_test::referenceCase("paper_pb_" + variety)["expected"];
    const auto twelve = table8Analysis(variety, false);
    const auto thirteen = table8Analysis(variety, true);
    for (const char* f : {"A", "B", "C", "D"}) {
      CHECK(effect(twelve, f).effect == doctest::Approx(ref["effects"][f].get<double>()).epsilon(1e-9));
      CHECK(effect(twelve, f).ss == doctest::Approx(ref["SS"][f].get<double>()).epsilon(1e-9));
      CHECK(effect(twelve, f).contributionPct ==
            doctest::Approx(ref["pct_contribution_SS_over_SStotal12"][f].get<double>()).epsilon(1e-9));
      CHECK(row(thirteen, f).p == doctest::Approx(ref["P"][f].get<double>()).epsilon(1e-9));
    }
    CHECK(row(thirteen, "Model").F == doctest::Approx(ref["model_F"].get<double>()).epsilon(1e-9));
    CHECK(row(thirteen, "Curvature").ss == doctest::Approx(ref["curvature_SS"].get<double>()).epsilon(1e-9));
    CHECK(row(thirteen, "Curvature").F == doctest::Approx(ref["curvature_F"].get<double>()).epsilon(1e-9));
    CHECK(row(thirteen, "Curvature").p == doctest::Approx(ref["curvature_P"].get<double>()).epsilon(1e-9));
    CHECK(row(thirteen, "Residual").df == 7);
    CHECK(row(thirteen, "Cor Total").df == 12);
  }
}

TEST_CASE("analysis reports lack of fit and pure error when runs are replicated") {
  // y = 1 + 2x + x² at replicated levels −1, 0.5, 1: a straight line leaves lack of fit.
  const doe::Matrix x{{-1}, {-1}, {0.5}, {0.5}, {1}, {1}};
  const std::vector<double> y{0.1, -0.1, 2.45, 2.05, 4.1, 3.9};
  const auto a = doe::analyze(x, y, {{"A", -1, 1}}, doe::ModelTerms::linear({"A"}));
  const auto& lack = row(a, "Lack of Fit");
  const auto& pure = row(a, "Pure Error");
  CHECK(pure.df == 3);
  CHECK(lack.df == 1);
  CHECK(pure.ss == doctest::Approx(0.02 + 0.08 + 0.02));
  CHECK(lack.ss + pure.ss == doctest::Approx(row(a, "Residual").ss));
  // Closed-form line fit: SSE = 0.812307692..., so SS_lof = 0.692307692... and F = 17.3076923...
  CHECK(lack.ss == doctest::Approx(0.6923076923076922).epsilon(1e-12));
  CHECK(lack.F == doctest::Approx(17.307692307692303).epsilon(1e-12));
  CHECK(lack.p > 0.02);
  CHECK(lack.p < 0.03);
}

TEST_CASE("analysis gives no lack-of-fit test when the replicates agree exactly") {
  // Two equal design rows that share one deterministic run: zero pure error, so F and p are
  // undefined rather than infinite and zero.
  const doe::Matrix x{{-1}, {-1}, {0.5}, {1}};
  const std::vector<double> y{0.1, 0.1, 2.45, 4.1};
  const auto a = doe::analyze(x, y, {{"A", -1, 1}}, doe::ModelTerms::linear({"A"}));
  const auto& lack = row(a, "Lack of Fit");
  CHECK(row(a, "Pure Error").ss == 0);
  CHECK(lack.df == 1);
  CHECK(lack.ss == doctest::Approx(row(a, "Residual").ss));
  CHECK(std::isnan(lack.F));
  CHECK(std::isnan(lack.p));
}

TEST_CASE("analysis refuses constant responses, too few runs and aliased terms with clear messages") {
  const std::vector<doe::Factor> f{{"A", -1, 1}, {"B", -1, 1}};
  const doe::Matrix square{{-1, -1}, {1, -1}, {-1, 1}, {1, 1}};
  CHECK_THROWS_WITH_AS(doe::analyze(square, {2, 2, 2, 2}, f, doe::ModelTerms::linear({"A", "B"})),
                       "the response is constant (2.000000 in every run): there is nothing to model",
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(doe::analyze(square, {1, 2, 3, 5}, f, doe::ModelTerms::quadratic({"A", "B"})),
                       "4 runs cannot fit 6 model terms (need at least 6 runs)", std::invalid_argument);
  // A 2^2 factorial cannot separate A² from the intercept.
  const doe::Matrix withCentre{{-1, -1}, {1, -1}, {-1, 1}, {1, 1}, {0, 0}, {0, 0}, {0, 0}};
  try {
    doe::analyze(withCentre, {1, 2, 3, 5, 3, 3.1, 2.9}, f, doe::ModelTerms::quadratic({"A", "B"}));
    FAIL("no AliasError");
  } catch (const doe::AliasError& e) {
    CHECK(e.aliasedTerms.size() == 1);
    const std::string msg = e.what();
    CHECK(msg.find("rank 5 of 6") != std::string::npos);
    CHECK(msg.find("is aliased with") != std::string::npos);
    CHECK((msg.find("A^2") != std::string::npos || msg.find("B^2") != std::string::npos));
  }
}
