#pragma once

#include <string>

#include <Eigen/Core>

#include "repose/doe/coding.h"
#include "repose/doe/terms.h"

namespace repose::doe {

/// A model of order <= 2 written as y = b0 + xᵀb + xᵀBx, B symmetric (R rsm's (b, B)).
struct QuadraticForm {
  double b0 = 0;      ///< value at x = 0
  Eigen::VectorXd b;  ///< first-order coefficients (the gradient at x = 0)
  Eigen::MatrixXd B;  ///< second-order part: B_ii = coefficient of x_i², B_ij = B_ji = half that of x_i x_j
};

/// Reads (b0, b, B) from coefficients over `terms`. Throws std::invalid_argument for a term of
/// order > 2.
QuadraticForm quadraticForm(const ModelTerms& terms, const Eigen::VectorXd& coefficients);

/// Canonical analysis of a second-order surface (Box & Wilson 1951; rsm's canonical()).
struct CanonicalAnalysis {
  Eigen::VectorXd stationaryPoint;  ///< x_s = −B⁻¹b/2, in the model's units
  double stationaryValue = 0;       ///< y(x_s) = b0 + bᵀx_s/2
  Eigen::VectorXd eigenvalues;      ///< of B, ascending
  Eigen::MatrixXd eigenvectors;     ///< columns: canonical axes
  std::string kind;                 ///< "maximum", "minimum", "saddle point" or "ridge" (an eigenvalue ≈ 0)
};

/// Throws std::invalid_argument when B is singular (a first-order model has no stationary point).
CanonicalAnalysis canonicalAnalysis(const QuadraticForm& q);

/// Path of steepest ascent (descent with `descent`) from the design centre in coded units:
/// points s·step·g/|g| for s = 0..steps−1, g = b the gradient at the centre (Box & Wilson 1951).
/// `step` is the coded distance between points along the path, > 0.
Matrix steepestAscent(const QuadraticForm& q, double step, std::size_t steps, bool descent = false);

}  // namespace repose::doe
