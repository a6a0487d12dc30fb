#include "report_uncertainty.h"

#include <string>

#include "parameter_names.h"
#include "report_format.h"

namespace repose::cli {

using nlohmann::json;
using report_format::num;

namespace {

std::string interval(const json& i) {
  return i.is_array() ? num(i[0], "%.2f") + " – " + num(i[1], "%.2f") : std::string("–");
}

std::string halfWidth(const json& i) {
  return i.is_array() ? "± " + num(json(0.5 * (i[1].get<double>() - i[0].get<double>())), "%.2f") : std::string("–");
}

}  // namespace

ReportSection uncertaintySection(const json& report) {
  ReportSection s{"Uncertainty", {}, {}, {}};
  const json& surface = report["surface"];
  const json& u = surface.value("uncertainty", json());
  if (!u.is_object()) {
    s.text.push_back(surface.value("skipped", false)
                         ? "The response surface was skipped, so there is no model to give a prediction interval: "
                           "the verification's spread is the only measure of uncertainty."
                         : "No prediction interval in report.json (written by an older version).");
    return s;
  }
  const std::string level = num(json(100 * u["confidence"].get<double>()), "%.0f") + " %";
  const json& c = u["chosen"];
  const json& factors = surface["analysis"]["factors"];
  s.lead.push_back("From the quadratic model of the response surface (" + u["df"].dump() +
                   " residual degrees of freedom, t quantiles): the confidence interval is that of the mean angle "
                   "at a point, the prediction interval that of a new run there (or of the mean of the "
                   "verification's " +
                   c["repeats"].dump() + " runs).");
  ReportTable chosen{"Prediction at the chosen point (" + level + ")",
                     {"", "predicted [deg]", "SE [deg]", level + " interval [deg]"},
                     {}};
  chosen.rows.push_back(
      {"mean angle there", num(c["predicted_deg"], "%.3f"), num(c["se_mean_deg"], "%.3f"), interval(c["ci_deg"])});
  chosen.rows.push_back(
      {"one new run", num(c["predicted_deg"], "%.3f"), num(c["se_run_deg"], "%.3f"), interval(c["pi_run_deg"])});
  chosen.rows.push_back({"mean of " + c["repeats"].dump() + " new runs", num(c["predicted_deg"], "%.3f"),
                         num(c["se_mean_of_repeats_deg"], "%.3f"), interval(c["pi_mean_of_repeats_deg"])});
  s.tables.push_back(chosen);

  ReportTable alt{"Alternatives along the target curve (every point predicts the target)", {"point"}, {}};
  for (const auto& f : factors) alt.header.push_back(factorColumn(report["factors"], f["name"]));
  alt.header.insert(alt.header.end(), {"predicted [deg]", "SE of the mean [deg]", level + " PI of one run [deg]"});
  int i = 1;
  for (const auto& a : u["alternatives"]) {
    std::vector<std::string> row{std::to_string(i++)};
    for (const auto& x : a["point"]) row.push_back(num(x, "%.4g"));
    row.insert(row.end(), {num(a["predicted_deg"], "%.2f"), num(a["se_mean_deg"], "%.3f"), halfWidth(a["pi_run_deg"])});
    alt.rows.push_back(row);
  }
  s.tables.push_back(alt);
  s.text.push_back(
      "Any point of the target curve fits the target as well as the chosen one (the rule picks the one nearest the "
      "design's centre, or the config's solve/closest_to); the SE grows towards the box's edges. The curve itself is "
      "report.json surface/target_curve (" +
      std::to_string(surface.value("target_curve", json::array()).size()) + " points).");
  return s;
}

}  // namespace repose::cli
