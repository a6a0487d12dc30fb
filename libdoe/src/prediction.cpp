#include "repose/doe/prediction.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "repose/doe/stats_distributions.h"

namespace repose::doe {

namespace {

// The ANOVA's residual degrees of freedom (0 when it has no residual row).
std::size_t residualDf(const Analysis& a) {
  for (const auto& r : a.anova)
    if (r.source == "Residual") return r.df;
  return 0;
}

}  // namespace

Prediction predictWithIntervals(const Analysis& a, const std::vector<double>& actualPoint, double confidence,
                                std::size_t observations) {
  if (actualPoint.size() != a.factors.size())
    throw std::invalid_argument("prediction: " + std::to_string(actualPoint.size()) + " values for " +
                                std::to_string(a.factors.size()) + " factors");
  if (!(confidence > 0 && confidence < 1))
    throw std::invalid_argument("prediction: the confidence must be in (0, 1), not " + std::to_string(confidence));
  if (observations == 0) throw std::invalid_argument("prediction: observations must be at least 1");
  // The model's row at the point, in the coded units its covariance is given in.
  std::vector<double> coded(actualPoint.size());
  for (std::size_t f = 0; f < coded.size(); ++f) coded[f] = encode(a.factors[f], actualPoint[f]);
  Eigen::VectorXd row(static_cast<Eigen::Index>(a.terms.terms.size()));
  for (std::size_t i = 0; i < a.terms.terms.size(); ++i)
    row(static_cast<Eigen::Index>(i)) = a.terms.terms[i].evaluate(coded);

  Prediction p;
  p.observations = observations;
  p.confidence = confidence;
  p.df = residualDf(a);
  p.mean = row.dot(a.coded);
  const double mse = a.statistics.residualSd * a.statistics.residualSd;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  p.seMean = p.df > 0 ? std::sqrt(std::max(0.0, row.dot(a.codedCovariance * row))) : nan;
  p.sePrediction = p.df > 0 ? std::sqrt(mse / static_cast<double>(observations) + p.seMean * p.seMean) : nan;
  const double t = p.df > 0 ? studentTQuantile(1 - (1 - confidence) / 2, static_cast<double>(p.df)) : nan;
  p.ciLow = p.mean - t * p.seMean, p.ciHigh = p.mean + t * p.seMean;
  p.piLow = p.mean - t * p.sePrediction, p.piHigh = p.mean + t * p.sePrediction;
  return p;
}

}  // namespace repose::doe
