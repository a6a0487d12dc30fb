#include "report_summary.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "parameter_names.h"
#include "report_format.h"
#include "report_strategy.h"

namespace repose::cli {

using nlohmann::json;
using report_format::num;
using report_format::pValue;

namespace {

// "p = 0.0173", or "p < 0.0001" where pValue gives a bound.
std::string pIs(const json& p) {
  const std::string v = pValue(p);
  return v.rfind("<", 0) == 0 ? "p " + v : "p = " + v;
}

bool contains(const json& names, const std::string& name) {
  return std::any_of(names.begin(), names.end(), [&](const json& n) { return n == name; });
}

// The screening ANOVA's p for a factor's main effect (null when not screened).
json screeningP(const json& report, const std::string& name) {
  const json s = report.value("screening", json::object());
  if (!s.contains("analysis")) return json();
  for (const auto& row : s["analysis"]["anova"])
    if (row["source"] == name) return row["p"];
  return json();
}

// Why a factor has its value: calibrated (significant, then solved or given), or held.
std::string howSet(const json& report, const json& factor, double value) {
  const std::string name = factor["name"];
  if (isSequentialReport(report)) {
    if (contains(calibratedFactorNames(report), name))
      return "calibrated: searched by the sequential strategy, the point whose expected error to the target is "
             "least";
    return "held at the centre of its range " + num(factor["low"]) + "–" + num(factor["high"]) +
           ": not among /sequential/factors";
  }
  const json& s = report["screening"];
  const bool screened = !s.value("skipped", false);
  const std::string alpha = screened ? num(s["alpha"]) : "";
  if (contains(s.value("significant", json::array()), name)) {
    std::string why =
        screened ? "calibrated: significant in screening (" + pIs(screeningP(report, name)) + " < α " + alpha + ")"
                 : "calibrated: named significant in the config (screening skipped)";
    why += report["surface"].value("skipped", false) ? "; value given as the verification point"
                                                     : "; solved on the response surface";
    const json rounds = report["verification"].value("rounds", json::array());
    if (rounds.size() > 1) why += ", moved by " + std::to_string(rounds.size() - 1) + " verification round(s)";
    return why;
  }
  const double centre = 0.5 * (factor["low"].get<double>() + factor["high"].get<double>());
  const std::string range = num(factor["low"]) + "–" + num(factor["high"]);
  if (std::abs(value - centre) > 1e-12 * std::max(1.0, std::abs(centre)))
    return "not calibrated: set by the config's verification point (range " + range + ")";
  return "held at the centre of its range " + range + ": " +
         (screened ? "not significant in screening (" + pIs(screeningP(report, name)) + " ≥ α " + alpha + ")"
                   : "not among the significant factors the config names");
}

ReportTable calibratedTable(const json& report) {
  ReportTable t{"Calibrated values (as Table 13)", {"parameter", "key", "value", "unit", "how it was set"}, {}};
  // Calibrated first, then the ones held.
  for (const bool calibrated : {true, false})
    for (const auto& f : report["factors"]) {
      const std::string key = f["key"];
      const bool significant = contains(calibratedFactorNames(report), f["name"]);
      if (significant != calibrated || !report["calibrated"].contains(key)) continue;
      const double value = report["calibrated"][key];
      const auto p = parameterName(key);
      t.rows.push_back(
          {f["name"].get<std::string>() + ": " + p.name, key, num(value, "%.4g"), p.unit, howSet(report, f, value)});
    }
  return t;
}

std::string responseWords(const std::string& response) {
  return response == "image" ? "the image angle (the rendered heap measured by the photo pipeline, mean of its views)"
                             : "the geometric angle (fitted to the heap's surface seeds)";
}

// "20.27 ± 1.41°" over the verification runs' `key` angle; empty when any run lacks it.
struct AngleSample {
  double mean = 0, sd = 0;
  std::size_t n = 0;
};
std::optional<AngleSample> verificationAngles(const json& v, const char* key) {
  std::vector<double> x;
  for (const auto& r : v.value("runs", json::array())) {
    if (!r.value(key, json()).is_number()) return std::nullopt;
    x.push_back(r[key].get<double>());
  }
  if (x.size() < 2) return std::nullopt;
  AngleSample a;
  a.n = x.size();
  for (const double y : x) a.mean += y / static_cast<double>(a.n);
  for (const double y : x) a.sd += (y - a.mean) * (y - a.mean) / static_cast<double>(a.n - 1);
  a.sd = std::sqrt(a.sd);
  return a;
}

void addVerdict(ReportSection& s, const json& report) {
  const json& v = report["verification"];
  if (v.value("skipped", false)) {
    s.lead.push_back("Verification: skipped; the calibrated values are not checked by repeated runs.");
    return;
  }
  const double tolerance = v.value("tolerance_pct", 2.0), error = v["mean_relative_error_pct"];
  const json rounds = v.value("rounds", json::array());
  s.lead.push_back("Verification: " + std::to_string(v["values_deg"].size()) + " runs at the calibrated values give " +
                   num(v["mean_deg"], "%.2f") + " ± " + num(v["sd_deg"], "%.2f") + "°, " +
                   num(v["mean_relative_error_pct"], "%.2f") +
                   " % from the target: " + (error <= tolerance ? "within" : "NOT within") + " the " +
                   num(json(tolerance), "%.3g") + " % tolerance" +
                   (rounds.size() > 1 ? " after " + std::to_string(rounds.size()) + " rounds" : std::string()) +
                   ". F = " + num(v["F"], "%.3g") + " (two-sided p = " + pValue(v["p_F_two_sided"]) +
                   "): the variances " + (v["variance_differs"].get<bool>() ? "differ" : "do not differ") +
                   "; Welch t = " + num(v["t"], "%.3g") + " (" + pIs(v["p_t"]) + "): the means " +
                   (v["mean_differs"].get<bool>() ? "differ" : "do not differ") + " (α = " + num(v["alpha"]) + ").");
  if (error > tolerance)
    s.warnings.push_back("The verified mean misses the target by " + num(v["mean_relative_error_pct"], "%.2f") +
                         " %, more than the " + num(json(tolerance), "%.3g") + " % tolerance.");
  // The other angle of the same heaps, which a reader comparing with photos (or with the paper) needs.
  const std::string response = report.value("response", "geometric");
  const char* otherKey = response == "image" ? "geometric_deg" : "image_deg";
  const std::string other = response == "image" ? "geometric" : "image";
  if (const auto a = verificationAngles(v, otherKey)) {
    const double target = v["target_deg"], otherError = 100 * std::abs(a->mean - target) / target;
    const std::string line = "The " + other + " angle of the same " + std::to_string(a->n) + " heaps is " +
                             num(json(a->mean), "%.2f") + " ± " + num(json(a->sd), "%.2f") + "°, " +
                             num(json(otherError), "%.2f") + " % from the target";
    if (otherError > tolerance)
      s.warnings.push_back(line + ": these values reproduce the target for the " + response +
                           " angle only; do not compare the " + other + " angle with it.");
    else
      s.lead.push_back(line + ": within the tolerance too.");
  }
}

void addPrediction(ReportSection& s, const json& report) {
  if (isSequentialReport(report)) {
    const json& c = report["sequential"]["chosen"];
    s.lead.push_back("The surrogate predicts " + num(c["predicted_deg"], "%.2f") + " ± " + num(c["sd_deg"], "%.2f") +
                     "° (SD of the mean) at the chosen point, within the tolerance with probability " +
                     num(c["probability"], "%.3f") +
                     "; every setting in the band of the Sequential search section "
                     "is as consistent with the target.");
    return;
  }
  const json& u = report["surface"].value("uncertainty", json());
  if (!u.is_object()) return;
  const json& c = u["chosen"];
  const auto interval = [](const json& i) {
    return i.is_array() ? num(i[0], "%.2f") + "–" + num(i[1], "%.2f") + "°" : std::string("–");
  };
  std::string line = "The response surface predicts " + num(c["predicted_deg"], "%.2f") + "° at its chosen point (" +
                     num(json(100 * u["confidence"].get<double>()), "%.0f") + " % prediction interval of one run " +
                     interval(c["pi_run_deg"]) + ", of the mean of " + c["repeats"].dump() + " runs " +
                     interval(c["pi_mean_of_repeats_deg"]) + ")";
  const json& v = report["verification"];
  const json& pi = c["pi_mean_of_repeats_deg"];
  if (!v.value("skipped", false) && pi.is_array() && v.value("rounds", json::array()).size() <= 1) {
    const double m = v["mean_deg"];
    line += m >= pi[0].get<double>() && m <= pi[1].get<double>() ? "; the verified mean lies inside it"
                                                                 : "; the verified mean lies OUTSIDE it";
  }
  s.lead.push_back(line + ". Other points on the target curve: see Uncertainty.");
}

}  // namespace

ReportSection summarySection(const json& report) {
  ReportSection s{"Summary", {}, {}, {}};
  const json& t = report["target"];
  std::string target = "Calibrated for " + responseWords(report.value("response", "geometric")) + " against " +
                       num(t["mean_deg"], "%.3f") + " ± " + num(t["sd_deg"], "%.3f") + "° (n = " + t["n"].dump() +
                       (t.contains("photos") ? ", measured from photos" : "") + ")";
  if (t.value("note", json()).is_string()) target += "; target note: " + t["note"].get<std::string>();
  s.lead.push_back(target + ".");
  addVerdict(s, report);
  addPrediction(s, report);
  s.tables.push_back(calibratedTable(report));
  s.text.push_back("Frictions and the coefficient of restitution are dimensionless (unit –).");
  const json& failed = report.value("failed_runs", json::array());
  s.text.push_back(failed.empty() ? "Failed runs: none."
                                  : "Failed runs: " + std::to_string(failed.size()) +
                                        ", left out of the analysis (see Provenance and cost, and report.json "
                                        "failed_runs).");
  s.text.push_back("Ready to use: repose simulate calibrated.json (in this folder).");
  return s;
}

ReportSection factorSection(const json& report) {
  ReportSection s{"Factors", {}, {}, {}};
  ReportTable t{"Factors and their levels (screening box)",
                {"factor", "physical meaning", "key", "unit", "low (−1)", "centre (0)", "high (+1)"},
                {}};
  for (const auto& f : report["factors"]) {
    const auto p = parameterName(f["key"].get<std::string>());
    t.rows.push_back({f["name"], p.name, f["key"], p.unit, num(f["low"]),
                      num(json(0.5 * (f["low"].get<double>() + f["high"].get<double>()))), num(f["high"])});
  }
  s.tables.push_back(t);
  const json surface = report.value("surface", json::object());
  if (surface.contains("analysis")) {
    ReportTable box{"Response-surface box (coded levels of its design)",
                    {"factor", "physical meaning", "low (−1)", "centre (0)", "high (+1)"},
                    {}};
    for (const auto& f : surface["analysis"]["factors"]) {
      const std::string name = f["name"];
      std::string meaning = name;
      for (const auto& g : report["factors"])
        if (g["name"] == name) meaning = parameterName(g["key"].get<std::string>()).name;
      box.rows.push_back({name, meaning, num(f["low"]),
                          num(json(0.5 * (f["low"].get<double>() + f["high"].get<double>()))), num(f["high"])});
    }
    s.tables.push_back(box);
  }
  s.text.push_back(
      "The tables below name each factor by its letter and meaning; a unit in brackets where it has one (frictions "
      "and the coefficient of restitution are dimensionless). Coded level −1 is the low, +1 the high value.");
  return s;
}

}  // namespace repose::cli
