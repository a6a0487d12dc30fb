#include "repose/doe/analysis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "tail_probability.h"

namespace repose::doe {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kLevelTolerance = 1e-9;

bool isCentreRun(const std::vector<double>& coded) {
  return std::all_of(coded.begin(), coded.end(), [](double v) { return std::abs(v) < kLevelTolerance; });
}

// Every factor at ±1 in every run that is not a centre point (a 2^k, 2^(k−p) or PB design).
bool isTwoLevel(const Matrix& coded) {
  std::size_t factorial = 0;
  for (const auto& run : coded) {
    if (isCentreRun(run)) continue;
    ++factorial;
    for (double v : run)
      if (std::abs(std::abs(v) - 1) > kLevelTolerance) return false;
  }
  return factorial >= 2;
}

// Runs at identical settings share a group (replicates for pure error).
std::vector<std::size_t> replicateGroups(const Matrix& coded, std::size_t& groupCount) {
  std::map<std::vector<long long>, std::size_t> ids;
  std::vector<std::size_t> group;
  for (const auto& run : coded) {
    std::vector<long long> key;
    for (double v : run) key.push_back(std::llround(v / kLevelTolerance));
    group.push_back(ids.emplace(key, ids.size()).first->second);
  }
  groupCount = ids.size();
  return group;
}

double ssAboutGroupMeans(const std::vector<double>& y, const std::vector<std::size_t>& group, std::size_t groups) {
  std::vector<double> sum(groups, 0), count(groups, 0);
  for (std::size_t i = 0; i < y.size(); ++i) {
    sum[group[i]] += y[i];
    count[group[i]] += 1;
  }
  double ss = 0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    const double d = y[i] - sum[group[i]] / count[group[i]];
    ss += d * d;
  }
  return ss;
}

AnovaRow anovaRow(std::string source, double ss, std::size_t df, double errorMs, std::size_t errorDf) {
  AnovaRow r{std::move(source), ss, df, df > 0 ? ss / static_cast<double>(df) : kNaN, kNaN, kNaN};
  if (df > 0 && errorDf > 0) {
    r.F = r.ms / errorMs;
    r.p = detail::fUpperTail(r.F, static_cast<double>(df), static_cast<double>(errorDf));
  }
  return r;
}

CoefficientRow coefficientRow(std::string term, double estimate, double variance, double df, double vif) {
  CoefficientRow r{std::move(term), estimate, std::sqrt(variance), kNaN, kNaN, vif};
  r.t = estimate / r.stdError;
  r.p = detail::tTwoSided(r.t, df);
  return r;
}

double binomial(int n, int k) {
  double c = 1;
  for (int i = 1; i <= k; ++i) c = c * (n - k + i) / i;
  return c;
}

// Substitutes v_f = (an affine function of u_f) into a polynomial in v: `weight(f, q, e)` is the
// coefficient of u_f^e in v_f^q. Returns T with b_u = T b_v and fills `uTerms` (the polynomial's
// own terms first, then the monomials the expansion adds, an intercept moved to the front).
template <class Weight>
Eigen::MatrixXd substitute(const ModelTerms& vTerms, std::size_t factorCount, ModelTerms& uTerms, Weight weight) {
  const auto p = vTerms.terms.size();
  const auto k = vTerms.factors.size();
  if (factorCount != k)
    throw std::invalid_argument("the coding has " + std::to_string(factorCount) + " factors, the model " +
                                std::to_string(k));
  uTerms = ModelTerms{vTerms.factors, vTerms.terms};
  std::vector<Eigen::RowVectorXd> rows(p, Eigen::RowVectorXd::Zero(static_cast<Eigen::Index>(p)));
  for (std::size_t j = 0; j < p; ++j) {
    // Π_f v_f^q_f, expanded one factor at a time.
    std::map<std::vector<int>, double> monomials{{std::vector<int>(k, 0), 1.0}};
    for (std::size_t f = 0; f < k; ++f) {
      const int q = vTerms.terms[j].powers[f];
      if (q == 0) continue;
      std::map<std::vector<int>, double> next;
      for (const auto& [powers, w] : monomials)
        for (int e = 0; e <= q; ++e) {
          auto raised = powers;
          raised[f] += e;
          next[raised] += w * weight(f, q, e);
        }
      monomials = std::move(next);
    }
    for (const auto& [powers, w] : monomials) {
      int idx = uTerms.find(Term{powers});
      if (idx < 0) {
        uTerms.terms.push_back(Term{powers});
        rows.push_back(Eigen::RowVectorXd::Zero(static_cast<Eigen::Index>(p)));
        idx = static_cast<int>(uTerms.terms.size()) - 1;
      }
      rows[static_cast<std::size_t>(idx)](static_cast<Eigen::Index>(j)) += w;
    }
  }
  // A polynomial without an intercept can gain one in the other units: keep it first.
  for (std::size_t i = 1; i < uTerms.terms.size(); ++i)
    if (uTerms.terms[i].isIntercept()) {
      std::rotate(uTerms.terms.begin(), uTerms.terms.begin() + static_cast<std::ptrdiff_t>(i),
                  uTerms.terms.begin() + static_cast<std::ptrdiff_t>(i) + 1);
      std::rotate(rows.begin(), rows.begin() + static_cast<std::ptrdiff_t>(i),
                  rows.begin() + static_cast<std::ptrdiff_t>(i) + 1);
    }
  Eigen::MatrixXd T(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(p));
  for (std::size_t i = 0; i < rows.size(); ++i) T.row(static_cast<Eigen::Index>(i)) = rows[i];
  return T;
}

