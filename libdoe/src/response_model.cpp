#include <algorithm>
#include <stdexcept>

#include "repose/doe/optimize.h"

namespace repose::doe {

double ResponseModel::predict(const std::vector<double>& actual) const {
  return predictAtActual(factors, terms, coded, actual);
}

ResponseModel responseModel(const Analysis& a, const std::string& response, const std::vector<double>& observed) {
  if (observed.empty()) throw std::invalid_argument("responseModel: no observed responses");
  const auto [lo, hi] = std::minmax_element(observed.begin(), observed.end());
  return ResponseModel{response, a.factors, a.terms, a.coded, *lo, *hi};
}

}  // namespace repose::doe
