#include "calibration_uncertainty.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "calibration_band.h"
#include "doe_json.h"
#include "repose/doe/prediction.h"
#include "repose/doe/stats_distributions.h"

namespace repose::cli {

using nlohmann::json;

namespace {

constexpr double kConfidence = 0.95;

json interval(double low, double high) {
  return std::isfinite(low) && std::isfinite(high) ? json::array({low, high}) : json();
}

// Indices of up to `count` points of `curve` spread evenly by their length along it in coded
// units (the factors' half-widths), its first and last point included.
std::vector<std::size_t> spreadAlong(const std::vector<std::vector<double>>& curve,
                                     const std::vector<doe::Factor>& factors, std::size_t count) {
  if (curve.size() <= count) {
    std::vector<std::size_t> all(curve.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    return all;
  }
  std::vector<double> along{0};
  for (std::size_t i = 1; i < curve.size(); ++i) {
    double d2 = 0;
    for (std::size_t k = 0; k < factors.size() && k < curve[i].size(); ++k) {
      const double d = (curve[i][k] - curve[i - 1][k]) / factors[k].halfWidth();
      d2 += d * d;
    }
    along.push_back(along.back() + std::sqrt(d2));
  }
  std::vector<std::size_t> picked;
  std::size_t at = 0;
  for (std::size_t j = 0; j < count; ++j) {
    const double want = along.back() * static_cast<double>(j) / static_cast<double>(count - 1);
    while (at + 1 < along.size() && along[at + 1] <= want) ++at;
    const std::size_t best = at + 1 < along.size() && along[at + 1] - want < want - along[at] ? at + 1 : at;
    if (picked.empty() || picked.back() != best) picked.push_back(best);
  }
  return picked;
}

}  // namespace

json surfaceUncertaintyJson(const SurfaceAnalysis& s, std::size_t repeats, std::size_t count) {
  const auto& a = s.analysis;
  const auto one = doe::predictWithIntervals(a, s.chosen, kConfidence, 1);
  const auto mean = doe::predictWithIntervals(a, s.chosen, kConfidence, std::max<std::size_t>(repeats, 1));
  json j = {{"confidence", kConfidence},
            {"df", one.df},
            {"chosen",
             {{"point", s.chosen},
              {"predicted_deg", one.mean},
              {"se_mean_deg", jsonNumber(one.seMean)},
              {"ci_deg", interval(one.ciLow, one.ciHigh)},
              {"se_run_deg", jsonNumber(one.sePrediction)},
              {"pi_run_deg", interval(one.piLow, one.piHigh)},
              {"repeats", mean.observations},
              {"se_mean_of_repeats_deg", jsonNumber(mean.sePrediction)},
              {"pi_mean_of_repeats_deg", interval(mean.piLow, mean.piHigh)}}},
            {"alternatives", json::array()}};
  for (const auto i : spreadAlong(s.curve, a.factors, count)) {
    if (s.curve[i].size() != a.factors.size()) continue;
    const auto p = doe::predictWithIntervals(a, s.curve[i], kConfidence, 1);
    j["alternatives"].push_back({{"point", s.curve[i]},
                                 {"predicted_deg", p.mean},
                                 {"se_mean_deg", jsonNumber(p.seMean)},
                                 {"pi_run_deg", interval(p.piLow, p.piHigh)}});
  }
  return j;
}

json residualsJson(const doe::Analysis& a) {
  return {{"fitted", a.fitted}, {"residuals", a.residuals}};
}

json surfaceBandJson(const SurfaceAnalysis& s, double target, double targetSe) {
  const auto& a = s.analysis;
  const auto atChosen = doe::predictWithIntervals(a, s.chosen, kConfidence, 1);
  if (atChosen.df == 0 || !std::isfinite(atChosen.seMean)) return json();
  std::vector<std::size_t> plane{0};
  if (a.factors.size() > 1) plane.push_back(1);
  const BandPredictor predict = [&](const std::vector<double>& point) {
    const auto p = doe::predictWithIntervals(a, point, kConfidence, 1);
    return BandPrediction{p.mean, p.seMean};
  };
  const BandRule rule{target, targetSe,
                      doe::studentTQuantile(1 - (1 - kConfidence) / 2, static_cast<double>(atChosen.df)), kConfidence};
  return bandJson(a.factors, plane, s.chosen, predict, rule);
}

}  // namespace repose::cli