// What analyze needs: a response per run, the coding's factors those of the model, no fewer runs
// than terms, finite values, and a response that varies.
void checkAnalysisInput(const Matrix& actual, const std::vector<double>& y, const std::vector<Factor>& factors,
                        const ModelTerms& terms) {
  if (actual.size() != y.size())
    throw std::invalid_argument("the design has " + std::to_string(actual.size()) + " runs, the response " +
                                std::to_string(y.size()) + " values");
  if (factors.size() != terms.factors.size())
    throw std::invalid_argument("the model has " + std::to_string(terms.factors.size()) + " factors, the coding " +
                                std::to_string(factors.size()));
  for (std::size_t f = 0; f < factors.size(); ++f)
    if (factors[f].name != terms.factors[f])
      throw std::invalid_argument("factor " + std::to_string(f + 1) + " is '" + factors[f].name +
                                  "' in the coding but '" + terms.factors[f] + "' in the model");
  const std::size_t n = y.size(), p = terms.terms.size();
  if (n < p)
    throw std::invalid_argument(std::to_string(n) + " runs cannot fit " + std::to_string(p) +
                                " model terms (need at least " + std::to_string(p) + " runs)");
  for (std::size_t r = 0; r < n; ++r) {
    if (!std::isfinite(y[r]))
      throw std::invalid_argument("response of run " + std::to_string(r + 1) + " is not finite");
    for (std::size_t f = 0; f < actual[r].size(); ++f)
      if (!std::isfinite(actual[r][f]))
        throw std::invalid_argument("factor '" + factors.at(f).name + "' of run " + std::to_string(r + 1) +
                                    " is not finite");
  }
  const auto [yMin, yMax] = std::minmax_element(y.begin(), y.end());
  if (n > 0 && *yMin == *yMax)
    throw std::invalid_argument("the response is constant (" + std::to_string(*yMin) +
                                " in every run): there is nothing to model");
}

// The model as fitted: its terms and runs, with the centre-point indicator as one more of each
// when the curvature is tested.
struct ModelFit {
  ModelTerms terms;
  Matrix runs;
  Fit fit;
  bool curvature = false;
};

