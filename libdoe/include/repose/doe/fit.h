#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "repose/doe/terms.h"

namespace repose::doe {

/// Thrown when the runs cannot separate the model terms (a rank-deficient model matrix).
/// The message names each inestimable term and the terms it is aliased with.
struct AliasError : std::invalid_argument {
  AliasError(const std::string& message, std::vector<std::string> aliased)
      : std::invalid_argument(message), aliasedTerms(std::move(aliased)) {}
  /// Names of the terms that could not be estimated (one per missing rank).
  std::vector<std::string> aliasedTerms;
};

struct FitOptions {
  /// A pivot |R_jj| below this fraction of the largest one (columns scaled to unit length)
  /// counts as a missing rank, > 0.
  double rankTolerance = 1e-13;
};

/// An ordinary least-squares fit y ≈ X b, in the units of the X it was given.
struct Fit {
  ModelTerms terms;                    ///< the model's terms, one per column of X
  Eigen::VectorXd coefficients;        ///< b, one per term
  Eigen::MatrixXd unscaledCovariance;  ///< (XᵀX)⁻¹; Cov(b) = MSE · (XᵀX)⁻¹
  Eigen::VectorXd response;            ///< y
  Eigen::VectorXd fitted;              ///< X b
  Eigen::VectorXd residuals;           ///< y − X b
  Eigen::VectorXd leverage;            ///< diagonal of the hat matrix X (XᵀX)⁻¹ Xᵀ
  double sse = 0;                      ///< residual sum of squares
  std::size_t dfResidual = 0;          ///< n − p

  std::size_t runs() const { return static_cast<std::size_t>(response.size()); }
  std::size_t parameters() const { return static_cast<std::size_t>(coefficients.size()); }
  /// Residual mean square SSE / (n − p); NaN for a saturated fit (n = p).
  double mse() const;
  /// Standard error of each coefficient, √(MSE · (XᵀX)⁻¹_jj).
  Eigen::VectorXd standardErrors() const;
  /// Prediction of the model at one point (one value per factor, in the fit's units).
  double predict(const std::vector<double>& x) const;
};

/// Least squares by Householder QR with column pivoting on the column-scaled model matrix
/// (Eigen ColPivHouseholderQR): each column is divided by its Euclidean norm first, so the
/// rank test and the solve do not depend on the factors' units (Longley, Filip, Wampler).
/// Throws std::invalid_argument when there are fewer runs than terms or the sizes disagree, and
/// AliasError (naming the terms) when the model matrix is rank deficient.
Fit fitLeastSquares(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const ModelTerms& terms,
                    const FitOptions& options = {});

/// The same on a design: builds the model matrix of `terms` from the runs `x`.
Fit fitLeastSquares(const ModelTerms& terms, const Matrix& x, const std::vector<double>& y,
                    const FitOptions& options = {});

}  // namespace repose::doe
