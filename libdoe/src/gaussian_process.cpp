#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "repose/doe/gaussian_process.h"

namespace repose::doe {

namespace {

void checkRuns(const Matrix& x, const std::vector<double>& y, std::size_t factors) {
  if (x.empty()) throw std::invalid_argument("Gaussian process: no runs");
  if (x.size() != y.size())
    throw std::invalid_argument("Gaussian process: " + std::to_string(x.size()) + " runs but " +
                                std::to_string(y.size()) + " responses");
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (x[i].size() != factors)
      throw std::invalid_argument("Gaussian process: run " + std::to_string(i) + " has " + std::to_string(x[i].size()) +
                                  " factor values, not " + std::to_string(factors));
    for (const double v : x[i])
      if (!std::isfinite(v))
        throw std::invalid_argument("Gaussian process: run " + std::to_string(i) + " has a non-finite factor value");
    if (!std::isfinite(y[i]))
      throw std::invalid_argument("Gaussian process: run " + std::to_string(i) + " has a non-finite response");
  }
}

void checkHyperparameters(const GpHyperparameters& h) {
  if (h.lengthScales.empty()) throw std::invalid_argument("Gaussian process: no length scales (no factors)");
  if (!(h.signalVariance > 0) || !std::isfinite(h.signalVariance))
    throw std::invalid_argument("Gaussian process: the signal variance must be positive and finite");
  for (const double l : h.lengthScales)
    if (!(l > 0) || !std::isfinite(l))
      throw std::invalid_argument("Gaussian process: every length scale must be positive and finite");
  if (!(h.noiseVariance >= 0) || !std::isfinite(h.noiseVariance))
    throw std::invalid_argument("Gaussian process: the noise variance must be >= 0 and finite");
}

}  // namespace

GaussianProcess::GaussianProcess(Matrix x, std::vector<double> y, GpHyperparameters hyperparameters)
    : x_(std::move(x)), y_(std::move(y)), h_(std::move(hyperparameters)) {
  checkHyperparameters(h_);
  checkRuns(x_, y_, h_.lengthScales.size());
  const auto n = static_cast<Eigen::Index>(x_.size());
  // A jitter far below any noise a heap has keeps noise-free replicate-free data factorable.
  const double diagonal = h_.noiseVariance + 1e-10 * h_.signalVariance;
  Eigen::MatrixXd k(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < i; ++j) k(i, j) = k(j, i) = maternCovariance(x_[i], x_[j], h_);
    k(i, i) = h_.signalVariance + diagonal;
  }
  llt_.compute(k);
  if (llt_.info() != Eigen::Success)
    throw std::runtime_error("Gaussian process: the covariance of the runs is not positive definite");
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(n);
  const Eigen::Map<const Eigen::VectorXd> values(y_.data(), n);
  onesSolved_ = llt_.solve(ones);
  onesPrecision_ = ones.dot(onesSolved_);
  beta_ = onesSolved_.dot(values) / onesPrecision_;
  const Eigen::VectorXd residual = values - beta_ * ones;
  alpha_ = llt_.solve(residual);
  const Eigen::MatrixXd l = llt_.matrixL();
  logLikelihood_ = -0.5 * residual.dot(alpha_) - l.diagonal().array().log().sum() -
                   0.5 * static_cast<double>(n) * std::log(2 * std::numbers::pi);
}

Eigen::VectorXd GaussianProcess::covarianceToRuns(const std::vector<double>& point) const {
  if (point.size() != factors())
    throw std::invalid_argument("Gaussian process: a point of " + std::to_string(point.size()) + " values for " +
                                std::to_string(factors()) + " factors");
  Eigen::VectorXd k(static_cast<Eigen::Index>(x_.size()));
  for (std::size_t i = 0; i < x_.size(); ++i) k(static_cast<Eigen::Index>(i)) = maternCovariance(point, x_[i], h_);
  return k;
}

GpPrediction GaussianProcess::predict(const std::vector<double>& point) const {
  const Eigen::VectorXd k = covarianceToRuns(point);
  const Eigen::VectorXd v = llt_.solve(k);
  // The last term is the variance added by estimating the constant mean (universal kriging).
  const double u = 1 - onesSolved_.dot(k);
  const double variance = std::max(h_.signalVariance - k.dot(v) + u * u / onesPrecision_, 0.0);
  GpPrediction p;
  p.mean = beta_ + k.dot(alpha_);
  p.sdMean = std::sqrt(variance);
  p.sdRun = std::sqrt(variance + h_.noiseVariance);
  return p;
}

GaussianProcess::Joint GaussianProcess::joint(const Matrix& points) const {
  const auto m = static_cast<Eigen::Index>(points.size());
  const auto n = static_cast<Eigen::Index>(x_.size());
  Eigen::MatrixXd kToRuns(n, m);
  for (Eigen::Index j = 0; j < m; ++j) kToRuns.col(j) = covarianceToRuns(points[static_cast<std::size_t>(j)]);
  Joint out;
  out.mean = (kToRuns.transpose() * alpha_).array() + beta_;
  const Eigen::MatrixXd v = llt_.matrixL().solve(kToRuns);
  const Eigen::VectorXd w = llt_.matrixL().solve(Eigen::VectorXd::Ones(n));
  const Eigen::VectorXd u = Eigen::VectorXd::Ones(m) - v.transpose() * w;
  out.covariance.resize(m, m);
  for (Eigen::Index i = 0; i < m; ++i)
    for (Eigen::Index j = 0; j <= i; ++j)
      out.covariance(i, j) = out.covariance(j, i) =
          maternCovariance(points[static_cast<std::size_t>(i)], points[static_cast<std::size_t>(j)], h_);
  out.covariance.noalias() -= v.transpose() * v;
  out.covariance.noalias() += u * u.transpose() / onesPrecision_;
  return out;
}

GaussianProcess GaussianProcess::withRun(const std::vector<double>& point, double value) const {
  Matrix x = x_;
  std::vector<double> y = y_;
  x.push_back(point);
  y.push_back(value);
  return {std::move(x), std::move(y), h_};
}

}  // namespace repose::doe
