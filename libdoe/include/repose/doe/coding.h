#pragma once

#include <string>
#include <vector>

namespace repose::doe {

/// One design factor with its actual-unit range; coded x = (value − centre) / half-width,
/// so low ↦ −1 and high ↦ +1 (R rsm's coded.data convention).
struct Factor {
  std::string name;  ///< label used in tables and model terms, e.g. "A"
  double low = -1;   ///< actual value at coded −1
  double high = 1;   ///< actual value at coded +1, != low

  double centre() const { return 0.5 * (low + high); }
  double halfWidth() const { return 0.5 * (high - low); }
};

/// Coded value of an actual value. Throws std::invalid_argument if low == high.
double encode(const Factor& factor, double actual);
/// Actual value of a coded value. Throws std::invalid_argument if low == high.
double decode(const Factor& factor, double coded);

/// A design matrix as rows of runs, columns of factors.
using Matrix = std::vector<std::vector<double>>;

/// Row-wise encode/decode of a whole design; each row must have one value per factor.
Matrix encode(const Matrix& actual, const std::vector<Factor>& factors);
Matrix decode(const Matrix& coded, const std::vector<Factor>& factors);

}  // namespace repose::doe
