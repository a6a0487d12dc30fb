#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "repose/doe/analysis.h"
#include "repose/doe/coding.h"
#include "repose/doe/terms.h"

namespace repose::doe {

/// A fitted response to optimise: the coding, the terms and the coded coefficients. This is
/// what `repose analyze --save-model` writes and `repose optimize` reads.
struct ResponseModel {
  std::string response;         ///< response name, e.g. "SH361_deg"
  std::vector<Factor> factors;  ///< coding: low ↦ −1, high ↦ +1 (actual units)
  ModelTerms terms;             ///< model terms over the factors' names
  Eigen::VectorXd coded;        ///< coefficients in coded units, one per term
  double observedMin = 0;       ///< smallest response in the data
  double observedMax = 0;       ///< largest response in the data

  /// Prediction at a point in actual units (one value per factor).
  double predict(const std::vector<double>& actual) const;
};

/// The model of an analysis, ready for optimisation.
ResponseModel responseModel(const Analysis& analysis, const std::string& response, const std::vector<double>& observed);

/// A closed interval of one factor in actual units, low < high.
struct Range {
  double low = 0;
  double high = 0;
};

struct TargetCurveOptions {
  std::size_t grid = 201;   ///< grid points per axis for the contour search, >= 3
  std::size_t xFactor = 0;  ///< factor on the first axis
  std::size_t yFactor = 1;  ///< factor on the second axis
  /// Actual values of the other factors (one per factor; entries of the two axes are ignored);
  /// empty: each at the centre of its bounds.
  std::vector<double> fixed;
};

/// The set where the prediction equals the target inside the bounds, in the plane of two
/// factors: a contour, returned as branches of points ordered along it (actual units, every
/// factor). Each point solves Y = target to 1e-12 on a grid edge (marching squares + bisection).
struct TargetCurve {
  std::vector<std::vector<std::vector<double>>> branches;  ///< each branch: points along the curve
  double lowest = 0;   ///< smallest prediction on the search grid: targets below it have no curve
  double highest = 0;  ///< largest prediction on the search grid
  std::size_t pointCount() const;
};

/// Throws std::invalid_argument for a non-finite target or bound, or bounds with low >= high.
TargetCurve targetCurve(const ResponseModel& model, double target, const std::vector<Range>& bounds,
                        const TargetCurveOptions& options = {});

/// Derringer & Suich (1980) goals for one response.
enum class Goal { maximize, minimize, target, inRange };

struct ResponseGoal {
  Goal goal = Goal::target;
  double low = 0;         ///< lower acceptable limit (d = 0 below it for maximize, target, inRange)
  double high = 0;        ///< upper acceptable limit (d = 0 above it for minimize, target, inRange)
  double target = 0;      ///< the target, low <= target <= high (Goal::target)
  double weight = 1;      ///< shape exponent s (below the target, or the one side), > 0
  double weightHigh = 1;  ///< shape exponent t above the target (Goal::target), > 0
  double importance = 1;  ///< exponent r_i in the overall geometric mean, > 0
};

/// Individual desirability d ∈ [0, 1] of a response value (Derringer & Suich 1980, eq. 3–5).
double desirability(const ResponseGoal& goal, double y);

struct DesirabilityOptions {
  std::size_t starts = 24;  ///< Nelder–Mead starts (Latin hypercube over the bounds)
  std::uint64_t seed = 1;   ///< seed of the starts
};

/// One optimum of the overall desirability D = (Π dᵢ^rᵢ)^(1/Σrᵢ).
struct DesirabilitySolution {
  std::vector<double> settings;    ///< factor values, actual units
  std::vector<double> responses;   ///< predicted response per model
  std::vector<double> individual;  ///< dᵢ per model
  double overall = 0;              ///< D
};

/// Maximises D over the bounds from several starts (GSL Nelder–Mead, simplex kept inside the
/// bounds); returns the distinct optima found, best first. All models must share the factors.
/// Throws std::invalid_argument for non-finite goals or bounds, before GSL is called.
std::vector<DesirabilitySolution> maximizeDesirability(const std::vector<ResponseModel>& models,
                                                       const std::vector<ResponseGoal>& goals,
                                                       const std::vector<Range>& bounds,
                                                       const DesirabilityOptions& options = {});

}  // namespace repose::doe
