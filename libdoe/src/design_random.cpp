#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>

#include "design_size.h"
#include "repose/doe/design.h"

namespace repose::doe {

namespace {

// mt19937_64 is specified bit for bit by the standard; its distributions are not, so the two
// draws below are written out to give the same designs on every platform.
std::size_t uniformIndex(std::mt19937_64& rng, std::size_t n) {
  const std::uint64_t range = n;
  const std::uint64_t limit =
      std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % range;
  std::uint64_t v;
  do v = rng();
  while (v >= limit);
  return static_cast<std::size_t>(v % range);
}

double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

void shuffle(std::vector<std::size_t>& v, std::mt19937_64& rng) {
  for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[uniformIndex(rng, i)]);
}

}  // namespace

std::vector<std::size_t> randomRunOrder(std::size_t runs, std::uint64_t seed) {
  detail::requireDesignSize(static_cast<double>(runs), 1, "a run order of " + std::to_string(runs) + " runs");
  std::vector<std::size_t> order(runs);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::mt19937_64 rng(seed);
  shuffle(order, rng);
  return order;
}

Matrix latinHypercube(std::size_t runs, std::size_t k, std::uint64_t seed) {
  if (runs < 2 || k < 1) throw std::invalid_argument("a Latin hypercube needs at least 2 runs and 1 factor");
  detail::requireDesignSize(static_cast<double>(runs), static_cast<double>(k), "a Latin hypercube");
  std::mt19937_64 rng(seed);
  Matrix m(runs, std::vector<double>(k));
  const auto n = static_cast<double>(runs);
  for (std::size_t f = 0; f < k; ++f) {
    std::vector<std::size_t> stratum(runs);
    std::iota(stratum.begin(), stratum.end(), std::size_t{0});
    shuffle(stratum, rng);
    for (std::size_t r = 0; r < runs; ++r) m[r][f] = -1 + 2 * (static_cast<double>(stratum[r]) + uniform01(rng)) / n;
  }
  return m;
}

Matrix withCentrePoints(Matrix design, std::size_t count) {
  const std::size_t k = design.empty() ? 0 : design.front().size();
  if (count > 0 && k == 0) throw std::invalid_argument("centre points need a design with at least one factor");
  detail::requireDesignSize(
      static_cast<double>(design.size()) + static_cast<double>(count), static_cast<double>(k),
      "a design of " + std::to_string(design.size()) + " runs and " + std::to_string(count) + " centre points");
  for (std::size_t i = 0; i < count; ++i) design.emplace_back(k, 0.0);
  return design;
}

Matrix stepPath(const std::vector<double>& start, const std::vector<double>& step, std::size_t steps) {
  if (start.size() != step.size())
    throw std::invalid_argument("step path: " + std::to_string(start.size()) + " start values but " +
                                std::to_string(step.size()) + " step sizes");
  detail::requireDesignSize(static_cast<double>(steps), static_cast<double>(start.size()), "a step path");
  Matrix m;
  for (std::size_t s = 0; s < steps; ++s) {
    std::vector<double> run(start.size());
    for (std::size_t f = 0; f < start.size(); ++f) run[f] = start[f] + static_cast<double>(s) * step[f];
    m.push_back(run);
  }
  return m;
}

}  // namespace repose::doe
