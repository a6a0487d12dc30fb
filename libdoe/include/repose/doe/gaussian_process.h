#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Dense>

#include "repose/doe/coding.h"

// A Gaussian-process surrogate of a noisy response over coded factors (docs/SEQUENTIAL.md): a
// constant mean estimated by generalised least squares, an anisotropic Matérn 5/2 covariance and
// a homoscedastic noise (the scatter of one run about the response's mean, as replicate fills
// measure it). Predictions include the uncertainty of the estimated mean (universal kriging), so
// that far from the data the band widens instead of collapsing onto the mean.
namespace repose::doe {

/// The covariance and noise of a Gaussian process.
struct GpHyperparameters {
  double signalVariance = 1;         ///< σf², the prior variance of the response about its mean
  std::vector<double> lengthScales;  ///< ℓ per factor, in coded units (a factor spans 2)
  double noiseVariance = 0;          ///< σn², the variance of one run about the response's mean
};

/// How GaussianProcess::fit chooses the hyperparameters: maximum likelihood, the mean profiled
/// out, every parameter searched on a log scale between the bounds below (GSL's Nelder–Mead
/// simplex from `restarts` + 1 starting points, the first at the middle of the bounds and the
/// others a Latin hypercube from `seed`), so that the same data and seed give the same fit.
struct GpFitOptions {
  /// σn² taken as known (from replicate fills, pooledReplicateVariance), or estimated with the rest.
  std::optional<double> noiseVariance;
  double minLengthScale = 0.1;   ///< coded units
  double maxLengthScale = 20.0;  ///< coded units; beyond ~10 the response is nearly linear in the factor
  unsigned restarts = 8;
  std::uint64_t seed = 1;
};

/// The posterior at one point: the response's mean there (the latent function, what a
/// calibration wants) and a new run's value there (the mean plus one run's noise).
struct GpPrediction {
  double mean = 0;
  double sdMean = 0;  ///< of the latent mean
  double sdRun = 0;   ///< of one new run, √(sdMean² + σn²)
};

class GaussianProcess {
 public:
  /// The process with the given hyperparameters conditioned on runs `x` (rows of coded factor
  /// values, all the same size, at least one) and their responses `y`. Rows may repeat (replicate
  /// fills). Throws std::invalid_argument for sizes that disagree, non-finite values, or
  /// hyperparameters that are not positive (the noise may be 0), and std::runtime_error when the
  /// covariance is not positive definite (repeated rows without noise).
  GaussianProcess(Matrix x, std::vector<double> y, GpHyperparameters hyperparameters);

  /// The maximum-likelihood process for runs `x` and responses `y` (GpFitOptions). Needs at
  /// least 2 runs and responses that are not all equal.
  static GaussianProcess fit(Matrix x, std::vector<double> y, const GpFitOptions& options = {});

  GpPrediction predict(const std::vector<double>& point) const;

  /// The joint posterior of the latent mean at `points`: means and their covariance matrix.
  struct Joint {
    Eigen::VectorXd mean;
    Eigen::MatrixXd covariance;
  };
  Joint joint(const Matrix& points) const;

  /// The same hyperparameters conditioned on these runs and one more.
  GaussianProcess withRun(const std::vector<double>& point, double value) const;

  const GpHyperparameters& hyperparameters() const { return h_; }
  double constantMean() const { return beta_; }
  /// ln p(y | hyperparameters) with the mean at its GLS estimate.
  double logLikelihood() const { return logLikelihood_; }
  const Matrix& runs() const { return x_; }
  const std::vector<double>& values() const { return y_; }
  std::size_t factors() const { return h_.lengthScales.size(); }

 private:
  Eigen::VectorXd covarianceToRuns(const std::vector<double>& point) const;

  Matrix x_;
  std::vector<double> y_;
  GpHyperparameters h_;
  Eigen::LLT<Eigen::MatrixXd> llt_;  // of K + σn² I
  Eigen::VectorXd alpha_;            // (K + σn² I)⁻¹ (y − β 1)
  Eigen::VectorXd onesSolved_;       // (K + σn² I)⁻¹ 1
  double onesPrecision_ = 0;         // 1ᵀ (K + σn² I)⁻¹ 1
  double beta_ = 0;
  double logLikelihood_ = 0;
};

/// Matérn 5/2 covariance of two coded points: σf² (1 + √5 r + 5r²/3) e^(−√5 r), with
/// r² = Σ ((aᵢ − bᵢ)/ℓᵢ)².
double maternCovariance(const std::vector<double>& a, const std::vector<double>& b, const GpHyperparameters& h);

/// The noise of one run estimated from replicate fills: the pooled within-group variance of the
/// runs that share a row of `x`, on Σ (nᵢ − 1) degrees of freedom.
struct ReplicateNoise {
  double variance = 0;
  std::size_t df = 0;
  std::size_t groups = 0;  ///< rows run more than once
};

/// Throws std::invalid_argument, saying how many runs were repeated, when no row of `x` was run
/// at least twice (no degree of freedom for the noise).
ReplicateNoise pooledReplicateVariance(const Matrix& x, const std::vector<double>& y);

}  // namespace repose::doe
