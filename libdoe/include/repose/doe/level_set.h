#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "repose/doe/coding.h"
#include "repose/doe/gaussian_process.h"

// Calibration as a level-set problem (docs/SEQUENTIAL.md): which settings give the target
// response? A Gaussian process answers with a probability per setting and a band of settings
// consistent with the target, and says where the next runs teach the most about that band.
namespace repose::doe {

/// The response sought: `value` ± `tolerance` (the calibration's acceptance, e.g. 2 % of the
/// target), measured with standard error `standardError` (of the lab mean, 0 for an exact number).
struct LevelSetTarget {
  double value = 0;
  double tolerance = 0;      ///< > 0
  double standardError = 0;  ///< >= 0
  double confidence = 0.95;  ///< of the band, in (0, 1)
};

/// P(|f(x) − value| <= tolerance) for a latent mean with this prediction.
double probabilityWithinTolerance(const GpPrediction& p, const LevelSetTarget& target);

/// Whether a setting is consistent with the target: |mean − value| <= z √(sdMean² + SE²), z the
/// two-sided normal quantile of the confidence.
bool inBand(const GpPrediction& p, const LevelSetTarget& target);

/// The next `batch` runs for learning the level set, chosen among `candidates` (coded rows) by
/// the targeted integrated mean square error of Picheny et al. (2010): each pick most reduces
/// the posterior variance integrated over the candidates weighted by their density of hitting
/// the target, w(x) = φ((m(x) − value)/s)/s with s² = sdMean² + tolerance². The batch is built
/// one pick at a time, each pick conditioning the covariance on the earlier ones (the mean is
/// not moved: the "kriging believer"). Returns indices into `candidates`, distinct, in pick order.
/// Throws std::invalid_argument for no candidates, a batch of 0 or more than the candidates,
/// or candidates of the wrong size.
std::vector<std::size_t> levelSetBatch(const GaussianProcess& gp, const Matrix& candidates,
                                       const LevelSetTarget& target, std::size_t batch);

/// The setting whose response is expected nearest the target: the least
/// E[(f(x) − value)²] = (m(x) − value)² + sdMean(x)² over `candidates`, then polished by a
/// Nelder–Mead search inside the coded box [−1, 1]^k. Unlike the probability of being within
/// the tolerance, which is flat at 1 wherever the surrogate is sure, this has one best point: on
/// the target, where the runs pin the response down. Along a valley of equal responses it
/// prefers the part the runs have explored.
struct LevelSetChoice {
  std::vector<double> point;  ///< coded
  GpPrediction prediction;
  double expectedSquaredError = 0;
  double probability = 0;  ///< of the latent mean there being within the tolerance
};
LevelSetChoice settingNearestTarget(const GaussianProcess& gp, const Matrix& candidates, const LevelSetTarget& target);

}  // namespace repose::doe
