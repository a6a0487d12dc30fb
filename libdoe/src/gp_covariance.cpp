#include <cmath>
#include <stdexcept>
#include <string>

#include "repose/doe/gaussian_process.h"

namespace repose::doe {

double maternCovariance(const std::vector<double>& a, const std::vector<double>& b, const GpHyperparameters& h) {
  if (a.size() != h.lengthScales.size() || b.size() != h.lengthScales.size())
    throw std::invalid_argument("Matérn covariance: points of " + std::to_string(a.size()) + " and " +
                                std::to_string(b.size()) + " values for " + std::to_string(h.lengthScales.size()) +
                                " length scales");
  double r2 = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double d = (a[i] - b[i]) / h.lengthScales[i];
    r2 += d * d;
  }
  const double s = std::sqrt(5.0 * r2);
  return h.signalVariance * (1 + s + 5.0 * r2 / 3.0) * std::exp(-s);
}

}  // namespace repose::doe
