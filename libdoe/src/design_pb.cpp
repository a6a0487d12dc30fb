#include <stdexcept>
#include <string>

#include "repose/doe/design.h"

namespace repose::doe {

namespace {

// First rows of Plackett & Burman (1946), Table 1 (as stored in R FrF2's pb.list).
const char* firstRow(std::size_t runs) {
  switch (runs) {
    case 8:
      return "+++-+--";
    case 12:
      return "++-+++---+-";
    case 16:
      return "++++-+-++--+---";
    case 20:
      return "++--++++-+-+----++-";
    case 24:
      return "+++++-+-++--++--+-+----";
    default:
      return nullptr;
  }
}

}  // namespace

Matrix plackettBurman(std::size_t runs, std::size_t factors) {
  const char* row = firstRow(runs);
  if (!row)
    throw std::invalid_argument("Plackett-Burman designs have 8, 12, 16, 20 or 24 runs, not " + std::to_string(runs));
  const std::size_t columns = runs - 1;
  if (factors < 1 || factors > columns)
    throw std::invalid_argument("a " + std::to_string(runs) + "-run Plackett-Burman design takes 1 to " +
                                std::to_string(columns) + " factors, not " + std::to_string(factors));
  Matrix m(runs, std::vector<double>(factors, -1.0));
  for (std::size_t r = 0; r + 1 < runs; ++r)
    for (std::size_t c = 0; c < factors; ++c)
      m[r][c] = row[(c + columns - r) % columns] == '+' ? 1.0 : -1.0;  // row r: right shift by r
  return m;
}

}  // namespace repose::doe