// Fits `terms` to the runs (coded, or actual through the actual origin). A two-level design with
// centre points tests its curvature, unless the model has a pure quadratic term or no intercept:
// the centre-point indicator is then an extra column, the model is estimated from the factorial
// runs and the centre points' departure from it is the curvature SS (Design-Expert).
ModelFit fitModel(const ModelTerms& terms, const Matrix& runs, const Matrix& coded, const std::vector<double>& y,
                  const AnalysisOptions& options, bool twoLevel) {
  // Plain fit first: its AliasError names the model's own terms.
  ModelFit m{terms, runs, fitLeastSquares(terms, runs, y, options.fit)};
  bool pureQuadratic = false;
  for (const auto& t : terms.terms)
    for (int q : t.powers) pureQuadratic = pureQuadratic || q > 1;
  std::size_t centres = 0;
  for (const auto& run : coded) centres += isCentreRun(run) ? 1 : 0;
  m.curvature =
      options.curvature && twoLevel && centres > 0 && centres < y.size() && !pureQuadratic && terms.hasIntercept();
  if (m.curvature) {
    m.terms.factors.push_back("Curvature");
    for (auto& t : m.terms.terms) t.powers.push_back(0);
    Term indicator{std::vector<int>(m.terms.factors.size(), 0)};
    indicator.powers.back() = 1;
    m.terms.terms.push_back(indicator);
    for (auto& run : m.runs) run.push_back(isCentreRun(run) ? 1.0 : 0.0);
    m.fit = fitLeastSquares(m.terms, m.runs, y, options.fit);
  }
  return m;
}

// The model's coefficients (the fit's first p) in coded and in actual units, their covariances
// and their tables, a coded term's with its variance inflation factor.
void addCoefficients(Analysis& a, const ModelFit& m, const ModelTerms& terms, const std::vector<Factor>& factors) {
  const Fit& fit = m.fit;
  const double mse = fit.mse();
  const auto dfResD = static_cast<double>(fit.dfResidual);
  const Eigen::MatrixXd& C = fit.unscaledCovariance;
  const Eigen::MatrixXd X = modelMatrix(m.terms, m.runs);
  const auto pi = static_cast<Eigen::Index>(terms.terms.size());
  const Eigen::VectorXd b = fit.coefficients.head(pi);
  const Eigen::MatrixXd covB = mse * C.topLeftCorner(pi, pi);
  Eigen::MatrixXd covActual;
  if (a.fittedInActualUnits) {
    a.actualTerms = terms;
    a.actual = b;
    covActual = covB;
    const Eigen::MatrixXd T = actualToCoded(terms, factors, a.terms);
    a.coded = T * b;
    a.codedCovariance = T * covB * T.transpose();
  } else {
    a.terms = terms;
    a.coded = b;
    a.codedCovariance = covB;
    const Eigen::MatrixXd T = codedToActual(terms, factors, a.actualTerms);
    a.actual = T * b;
    covActual = T * covB * T.transpose();
  }
  const bool intercept = terms.hasIntercept();
  for (std::size_t i = 0; i < a.terms.terms.size(); ++i) {
    const auto j = static_cast<Eigen::Index>(i);
    double vif = kNaN;
    if (intercept && !terms.terms[i].isIntercept())
      vif = C(j, j) * (X.col(j).array() - X.col(j).mean()).square().sum();  // = 1/(1 − R_j²)
    a.coefficients.push_back(coefficientRow(a.terms.name(i), a.coded(j), a.codedCovariance(j, j), dfResD, vif));
  }
  for (std::size_t i = 0; i < a.actualTerms.terms.size(); ++i) {
    const auto j = static_cast<Eigen::Index>(i);
    a.coefficientsActual.push_back(coefficientRow(a.actualTerms.name(i), a.actual(j), covActual(j, j), dfResD, kNaN));
  }
}

