// NIST StRD linear least-squares data sets, every difficulty, against the certified values.
// Accuracy is measured as the log relative error LRE = −log10(|x − c|/|c|) (McCullough 1998);
// the digits each case reaches are listed in docs/DOE.md.
#include <algorithm>
#include <cmath>
#include <string>

#include <doctest/doctest.h>

#include "doe_test_data.h"
#include "repose/doe/fit.h"

using namespace repose;

namespace {

double lre(double x, double certified) {
  if (x == certified) return 15;
  return std::min(15.0, -std::log10(std::abs(x - certified) / std::abs(certified)));
}

struct NistResult {
  double coef = 15, se = 15, residualSd = 15, r2 = 15;  // smallest LRE over the values
};

// Fits the case's model and checks every certified value: relative to the case's tolerance, or,
// for a certified zero (exact fits), absolutely against 1e-8·max|y|.
NistResult checkNistCase(const std::string& id) {
  const auto& c = doe_test::referenceCase(id);
  const auto& in = c["inputs"];
  const auto& ex = c["expected"];
  const auto& tol = c["tolerance"];
  const std::string model = in["model"];
  const bool intercept = model.find("no intercept") == std::string::npos;
  const auto yv = in["y"].get<std::vector<double>>();
  const auto xv = in["x"].get<std::vector<std::vector<double>>>();
  const auto n = static_cast<Eigen::Index>(yv.size());

  doe::ModelTerms terms;
  Eigen::MatrixXd X;
  if (model.rfind("polynomial degree ", 0) == 0) {
    const int degree = std::stoi(model.substr(18));
    terms = doe::ModelTerms::polynomial("x", degree, intercept);
    X = doe::modelMatrix(terms, xv);
  } else {  // Longley: y ~ x1 + ... + x6
    std::vector<std::string> names;
    // Appended, not "x" + std::to_string(...): GCC 12 warns falsely (-Wrestrict) on that form.
    for (std::size_t j = 0; j < xv[0].size(); ++j) names.push_back(std::string("x").append(std::to_string(j + 1)));
    terms = doe::ModelTerms::linear(names, intercept);
    X = doe::modelMatrix(terms, xv);
  }
  const Eigen::VectorXd y = Eigen::Map<const Eigen::VectorXd>(yv.data(), n);
  const doe::Fit fit = doe::fitLeastSquares(X, y, terms);

  const double zeroTol = 1e-8 * y.cwiseAbs().maxCoeff();
  NistResult r;
  auto check = [&](double x, double certified, double rel, double& worst, const std::string& what) {
    INFO(id << " " << what << ": computed " << x << ", certified " << certified);
    if (certified == 0) {
      CHECK(std::abs(x) <= zeroTol);
      return;
    }
    CHECK(std::abs(x - certified) <= rel * std::abs(certified));
    worst = std::min(worst, lre(x, certified));
  };
  const auto se = fit.standardErrors();
  for (Eigen::Index j = 0; j < fit.coefficients.size(); ++j) {
    check(fit.coefficients(j), ex["coef"][j].get<double>(), tol["coef_rel"], r.coef, "coef " + std::to_string(j));
    check(se(j), ex["se"][j].get<double>(), tol["se_rel"], r.se, "se " + std::to_string(j));
  }
  check(std::sqrt(fit.mse()), ex["resid_sd"].get<double>(), tol["resid_sd_rel"], r.residualSd, "residual SD");
  const double sst = intercept ? (y.array() - y.mean()).square().sum() : y.squaredNorm();
  check(1 - fit.sse / sst, ex["r_squared"].get<double>(), tol["r2_rel"], r.r2, "R2");
  MESSAGE(id << ": LRE coef " << r.coef << ", se " << r.se << ", residual SD " << r.residualSd << ", R2 " << r.r2);
  return r;
}

}  // namespace

TEST_CASE("NIST StRD lower difficulty: Norris and Pontius to at least 9 digits") {
  for (const char* id : {"nist_lls_norris", "nist_lls_pontius"}) {
    const auto r = checkNistCase(id);
    CHECK(r.coef >= 9);
    CHECK(r.se >= 9);
    CHECK(r.residualSd >= 9);
  }
}

TEST_CASE("NIST StRD average difficulty: NoInt1 and NoInt2 without an intercept") {
  for (const char* id : {"nist_lls_noint1", "nist_lls_noint2"}) {
    const auto r = checkNistCase(id);
    CHECK(r.coef >= 12);
    CHECK(r.r2 >= 12);
  }
}

TEST_CASE("NIST StRD higher difficulty: Longley to at least 9 digits") {
  const auto r = checkNistCase("nist_lls_longley");
  CHECK(r.coef >= 9);
  CHECK(r.se >= 9);
}

TEST_CASE("NIST StRD higher difficulty: Filip, the degree-10 polynomial") {
  const auto r = checkNistCase("nist_lls_filip");
  CHECK(r.coef >= 7);
}

TEST_CASE("NIST StRD higher difficulty: Wampler 1 to 5, degree-5 polynomials") {
  for (const char* id :
       {"nist_lls_wampler1", "nist_lls_wampler2", "nist_lls_wampler3", "nist_lls_wampler4", "nist_lls_wampler5"})
    checkNistCase(id);
}

TEST_CASE("fit names the inestimable terms of a rank-deficient model") {
  // Columns x and 2x: the second cannot be separated from the first.
  const doe::ModelTerms terms = doe::ModelTerms::parse("A + B", {"A", "B"});
  const doe::Matrix x{{1, 2}, {2, 4}, {3, 6}, {4, 8}};
  CHECK_THROWS_WITH_AS(doe::fitLeastSquares(terms, x, {1, 2, 3, 4.5}),
                       "the runs cannot estimate every model term (rank 2 of 3): B is aliased with A", doe::AliasError);
}
