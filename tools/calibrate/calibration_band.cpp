#include "calibration_band.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace repose::cli {

using nlohmann::json;

json bandJson(const std::vector<doe::Factor>& box, const std::vector<std::size_t>& plane,
              const std::vector<double>& chosen, const BandPredictor& predict, const BandRule& rule, std::size_t grid) {
  if (plane.empty() || plane.size() > 2 || grid < 2 || chosen.size() != box.size())
    throw std::logic_error("band: a plane of one or two of the box's factors, a grid of at least 2");
  auto level = [&](std::size_t factor, std::size_t i) {
    const auto& f = box[plane[factor]];
    return f.low + (f.high - f.low) * static_cast<double>(i) / static_cast<double>(grid - 1);
  };
  json names = json::array(), fixed = json::object(), axes = json::array();
  for (std::size_t k = 0; k < plane.size(); ++k) {
    names.push_back(box[plane[k]].name);
    json a = json::array();
    for (std::size_t i = 0; i < grid; ++i) a.push_back(level(k, i));
    axes.push_back(a);
  }
  for (std::size_t i = 0; i < box.size(); ++i)
    if (std::find(plane.begin(), plane.end(), i) == plane.end()) fixed[box[i].name] = chosen[i];
  const std::size_t rows = plane.size() > 1 ? grid : 1;
  json mean = json::array(), sd = json::array(), inBand = json::array(), points = json::array();
  for (std::size_t iy = 0; iy < rows; ++iy) {
    json meanRow = json::array(), sdRow = json::array(), bandRow = json::array();
    for (std::size_t ix = 0; ix < grid; ++ix) {
      std::vector<double> p = chosen;
      p[plane[0]] = level(0, ix);
      if (plane.size() > 1) p[plane[1]] = level(1, iy);
      const BandPrediction m = predict(p);
      const bool in = std::abs(m.mean - rule.target) <= rule.quantile * std::hypot(m.sd, rule.targetSe);
      meanRow.push_back(m.mean);
      sdRow.push_back(m.sd);
      bandRow.push_back(in);
      if (in) {
        json point = json::array();
        for (const auto k : plane) point.push_back(p[k]);
        points.push_back(point);
      }
    }
    mean.push_back(meanRow);
    sd.push_back(sdRow);
    inBand.push_back(bandRow);
  }
  return {{"plane", names},
          {"fixed", fixed},
          {"axes", axes},
          {"mean_deg", mean},
          {"sd_deg", sd},
          {"in_band", inBand},
          {"points", points},
          {"confidence", rule.confidence},
          {"quantile", rule.quantile}};
}

}  // namespace repose::cli