// The ANOVA: the model against the intercept (and the curvature term), partial SS per term, the
// residual, with lack of fit and pure error where runs are replicated, and the total.
std::vector<AnovaRow> anovaTable(const ModelFit& m, const ModelTerms& terms, const Matrix& coded,
                                 const std::vector<double>& y, double sst) {
  const Fit& fit = m.fit;
  const double mse = fit.mse();
  const std::size_t dfRes = fit.dfResidual;
  const Eigen::MatrixXd& C = fit.unscaledCovariance;
  const std::size_t n = y.size(), p = terms.terms.size();
  const bool intercept = terms.hasIntercept();
  std::vector<AnovaRow> anova;
  double reducedSse = sst;
  if (m.curvature) {
    std::vector<std::size_t> centreGroup;
    for (const auto& run : coded) centreGroup.push_back(isCentreRun(run) ? 1 : 0);
    reducedSse = ssAboutGroupMeans(y, centreGroup, 2);
  }
  const std::size_t dfModel = p - (intercept ? 1 : 0);
  anova.push_back(anovaRow("Model", reducedSse - fit.sse, dfModel, mse, dfRes));
  for (std::size_t i = 0; i < m.terms.terms.size(); ++i) {
    if (m.terms.terms[i].isIntercept()) continue;
    const auto j = static_cast<Eigen::Index>(i);
    const double b = fit.coefficients(j);
    anova.push_back(anovaRow(i < p ? terms.name(i) : "Curvature", b * b / C(j, j), 1, mse, dfRes));
  }
  anova.push_back(anovaRow("Residual", fit.sse, dfRes, mse, 0));
  std::size_t groups = 0;
  const auto group = replicateGroups(coded, groups);
  const std::size_t dfPure = n - groups;
  if (dfPure > 0 && dfRes > dfPure) {
    const double ssPure = ssAboutGroupMeans(y, group, groups);
    const std::size_t dfLack = dfRes - dfPure;
    // Replicates that agree exactly leave no error to test against: F would be infinite and p
    // zero. That is what repeated deterministic runs give (a simulation rerun with the same
    // seed, or one run shared by two equal design rows), and they are not replicates: no test.
    const std::size_t dfTest = ssPure > 0 ? dfPure : 0;
    anova.push_back(
        anovaRow("Lack of Fit", std::max(fit.sse - ssPure, 0.0), dfLack, ssPure / static_cast<double>(dfPure), dfTest));
    anova.push_back(anovaRow("Pure Error", ssPure, dfPure, 0, 0));
  }
  const std::size_t dfTotal = intercept ? n - 1 : n;
  anova.push_back(anovaRow(intercept ? "Cor Total" : "Total", sst, dfTotal, 0, 0));
  anova.back().ms = kNaN;  // Design-Expert prints no mean square for the total
  return anova;
}

FitStatistics fitStatistics(const Fit& fit, const std::vector<double>& fitted, std::size_t p, double mean, double sst,
                            bool intercept) {
  const std::size_t n = fitted.size();
  const double mse = fit.mse();
  const std::size_t dfTotal = intercept ? n - 1 : n;
  FitStatistics s;
  s.n = n;
  s.p = p;
  s.mean = mean;
  s.residualSd = std::sqrt(mse);
  s.cvPct = 100 * s.residualSd / mean;
  s.r2 = 1 - fit.sse / sst;
  s.r2Adj = 1 - mse / (sst / static_cast<double>(dfTotal));
  s.press = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double h = fit.leverage(static_cast<Eigen::Index>(i));
    if (h > 1 - 1e-10) {
      s.press = kNaN;  // a run the model reproduces exactly whatever its response: no prediction check
      break;
    }
    const double e = fit.residuals(static_cast<Eigen::Index>(i)) / (1 - h);
    s.press += e * e;
  }
  s.r2Pred = 1 - s.press / sst;
  // Design-Expert's adequate precision: the range of the predictions over the average prediction
  // SD, √(p·MSE/n) (the mean of the leverages is p/n).
  const auto [fMin, fMax] = std::minmax_element(fitted.begin(), fitted.end());
  s.adeqPrecision = (*fMax - *fMin) / std::sqrt(static_cast<double>(p) * mse / static_cast<double>(n));
  return s;
}

// The screening effects of a two-level design: 2 × each main effect's and interaction's coded
// coefficient, with its partial SS and share of the total.
std::vector<EffectRow> screeningEffects(const Eigen::VectorXd& coded, const Eigen::MatrixXd& C, const ModelTerms& terms,
                                        double sst) {
  std::vector<EffectRow> effects;
  for (std::size_t i = 0; i < terms.terms.size(); ++i) {
    const auto& t = terms.terms[i];
    if (t.isIntercept() || std::any_of(t.powers.begin(), t.powers.end(), [](int q) { return q > 1; })) continue;
    const auto j = static_cast<Eigen::Index>(i);
    const double ss = coded(j) * coded(j) / C(j, j);
    effects.push_back(EffectRow{terms.name(i), 2 * coded(j), ss, 100 * ss / sst});
  }
  return effects;
}

}  // namespace

