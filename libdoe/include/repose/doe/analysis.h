#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "repose/doe/coding.h"
#include "repose/doe/fit.h"
#include "repose/doe/terms.h"

namespace repose::doe {

/// One row of a coefficient table. Values that do not exist (a saturated fit's SE, the
/// intercept's VIF) are NaN.
struct CoefficientRow {
  std::string term;     ///< term name, e.g. "AB"
  double estimate = 0;  ///< coefficient
  double stdError = 0;  ///< standard error √(MSE·(XᵀX)⁻¹_jj)
  double t = 0;         ///< estimate / stdError
  double p = 0;         ///< two-sided P(|T| > |t|), T ~ t(df residual)
  double vif = 0;       ///< variance inflation factor (coded units; NaN for the intercept)
};

/// One row of an ANOVA table. F and p are NaN where the table has none (residual, total).
struct AnovaRow {
  std::string source;  ///< "Model", a term name, "Curvature", "Residual", "Lack of Fit", "Pure Error", "Cor Total"
  double ss = 0;       ///< sum of squares
  std::size_t df = 0;  ///< degrees of freedom
  double ms = 0;       ///< mean square ss/df (NaN for the total)
  double F = 0;        ///< F value
  double p = 0;        ///< P(F' > F)
};

/// Design-Expert's fit statistics. NaN where undefined (PRESS when a run has leverage 1).
struct FitStatistics {
  double r2 = 0;             ///< 1 − SSE/SST (SST corrected; uncorrected without an intercept)
  double r2Adj = 0;          ///< 1 − (SSE/df_res)/(SST/df_total)
  double r2Pred = 0;         ///< 1 − PRESS/SST
  double press = 0;          ///< Σ (eᵢ/(1 − hᵢᵢ))²
  double cvPct = 0;          ///< 100 · residual SD / mean response [%]
  double adeqPrecision = 0;  ///< (max Ŷ − min Ŷ)/√(p·MSE/n), Ŷ at the design points
  double residualSd = 0;     ///< √MSE
  double mean = 0;           ///< mean response
  std::size_t n = 0;         ///< runs
  std::size_t p = 0;         ///< model parameters, intercept included
};

/// A screening effect of a two-level design (Plackett–Burman, 2^k, 2^(k−p)).
struct EffectRow {
  std::string term;            ///< term name
  double effect = 0;           ///< standardized effect = 2 × coded coefficient
  double ss = 0;               ///< partial sum of squares
  double contributionPct = 0;  ///< 100 · ss / corrected total SS [%]
};

/// Where a model without an intercept is zero.
enum class Origin {
  actual,  ///< at every factor = 0 in actual units: R's y ~ x - 1, NIST StRD NoInt1 and NoInt2
  coded,   ///< at the design centre, every coded factor = 0
};

struct AnalysisOptions {
  /// In a two-level design with centre points, test curvature with a separate centre-point
  /// term (Design-Expert's default): the model is then estimated from the factorial runs.
  bool curvature = true;
  /// For a model without an intercept: the point it passes through. Through the actual origin
  /// the model is fitted on the actual runs; in coded units it gains an intercept.
  Origin origin = Origin::actual;
  FitOptions fit;
};

/// A response-surface analysis: the fit in coded units with Design-Expert's tables.
struct Analysis {
  std::vector<Factor> factors;      ///< coding used (low ↦ −1, high ↦ +1)
  ModelTerms terms;                 ///< the model, in coded units
  Eigen::VectorXd coded;            ///< coefficients in coded units, one per term
  Eigen::MatrixXd codedCovariance;  ///< Cov(coded) = MSE · (XᵀX)⁻¹
  ModelTerms actualTerms;           ///< the same polynomial expanded in actual units
  Eigen::VectorXd actual;           ///< its coefficients
  /// The model has no intercept and passes through the actual origin: it was fitted in actual
  /// units (`actualTerms` are the model's terms), and `terms` is its expansion in coded units,
  /// which has the intercept the model lacks in actual units.
  bool fittedInActualUnits = false;
  bool curvatureTested = false;                    ///< a centre-point curvature term was added
  std::vector<CoefficientRow> coefficients;        ///< coded units
  std::vector<CoefficientRow> coefficientsActual;  ///< actual units
  std::vector<AnovaRow> anova;
  FitStatistics statistics;
  std::vector<EffectRow> effects;  ///< only for two-level designs (every factor at ±1 or centre)
  std::vector<double> fitted;      ///< Ŷ at each run
  std::vector<double> residuals;   ///< y − Ŷ at each run

  /// Prediction at one point in actual units.
  double predict(const std::vector<double>& actualPoint) const;
};

/// Factors whose low/high are the smallest and largest value of each column of the runs.
/// Throws std::invalid_argument naming a factor that has one value in every run.
std::vector<Factor> factorsFromRuns(const std::vector<std::string>& names, const Matrix& actual);

/// Codes the runs with `factors`, fits `terms` (over the factors' names) by least squares and
/// builds the coefficient tables, the ANOVA with partial (type III) SS per term in coded units,
/// lack of fit and pure error when runs are replicated, curvature for two-level designs with
/// centre points, fit statistics and screening effects.
/// Throws std::invalid_argument when the response is constant or there are fewer runs than
/// terms, AliasError when the runs cannot separate the terms.
Analysis analyze(const Matrix& actual, const std::vector<double>& y, const std::vector<Factor>& factors,
                 const ModelTerms& terms, const AnalysisOptions& options = {});

/// Value of a coded-unit polynomial (`coded`, one coefficient per term) at a point given in actual
/// units (one value per factor; coded with `factors` first).
double predictAtActual(const std::vector<Factor>& factors, const ModelTerms& terms, const Eigen::VectorXd& coded,
                       const std::vector<double>& actualPoint);

/// Re-expresses a polynomial in coded units as one in actual units (x = (a − centre)/half-width,
/// expanded binomially). Returns the transform T with b_actual = T b_coded and fills `actualTerms`
/// (the model's own terms first, then any monomial the expansion adds; an intercept first).
Eigen::MatrixXd codedToActual(const ModelTerms& codedTerms, const std::vector<Factor>& factors,
                              ModelTerms& actualTerms);

/// The inverse: a polynomial in actual units as one in coded units (a = centre + half-width · x),
/// b_coded = T b_actual, `codedTerms` filled as codedToActual fills `actualTerms`.
Eigen::MatrixXd actualToCoded(const ModelTerms& actualTerms, const std::vector<Factor>& factors,
                              ModelTerms& codedTerms);

}  // namespace repose::doe
