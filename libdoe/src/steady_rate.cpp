#include "repose/doe/steady_rate.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "repose/doe/stats_distributions.h"

namespace repose::doe {

namespace {

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

}  // namespace

SteadyRate steadyRate(const std::vector<double>& time, const std::vector<double>& mass, double lowFraction,
                      double highFraction, double confidence) {
  if (time.size() != mass.size())
    throw std::invalid_argument("steady rate: " + std::to_string(time.size()) + " times but " +
                                std::to_string(mass.size()) + " masses");
  if (!(lowFraction >= 0 && lowFraction < highFraction && highFraction <= 1))
    throw std::invalid_argument("steady rate: the window's fractions must satisfy 0 <= low < high <= 1");
  if (!(confidence > 0 && confidence < 1))
    throw std::invalid_argument("steady rate: the confidence must lie in (0, 1)");
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (!std::isfinite(time[i]) || !std::isfinite(mass[i]))
      throw std::invalid_argument("steady rate: sample " + std::to_string(i) + " is not a finite number");
    if (i > 0 && !(time[i] > time[i - 1]))
      throw TimeNotIncreasing(
          i, "the time does not increase (" + number(time[i - 1]) + " s, then " + number(time[i]) + " s)");
  }
  if (time.size() < 3) throw std::invalid_argument("steady rate: needs at least 3 samples");
  SteadyRate r;
  r.confidence = confidence;
  r.initialMass = mass.front();
  r.finalMass = mass.back();
  const double rise = r.finalMass - r.initialMass;
  if (!(rise > 0))
    throw std::invalid_argument("the mass never rises: the last sample (" + number(r.finalMass) +
                                ") is not above the first (" + number(r.initialMass) + ")");
  // The window: from the first sample at or above the low fraction of the rise to the last one
  // at or below the high fraction, so that noise near the ends cannot stretch it.
  const double low = r.initialMass + lowFraction * rise, high = r.initialMass + highFraction * rise;
  std::size_t first = 0;
  while (first < mass.size() && mass[first] < low) ++first;
  std::size_t last = mass.size() - 1;
  while (last > first && mass[last] > high) --last;
  if (first >= mass.size() || last < first + 2)
    throw std::invalid_argument("steady rate: fewer than 3 samples between " + number(lowFraction) + " and " +
                                number(highFraction) + " of the mass's rise (log more often)");
  r.firstSample = first;
  r.lastSample = last;
  r.windowStart = time[first];
  r.windowEnd = time[last];
  const auto n = static_cast<double>(last - first + 1);
  double tMean = 0, mMean = 0;
  for (std::size_t i = first; i <= last; ++i) tMean += time[i] / n, mMean += mass[i] / n;
  double stt = 0, stm = 0, smm = 0;
  for (std::size_t i = first; i <= last; ++i) {
    stt += (time[i] - tMean) * (time[i] - tMean);
    stm += (time[i] - tMean) * (mass[i] - mMean);
    smm += (mass[i] - mMean) * (mass[i] - mMean);
  }
  r.rate = stm / stt;
  // The residuals summed directly: smm − rate·stm cancels to rounding noise on a clean log.
  double sse = 0;
  for (std::size_t i = first; i <= last; ++i) {
    const double e = mass[i] - mMean - r.rate * (time[i] - tMean);
    sse += e * e;
  }
  r.df = last - first - 1;
  r.standardError = std::sqrt(sse / static_cast<double>(r.df) / stt);
  r.r2 = smm > 0 ? 1 - sse / smm : 1;
  const double q = studentTQuantile(1 - (1 - confidence) / 2, static_cast<double>(r.df));
  r.ciLow = r.rate - q * r.standardError;
  r.ciHigh = r.rate + q * r.standardError;
  return r;
}

}  // namespace repose::doe
