#include "report_diagnostics.h"

#include <algorithm>
#include <string>
#include <vector>

#include "report_plot.h"
#include "repose/doe/stats_distributions.h"

namespace repose::cli {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct Residuals {
  std::vector<double> fitted, residual;
};

Residuals residualsOf(const json& stage) {
  Residuals r;
  const json& d = stage.value("residuals", json());
  if (!d.is_object()) return r;
  for (std::size_t i = 0; i < d["fitted"].size() && i < d["residuals"].size(); ++i)
    if (d["fitted"][i].is_number() && d["residuals"][i].is_number())
      r.fitted.push_back(d["fitted"][i]), r.residual.push_back(d["residuals"][i]);
  return r;
}

// Residuals against their normal scores (Blom: Φ⁻¹((i − 3/8)/(n + 1/4))), with the line of a
// normal distribution of the residuals' own SD: points off it are the runs the model misses.
std::string normalPlot(const Residuals& r, double sd) {
  std::vector<double> sorted = r.residual;
  std::sort(sorted.begin(), sorted.end());
  const auto n = static_cast<double>(sorted.size());
  std::vector<std::vector<double>> rows;
  for (std::size_t i = 0; i < sorted.size(); ++i)
    rows.push_back({sorted[i], doe::normalQuantile((static_cast<double>(i + 1) - 0.375) / (n + 0.25))});
  return gnuplotDataBlock("r", rows) +
         "set xlabel 'residual [deg]'\nset ylabel 'normal score (Blom)'\nset grid\nset key top left\n"
         "plot $r using 1:2 with points pt 7 lc rgb '#3b6ea8' title 'runs', (x/" +
         std::to_string(sd) + ") with lines dt 2 lc rgb '#c0392b' title 'normal, residual SD'\n";
}

std::string residualsPlot(const Residuals& r) {
  std::vector<std::vector<double>> rows;
  for (std::size_t i = 0; i < r.fitted.size(); ++i) rows.push_back({r.fitted[i], r.residual[i]});
  return gnuplotDataBlock("r", rows) +
         "set xlabel 'predicted angle [deg]'\nset ylabel 'residual [deg]'\nset grid\nunset key\n"
         "plot $r using 1:2 with points pt 7 lc rgb '#3b6ea8', 0 with lines lc rgb '#c0392b'\n";
}

std::string predictedPlot(const Residuals& r) {
  std::vector<std::vector<double>> rows;
  double lo = 1e300, hi = -1e300;
  for (std::size_t i = 0; i < r.fitted.size(); ++i) {
    const double actual = r.fitted[i] + r.residual[i];
    rows.push_back({actual, r.fitted[i]});
    lo = std::min({lo, actual, r.fitted[i]}), hi = std::max({hi, actual, r.fitted[i]});
  }
  const double pad = 0.05 * (hi - lo + 1e-9);
  // Built by appending: GCC 12 warns falsely (-Wrestrict) on "[" + string.
  std::string range = "[";
  range += std::to_string(lo - pad);
  range += ':';
  range += std::to_string(hi + pad);
  range += ']';
  return gnuplotDataBlock("r", rows) + "set xrange " + range + "\nset yrange " + range +
         "\nset xlabel 'actual angle [deg]'\nset ylabel 'predicted angle [deg]'\nset grid\nunset key\nset size "
         "square\nplot $r using 1:2 with points pt 7 lc rgb '#3b6ea8', x with lines lc rgb '#c0392b'\n";
}

void addStage(ReportSection& s, const std::string& stage, const std::string& model, json& report,
              const fs::path& plots) {
  const Residuals r = residualsOf(report[stage]);
  if (r.residual.size() < 3) return;
  const json& sd = report[stage]["analysis"]["fit"]["residual_sd"];
  if (sd.is_number() && sd.get<double>() > 0)
    addPlot(s, model + ": normal probability plot of the residuals", normalPlot(r, sd.get<double>()),
            plots / (stage + "-normal.png"), report, 560, 440);
  addPlot(s, model + ": residuals against predicted", residualsPlot(r), plots / (stage + "-residuals.png"), report, 560,
          440);
  addPlot(s, model + ": predicted against actual", predictedPlot(r), plots / (stage + "-predicted.png"), report, 560,
          440);
}

}  // namespace

ReportSection diagnosticsSection(json& report, const fs::path& plots) {
  ReportSection s{"Model diagnostics", {}, {}, {}};
  s.gallery = true;
  s.lead.push_back(
      "Residuals of each run (replicate fills separately) against the fitted model: on the normal plot they should "
      "follow the line, against the prediction they should scatter evenly about zero without a funnel or a curve, "
      "and predicted against actual should follow the diagonal.");
  addStage(s, "surface", "Response surface (quadratic)", report, plots);
  addStage(s, "screening", "Screening (first order)", report, plots);
  if (s.images.empty() && s.text.empty()) s.text.push_back("No fitted model with residuals to show.");
  return s;
}

}  // namespace repose::cli
