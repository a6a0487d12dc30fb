#include <Eigen/Cholesky>
#include <cmath>
#include <stdexcept>
#include <string>

#include "repose/doe/outliers.h"
#include "repose/doe/stats_distributions.h"
#include "stats_checks.h"

namespace repose::doe {

MahalanobisOutliers mahalanobisOutliers(const Eigen::MatrixXd& X, const MahalanobisOptions& o) {
  const std::string test = "Mahalanobis distance";
  const auto n = X.rows(), p = X.cols();
  if (p < 1) throw std::invalid_argument(test + " needs at least 1 column");
  if (n < p + 2)
    throw std::invalid_argument(test + " needs at least " + std::to_string(p + 2) + " rows for " + std::to_string(p) +
                                " columns, got " + std::to_string(n));
  if (!X.allFinite()) throw std::invalid_argument(test + ": the data hold a NaN or infinite value");
  detail::requireProbability(o.probability, "probability", test);

  MahalanobisOutliers r;
  r.center = X.colwise().mean().transpose();
  const Eigen::MatrixXd centred = X.rowwise() - r.center.transpose();
  r.covariance = centred.transpose() * centred / static_cast<double>(n - 1);
  const Eigen::LLT<Eigen::MatrixXd> llt(r.covariance);
  // A covariance that is not positive definite (a constant column, collinear columns) has no inverse.
  const double scale = r.covariance.diagonal().maxCoeff();
  if (llt.info() != Eigen::Success || !(scale > 0) ||
      llt.matrixL().toDenseMatrix().diagonal().minCoeff() <= 1e-12 * std::sqrt(scale))
    throw std::invalid_argument(test +
                                ": the covariance matrix is singular (a constant column, or columns that are "
                                "linear combinations of each other)");
  // D²_i = (x_i − x̄)ᵀ S⁻¹ (x_i − x̄) = |L⁻¹ (x_i − x̄)|²
  const Eigen::MatrixXd w = llt.matrixL().solve(centred.transpose());
  r.distanceSquared = w.colwise().squaredNorm().transpose();
  const double dn = static_cast<double>(n), dp = static_cast<double>(p);
  r.cutoff = o.cutoff == MahalanobisCutoff::ChiSquare
                 ? chiSquareQuantile(o.probability, dp)
                 : (dn - 1) * (dn - 1) / dn * betaQuantile(o.probability, dp / 2, (dn - dp - 1) / 2);
  for (Eigen::Index i = 0; i < n; ++i)
    if (r.distanceSquared(i) > r.cutoff) r.flagged.push_back(static_cast<std::size_t>(i));
  return r;
}

}  // namespace repose::doe
