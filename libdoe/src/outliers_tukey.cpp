#include <cmath>
#include <stdexcept>

#include "repose/doe/outliers.h"
#include "stats_checks.h"

namespace repose::doe {

TukeyFences tukeyFences(std::span<const double> x, const TukeyFenceOptions& o) {
  const std::string test = "Tukey fences";
  const auto s = detail::checkedSorted(x, 1, test);
  if (!(o.innerCoefficient > 0) || !(o.outerCoefficient >= o.innerCoefficient) || !std::isfinite(o.outerCoefficient))
    throw std::invalid_argument(test + ": need 0 < inner coefficient <= outer coefficient, got " +
                                detail::formatValue(o.innerCoefficient) + " and " +
                                detail::formatValue(o.outerCoefficient));
  TukeyFences f;
  if (o.tukeyHinges) {
    const FiveNumber five = fiveNumber(s);
    f.q1 = five.lowerHinge;
    f.q3 = five.upperHinge;
  } else {
    f.q1 = quantile(s, 0.25, o.quantileType);
    f.q3 = quantile(s, 0.75, o.quantileType);
  }
  f.iqr = f.q3 - f.q1;
  f.lowerInner = f.q1 - o.innerCoefficient * f.iqr;
  f.upperInner = f.q3 + o.innerCoefficient * f.iqr;
  f.lowerOuter = f.q1 - o.outerCoefficient * f.iqr;
  f.upperOuter = f.q3 + o.outerCoefficient * f.iqr;
  f.lowerWhisker = s.back();
  f.upperWhisker = s.front();
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double v = x[i];
    if (v < f.lowerInner || v > f.upperInner) {
      f.outliers.push_back(i);
      if (v < f.lowerOuter || v > f.upperOuter) f.extreme.push_back(i);
    } else {
      f.lowerWhisker = std::min(f.lowerWhisker, v);
      f.upperWhisker = std::max(f.upperWhisker, v);
    }
  }
  return f;
}

}  // namespace repose::doe