std::vector<Factor> factorsFromRuns(const std::vector<std::string>& names, const Matrix& actual) {
  std::vector<Factor> factors;
  for (std::size_t c = 0; c < names.size(); ++c) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& run : actual) {
      if (run.size() != names.size())
        throw std::invalid_argument("a run has " + std::to_string(run.size()) + " factor values, expected " +
                                    std::to_string(names.size()));
      lo = std::min(lo, run[c]);
      hi = std::max(hi, run[c]);
    }
    if (!(lo < hi)) throw std::invalid_argument("factor '" + names[c] + "' has the same value in every run");
    factors.push_back(Factor{names[c], lo, hi});
  }
  return factors;
}

Eigen::MatrixXd codedToActual(const ModelTerms& codedTerms, const std::vector<Factor>& factors,
                              ModelTerms& actualTerms) {
  // x = (a − c)/h: x^q = Σ_e C(q, e) a^e (−c)^(q−e) / h^q.
  return substitute(codedTerms, factors.size(), actualTerms, [&](std::size_t f, int q, int e) {
    return binomial(q, e) * std::pow(-factors[f].centre(), q - e) / std::pow(factors[f].halfWidth(), q);
  });
}

Eigen::MatrixXd actualToCoded(const ModelTerms& actualTerms, const std::vector<Factor>& factors,
                              ModelTerms& codedTerms) {
  // a = c + h x: a^q = Σ_e C(q, e) (h x)^e c^(q−e).
  return substitute(actualTerms, factors.size(), codedTerms, [&](std::size_t f, int q, int e) {
    return binomial(q, e) * std::pow(factors[f].centre(), q - e) * std::pow(factors[f].halfWidth(), e);
  });
}

double predictAtActual(const std::vector<Factor>& factors, const ModelTerms& terms, const Eigen::VectorXd& coded,
                       const std::vector<double>& actualPoint) {
  if (actualPoint.size() != factors.size())
    throw std::invalid_argument("predict: " + std::to_string(actualPoint.size()) + " values for " +
                                std::to_string(factors.size()) + " factors");
  std::vector<double> x(factors.size());
  for (std::size_t f = 0; f < factors.size(); ++f) x[f] = encode(factors[f], actualPoint[f]);
  double y = 0;
  for (std::size_t i = 0; i < terms.terms.size(); ++i)
    y += coded(static_cast<Eigen::Index>(i)) * terms.terms[i].evaluate(x);
  return y;
}

double Analysis::predict(const std::vector<double>& actualPoint) const {
  return predictAtActual(factors, terms, coded, actualPoint);
}

Analysis analyze(const Matrix& actual, const std::vector<double>& y, const std::vector<Factor>& factors,
                 const ModelTerms& terms, const AnalysisOptions& options) {
  checkAnalysisInput(actual, y, factors, terms);
  const std::size_t n = y.size();
  const Matrix coded = encode(actual, factors);
  const bool intercept = terms.hasIntercept();
  // Through the actual origin the model is a polynomial of its own terms in actual units only.
  const bool inActualUnits = !intercept && options.origin == Origin::actual;
  double mean = 0;
  for (double v : y) mean += v;
  mean /= static_cast<double>(n);
  double sst = 0;
  for (double v : y) sst += intercept ? (v - mean) * (v - mean) : v * v;
  const bool twoLevel = isTwoLevel(coded);
  const ModelFit m = fitModel(terms, inActualUnits ? actual : coded, coded, y, options, twoLevel);

  Analysis a;
  a.factors = factors;
  a.fittedInActualUnits = inActualUnits;
  a.curvatureTested = m.curvature;
  addCoefficients(a, m, terms, factors);
  for (std::size_t i = 0; i < n; ++i) {
    a.fitted.push_back(m.fit.fitted(static_cast<Eigen::Index>(i)));
    a.residuals.push_back(m.fit.residuals(static_cast<Eigen::Index>(i)));
  }
  a.anova = anovaTable(m, terms, coded, y, sst);
  a.statistics = fitStatistics(m.fit, a.fitted, terms.terms.size(), mean, sst, intercept);
  if (twoLevel && !inActualUnits) a.effects = screeningEffects(a.coded, m.fit.unscaledCovariance, terms, sst);
  return a;
}

}  // namespace repose::doe
