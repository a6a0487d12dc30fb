#include <map>
#include <stdexcept>
#include <string>

#include "repose/doe/gaussian_process.h"

namespace repose::doe {

ReplicateNoise pooledReplicateVariance(const Matrix& x, const std::vector<double>& y) {
  if (x.size() != y.size())
    throw std::invalid_argument("replicate noise: " + std::to_string(x.size()) + " runs but " +
                                std::to_string(y.size()) + " responses");
  // Rows are compared exactly: replicate fills of one design point carry the very same settings.
  std::map<std::vector<double>, std::vector<double>> groups;
  for (std::size_t i = 0; i < x.size(); ++i) groups[x[i]].push_back(y[i]);
  ReplicateNoise noise;
  double sumSquares = 0;
  for (const auto& [row, values] : groups) {
    if (values.size() < 2) continue;
    double mean = 0;
    for (const double v : values) mean += v;
    mean /= static_cast<double>(values.size());
    for (const double v : values) sumSquares += (v - mean) * (v - mean);
    noise.df += values.size() - 1;
    ++noise.groups;
  }
  if (noise.df == 0)
    throw std::invalid_argument("replicate noise: none of the " + std::to_string(x.size()) +
                                " runs shares its settings with another, so the noise of a run cannot be "
                                "estimated (at least 2 replicate fills of one point are needed)");
  noise.variance = sumSquares / static_cast<double>(noise.df);
  return noise;
}

}  // namespace repose::doe
