#include "repose/doe/coding.h"

#include <stdexcept>

namespace repose::doe {

namespace {

void requireRange(const Factor& f) {
  if (f.low == f.high) throw std::invalid_argument("factor '" + f.name + "': low and high are equal");
}

Matrix mapRows(const Matrix& in, const std::vector<Factor>& factors, double (*map)(const Factor&, double)) {
  Matrix out;
  out.reserve(in.size());
  for (std::size_t r = 0; r < in.size(); ++r) {
    if (in[r].size() != factors.size())
      throw std::invalid_argument("design row " + std::to_string(r + 1) + " has " + std::to_string(in[r].size()) +
                                  " values, expected " + std::to_string(factors.size()));
    std::vector<double> row(factors.size());
    for (std::size_t c = 0; c < factors.size(); ++c) row[c] = map(factors[c], in[r][c]);
    out.push_back(std::move(row));
  }
  return out;
}

}  // namespace

double encode(const Factor& factor, double actual) {
  requireRange(factor);
  return (actual - factor.centre()) / factor.halfWidth();
}

double decode(const Factor& factor, double coded) {
  requireRange(factor);
  return factor.centre() + coded * factor.halfWidth();
}

Matrix encode(const Matrix& actual, const std::vector<Factor>& factors) {
  return mapRows(actual, factors, [](const Factor& f, double v) { return encode(f, v); });
}

Matrix decode(const Matrix& coded, const std::vector<Factor>& factors) {
  return mapRows(coded, factors, [](const Factor& f, double v) { return decode(f, v); });
}

}  // namespace repose::doe
