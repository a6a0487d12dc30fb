#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "repose/doe/stats_describe.h"

namespace repose::doe {

struct TukeyFenceOptions {
  QuantileType quantileType = QuantileType::R7;  ///< how the quartiles are computed
  bool tukeyHinges = false;                      ///< use fivenum's hinges instead (R's boxplot.stats)
  double innerCoefficient = 1.5;                 ///< inner fences at q1 − k·IQR and q3 + k·IQR, > 0
  double outerCoefficient = 3.0;                 ///< outer fences, >= innerCoefficient
};

/// Tukey's box-plot fences. A value strictly outside the inner fences is an outlier ("mild" when
/// inside the outer fences, "extreme" beyond them), as R's boxplot.stats.
struct TukeyFences {
  double q1 = 0, q3 = 0, iqr = 0;
  double lowerInner = 0, upperInner = 0;  ///< q1 − 1.5 IQR, q3 + 1.5 IQR (by default)
  double lowerOuter = 0, upperOuter = 0;  ///< q1 − 3 IQR, q3 + 3 IQR (by default)
  double lowerWhisker = 0;                ///< smallest value inside the inner fences
  double upperWhisker = 0;                ///< largest value inside the inner fences
  std::vector<std::size_t> outliers;      ///< indices (0-based, input order) outside the inner fences
  std::vector<std::size_t> extreme;       ///< the subset of `outliers` outside the outer fences
};
/// Throws std::invalid_argument for an empty sample, a non-finite value or bad coefficients.
TukeyFences tukeyFences(std::span<const double> x, const TukeyFenceOptions& options = {});

enum class MahalanobisCutoff {
  ChiSquare,  ///< χ²_{p}(probability): the usual large-sample cut-off
  Beta        ///< (n − 1)²/n · Beta_{p/2, (n−p−1)/2}(probability): exact for in-sample points
};

struct MahalanobisOptions {
  double probability = 0.975;  ///< quantile of the cut-off distribution, in (0, 1)
  MahalanobisCutoff cutoff = MahalanobisCutoff::ChiSquare;
};

/// Squared Mahalanobis distances of each row (an observation) from the column means, with the
/// sample covariance (n − 1), as R's mahalanobis(x, colMeans(x), cov(x)); rows whose D² exceeds
/// the cut-off are flagged as multivariate outliers.
struct MahalanobisOutliers {
  Eigen::VectorXd center;            ///< column means
  Eigen::MatrixXd covariance;        ///< sample covariance matrix
  Eigen::VectorXd distanceSquared;   ///< D² per row
  double cutoff = 0;                 ///< D² above this is flagged
  std::vector<std::size_t> flagged;  ///< row indices (0-based) with D² > cutoff
};
/// Needs n > p + 1 rows for p columns, finite values, and a non-singular covariance; throws
/// std::invalid_argument otherwise.
MahalanobisOutliers mahalanobisOutliers(const Eigen::MatrixXd& rows, const MahalanobisOptions& options = {});

}  // namespace repose::doe
