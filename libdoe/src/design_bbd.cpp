#include <stdexcept>
#include <string>

#include "repose/doe/design.h"

namespace repose::doe {

namespace {

using Blocks = std::vector<std::vector<std::size_t>>;

// Box & Behnken (1960): the factor blocks (1-based), in the order of R rsm's bbd().
const Blocks& blocks(std::size_t k) {
  static const std::vector<Blocks> table{
      {{1, 2}, {1, 3}, {2, 3}},                                                          // k = 3
      {{1, 2}, {3, 4}, {1, 4}, {2, 3}, {1, 3}, {2, 4}},                                  // k = 4
      {{1, 2}, {1, 3}, {3, 4}, {4, 5}, {2, 5}, {1, 4}, {1, 5}, {2, 3}, {2, 4}, {3, 5}},  // k = 5
      {{1, 2, 4}, {2, 3, 5}, {3, 4, 6}, {1, 4, 5}, {2, 5, 6}, {1, 3, 6}},                // k = 6
      {{4, 5, 6}, {1, 6, 7}, {2, 5, 7}, {1, 2, 4}, {3, 4, 7}, {1, 3, 5}, {2, 3, 6}},     // k = 7
  };
  return table.at(k - 3);
}

}  // namespace

Matrix boxBehnken(std::size_t k) {
  if (k < 3 || k > 7)
    throw std::invalid_argument("Box-Behnken designs exist for 3 to 7 factors, not " + std::to_string(k));
  Matrix m;
  for (const auto& block : blocks(k)) {
    const Matrix corners = fullFactorial(block.size(), 2);
    for (const auto& corner : corners) {
      std::vector<double> run(k, 0.0);
      for (std::size_t i = 0; i < block.size(); ++i) run[block[i] - 1] = corner[i];
      m.push_back(run);
    }
  }
  return m;
}

}  // namespace repose::doe
