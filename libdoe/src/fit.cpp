#include "repose/doe/fit.h"

#include <cmath>
#include <limits>

#include <Eigen/QR>

namespace repose::doe {

namespace {

// Names the terms that the runs cannot separate: each column past the numerical rank is a
// combination R11⁻¹ R12 of the independent pivot columns; the non-negligible weights say which.
[[noreturn]] void throwAliased(const Eigen::ColPivHouseholderQR<Eigen::MatrixXd>& qr, const ModelTerms& terms,
                               Eigen::Index rank) {
  const Eigen::MatrixXd R = qr.matrixR().topRows(qr.cols()).template triangularView<Eigen::Upper>();
  const auto& perm = qr.colsPermutation().indices();
  const auto p = qr.cols();
  std::vector<std::string> aliased;
  std::string message =
      "the runs cannot estimate every model term (rank " + std::to_string(rank) + " of " + std::to_string(p) + "):";
  for (Eigen::Index j = rank; j < p; ++j) {
    const std::string name = terms.name(static_cast<std::size_t>(perm(j)));
    aliased.push_back(name);
    std::string with;
    if (rank > 0) {
      const Eigen::VectorXd z = R.topLeftCorner(rank, rank).triangularView<Eigen::Upper>().solve(R.col(j).head(rank));
      const double scale = z.cwiseAbs().maxCoeff();
      for (Eigen::Index i = 0; i < rank; ++i)
        if (std::abs(z(i)) > 1e-6 * scale)
          with += (with.empty() ? "" : ", ") + terms.name(static_cast<std::size_t>(perm(i)));
    }
    message += (j == rank ? " " : "; ") + name + (with.empty() ? " is zero in every run" : " is aliased with " + with);
  }
  throw AliasError(message, aliased);
}

}  // namespace

double Fit::mse() const {
  return dfResidual == 0 ? std::numeric_limits<double>::quiet_NaN() : sse / static_cast<double>(dfResidual);
}

Eigen::VectorXd Fit::standardErrors() const {
  return (mse() * unscaledCovariance.diagonal().array()).sqrt();
}

double Fit::predict(const std::vector<double>& x) const {
  double y = 0;
  for (std::size_t i = 0; i < terms.terms.size(); ++i)
    y += coefficients(static_cast<Eigen::Index>(i)) * terms.terms[i].evaluate(x);
  return y;
}

Fit fitLeastSquares(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const ModelTerms& terms,
                    const FitOptions& options) {
  const auto n = X.rows(), p = X.cols();
  if (static_cast<std::size_t>(p) != terms.terms.size())
    throw std::invalid_argument("model matrix has " + std::to_string(p) + " columns for " +
                                std::to_string(terms.terms.size()) + " terms");
  if (y.size() != n)
    throw std::invalid_argument("model matrix has " + std::to_string(n) + " rows, the response " +
                                std::to_string(y.size()) + " values");
  if (p == 0) throw std::invalid_argument("the model has no terms");
  if (n < p)
    throw std::invalid_argument(std::to_string(n) + " runs cannot fit " + std::to_string(p) +
                                " model terms (need at least " + std::to_string(p) + " runs)");

  // Column scaling: unit-length columns make the pivoting and the rank test scale-free.
  Eigen::VectorXd scale = X.colwise().norm().transpose();
  for (Eigen::Index j = 0; j < p; ++j)
    if (scale(j) == 0) scale(j) = 1;  // an all-zero column: left as is, the rank test names it
  const Eigen::MatrixXd Xs = X * scale.cwiseInverse().asDiagonal();

  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Xs);
  qr.setThreshold(options.rankTolerance);
  // Eigen's rank(): |R_jj| > threshold · max |R_ii|.
  const Eigen::Index rank = qr.rank();
  if (rank < p) throwAliased(qr, terms, rank);

  Fit f;
  f.terms = terms;
  f.response = y;
  Eigen::VectorXd bs = qr.solve(y);
  // One step of refinement with the residual accumulated in long double. Measured on NIST StRD
  // (docs/DOE.md): +0.3 to +1.8 digits in the coefficients of Norris, Pontius, Filip, Wampler 1
  // and 3, within ±0.2 digits elsewhere.
  {
    Eigen::VectorXd r(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      long double s = y(i);
      for (Eigen::Index j = 0; j < p; ++j) s -= static_cast<long double>(Xs(i, j)) * bs(j);
      r(i) = static_cast<double>(s);
    }
    bs += qr.solve(r);
  }
  f.coefficients = bs.cwiseQuotient(scale);

  // (XsᵀXs)⁻¹ = P R⁻¹ R⁻ᵀ Pᵀ, then undo the scaling.
  const Eigen::MatrixXd R = qr.matrixR().topLeftCorner(p, p).triangularView<Eigen::Upper>();
  const Eigen::MatrixXd Rinv = R.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(p, p));
  Eigen::MatrixXd covScaledPivoted = Rinv * Rinv.transpose();
  const auto& P = qr.colsPermutation();
  const Eigen::MatrixXd covScaled = P * covScaledPivoted * P.transpose();
  f.unscaledCovariance = scale.cwiseInverse().asDiagonal() * covScaled * scale.cwiseInverse().asDiagonal();

  f.fitted = X * f.coefficients;
  f.residuals = y - f.fitted;
  f.sse = f.residuals.squaredNorm();
  f.dfResidual = static_cast<std::size_t>(n - p);
  const Eigen::MatrixXd Q1 = qr.householderQ() * Eigen::MatrixXd::Identity(n, p);
  f.leverage = Q1.rowwise().squaredNorm();
  return f;
}

Fit fitLeastSquares(const ModelTerms& terms, const Matrix& x, const std::vector<double>& y, const FitOptions& options) {
  if (x.size() != y.size())
    throw std::invalid_argument("the design has " + std::to_string(x.size()) + " runs, the response " +
                                std::to_string(y.size()) + " values");
  const Eigen::VectorXd yv = Eigen::Map<const Eigen::VectorXd>(y.data(), static_cast<Eigen::Index>(y.size()));
  return fitLeastSquares(modelMatrix(terms, x), yv, terms, options);
}

}  // namespace repose::doe
