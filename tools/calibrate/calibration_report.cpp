#include "calibration_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "atomic_file.h"
#include "calibration_gallery.h"
#include "gnuplot.h"
#include "parameter_names.h"
#include "report_band.h"
#include "report_design_table.h"
#include "report_diagnostics.h"
#include "report_format.h"
#include "report_material.h"
#include "report_plot.h"
#include "report_provenance.h"
#include "report_section.h"
#include "report_sequential.h"
#include "report_strategy.h"
#include "report_summary.h"
#include "report_uncertainty.h"
#include "report_writer.h"

namespace repose::cli {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using Table = ReportTable;
using Section = ReportSection;

using report_format::num;
using report_format::pValue;

// Design-Expert's level for the surface's ANOVA labels (the screening has its own alpha).
constexpr double kSurfaceAlpha = 0.05;

// Design-Expert's ANOVA, each tested source labelled significant or not at `alpha` (for the lack
// of fit, significant is the bad news).
Table anovaTable(const std::string& title, const json& analysis, double alpha, const json& factors) {
  Table t{title, {"source", "sum of squares", "df", "mean square", "F", "p", "at α = " + num(json(alpha))}, {}};
  for (const auto& r : analysis["anova"]) {
    const std::string verdict =
        r["p"].is_number() ? (r["p"].get<double>() < alpha ? "significant" : "not significant") : "";
    t.rows.push_back({factorColumn(factors, r["source"]), num(r["ss"]), std::to_string(r["df"].get<int>()),
                      num(r["ms"]), num(r["F"]), pValue(r["p"]), verdict});
  }
  return t;
}

Table fitTable(const json& analysis) {
  const json& f = analysis["fit"];
  return {"Fit statistics",
          {"R²", "adjusted R²", "predicted R²", "CV %", "adequate precision", "residual SD [deg]"},
          {{num(f["r2"]), num(f["r2_adj"]), num(f["r2_pred"]), num(f["cv_pct"]), num(f["adeq_precision"]),
            num(f["residual_sd"])}}};
}

std::string equation(const json& coefficients) {
  std::string e = "angle =";
  bool first = true;
  for (const auto& c : coefficients) {
    const double b = c["estimate"].is_number() ? c["estimate"].get<double>() : 0.0;
    char buf[64];
    std::snprintf(buf, sizeof buf, first ? " %.5g" : (b < 0 ? " − %.5g" : " + %.5g"), first ? b : std::abs(b));
    e += buf;
    if (c["term"] != "Intercept") e += "·" + c["term"].get<std::string>();
    first = false;
  }
  return e;
}

// A text column of a data block: double-quoted, and data only (gnuplot expands nothing inside
// a data block), so only a line break, which would end the row, or a quote needs replacing.
std::string dataLabel(std::string text) {
  for (char& c : text)
    if (c == '"' || c == '\n' || c == '\r') c = c == '"' ? '\'' : ' ';
  return '"' + text + '"';
}

std::string dataBlock(const std::string& name, const std::vector<std::vector<double>>& rows) {
  return gnuplotDataBlock(name, rows);
}

void plot(Section& section, const std::string& caption, const std::string& script, const fs::path& png, json& report) {
  addPlot(section, caption, script, png, report);
}

// "B, D" with their meanings: "B (seed–seed rolling friction), D (seed–steel rolling friction)".
std::string namedFactors(const json& names, const json& factors) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + factorColumn(factors, n.get<std::string>());
  return s.empty() ? "none" : s;
}

Section screeningSection(const json& s, const fs::path& plots, json& report) {
  const json& factors = report["factors"];
  Section sec{"Screening (Plackett–Burman)", {}, {}, {}};
  if (s.value("skipped", false)) {
    sec.text.push_back("Skipped; significant factors given: " + namedFactors(s["significant"], factors) + ".");
    return sec;
  }
  sec.tables.push_back(designTable("Design and responses (as Table 8)", s["design"], factors));
  sec.tables.push_back(anovaTable("ANOVA (as Table 9)", s["analysis"], s["alpha"].get<double>(), factors));
  Table effects{"Standardized effects", {"term", "standardized effect", "contribution %"}, {}};
  std::vector<std::pair<double, std::string>> bars;
  for (const auto& e : s["analysis"]["effects"]) {
    effects.rows.push_back({factorColumn(factors, e["term"]), num(e["effect"]), num(e["contribution_pct"], "%.2f")});
    if (e["effect"].is_number()) bars.emplace_back(e["effect"].get<double>(), e["term"].get<std::string>());
  }
  sec.tables.push_back(effects);
  sec.text.push_back("Significant at α = " + num(s["alpha"]) + ": " + namedFactors(s["significant"], factors) + ".");
  std::sort(bars.begin(), bars.end(), [](auto& a, auto& b) { return std::abs(a.first) > std::abs(b.first); });
  std::ostringstream d;
  d << "$effects << EOD\n";
  for (std::size_t i = 0; i < bars.size(); ++i)
    d << i << ' ' << std::abs(bars[i].first) << ' ' << dataLabel(bars[i].second + (bars[i].first < 0 ? " (−)" : " (+)"))
      << '\n';
  d << "EOD\n";
  plot(sec, "Pareto chart of the standardized effects (|effect|, sign in brackets)",
       d.str() +
           "set style fill solid 0.7\nset boxwidth 0.6\nset ylabel 'standardized effect |2·b| [deg]'\n"
           "set yrange [0:*]\nset grid y\nunset key\nset title 'Pareto chart of standardized effects'\n"
           "plot $effects using 1:2:xtic(3) with boxes lc rgb '#3b6ea8'\n",
       plots / "pareto.png", report);
  return sec;
}

Section ascentSection(const json& a, double target, const fs::path& plots, json& report) {
  const json& factors = report["factors"];
  Section sec{"Steepest ascent", {}, {}, {}};
  if (a.value("skipped", false)) {
    sec.text.push_back("Skipped; the response-surface ranges were given.");
    return sec;
  }
  Table t = designTable("Steepest-ascent path (as Table 10)", a["design"], factors, "step");
  t.header.push_back("relative error %");
  std::vector<std::vector<double>> rows;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    t.rows[i].push_back(num(a["relative_error_pct"][i], "%.2f"));
    rows.push_back({static_cast<double>(i + 1), a["design"]["runs"][i]["y"].get<double>()});
  }
  sec.tables.push_back(t);
  sec.text.push_back("Best step: " + a["best_step"].dump() + " (smallest relative error to the target).");
  char tl[64];
  std::snprintf(tl, sizeof tl, "%.6g", target);
  plot(sec, "Steepest-ascent curve with the target",
       dataBlock("path", rows) +
           "set xlabel 'step'\nset ylabel 'repose angle [deg]'\nset grid\nset key top left\n"
           "set xtics 1\nplot $path using 1:2 with linespoints pt 7 lw 2 title 'simulated', " +
           tl + " with lines dt 2 lw 2 lc rgb '#c0392b' title 'target'\n",
       plots / "ascent.png", report);
  return sec;
}

// One factor: the fitted parabola over the design's range, the runs, the target and the choice.
void oneFactorSurfacePlot(Section& sec, const json& s, const std::string& tl, const fs::path& plots, json& report) {
  const auto& factors = s["design"]["factors"];
  std::vector<std::vector<double>> runs, fitted;
  double lo = 1e300, hi = -1e300;
  for (const auto& r : s["design"]["runs"]) {
    runs.push_back({r["x"][0].get<double>(), r["y"].get<double>()});
    lo = std::min(lo, runs.back()[0]), hi = std::max(hi, runs.back()[0]);
  }
  for (int i = 0; i <= 100; ++i) {
    const double x = lo + (hi - lo) * i / 100;
    double y = 0;
    for (const auto& c : s["analysis"]["coefficients_actual"]) {
      const std::string t = c["term"];
      const double b = c["estimate"].is_number() ? c["estimate"].get<double>() : 0.0;
      y += b * (t == "Intercept" ? 1 : t.find("^2") != std::string::npos ? x * x : x);
    }
    fitted.push_back({x, y});
  }
  const std::vector<std::vector<double>> pick{{s["chosen"][0].get<double>(), s["predicted_deg"].get<double>()}};
  plot(sec, "Fitted response with the target and the chosen point",
       dataBlock("fit", fitted) + dataBlock("runs", runs) + dataBlock("chosen", pick) + "set xlabel " +
           gnuplotQuote(factorColumn(report["factors"], factors[0].get<std::string>())) +
           "\nset ylabel 'repose angle [deg]'\nset grid\nset key top left\n"
           "plot $fit using 1:2 with lines lw 2 title 'quadratic fit', $runs using 1:2 with points pt 6 ps 1.5 "
           "title 'design runs', " +
           tl +
           " with lines dt 2 lw 2 lc rgb '#c0392b' title 'target', $chosen using "
           "1:2 with points pt 7 ps 2.5 lc rgb '#2ecc71' title 'chosen'\n",
       plots / "surface.png", report);
}

// Two or more factors: the target curve, the runs and the choice over the first two factors, on the
// fitted surface's contours where there are exactly two.
void twoFactorSurfacePlot(Section& sec, const json& s, const std::string& tl, const fs::path& plots, json& report) {
  const auto& factors = s["design"]["factors"];
  // The fitted surface on a grid over the design's box, from the actual-unit coefficients.
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for (const auto& r : s["design"]["runs"])
    for (int k = 0; k < 2; ++k)
      lo[k] = std::min(lo[k], r["x"][k].get<double>()), hi[k] = std::max(hi[k], r["x"][k].get<double>());
  std::vector<std::vector<double>> grid, curve, design;
  const auto& coef = s["analysis"]["coefficients_actual"];
  auto predict = [&](double a, double b) {
    // Terms are named Intercept, A, B, AB, A^2, B^2 over the first two factors (others at centre are folded in).
    double y = 0;
    for (const auto& c : coef) {
      const std::string t = c["term"];
      const double e = c["estimate"].is_number() ? c["estimate"].get<double>() : 0.0;
      const std::string fa = factors[0], fb = factors[1];
      double v = 1;
      if (t == "Intercept")
        v = 1;
      else if (t == fa)
        v = a;
      else if (t == fb)
        v = b;
      else if (t == fa + fb || t == fa + "*" + fb)  // compact names for one-letter factors (terms.h)
        v = a * b;
      else if (t == fa + "^2")
        v = a * a;
      else if (t == fb + "^2")
        v = b * b;
      else
        continue;
      y += e * v;
    }
    return y;
  };
  if (factors.size() == 2) {
    const int n = 60;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) {
        const double a = lo[0] + (hi[0] - lo[0]) * i / n, b = lo[1] + (hi[1] - lo[1]) * j / n;
        grid.push_back({a, b, predict(a, b)});
      }
  }
  for (const auto& p : s["target_curve"]) curve.push_back({p[0].get<double>(), p[1].get<double>()});
  for (const auto& r : s["design"]["runs"]) design.push_back({r["x"][0].get<double>(), r["x"][1].get<double>()});
  const std::vector<std::vector<double>> pick{{s["chosen"][0].get<double>(), s["chosen"][1].get<double>()}};
  std::string script = dataBlock("curve", curve) + dataBlock("design", design) + dataBlock("chosen", pick) +
                       "set xlabel " + gnuplotQuote(factorColumn(report["factors"], factors[0].get<std::string>())) +
                       "\nset ylabel " + gnuplotQuote(factorColumn(report["factors"], factors[1].get<std::string>())) +
                       "\nset key outside bottom center horizontal\n"
                       "set cblabel 'predicted angle [deg]'\nset palette rgbformulae 33,13,10\n";
  if (!grid.empty()) {
    script += dataBlock("grid", grid) + "set xrange [" + std::to_string(lo[0]) + ":" + std::to_string(hi[0]) +
              "]\nset yrange [" + std::to_string(lo[1]) + ":" + std::to_string(hi[1]) + "]\n" +
              "set contour base\nset cntrparam levels 8\nunset surface\nset table $contours\n"
              "splot $grid using 1:2:3 with lines\nunset table\nunset contour\n"
              "plot $grid using 1:2:3 with image notitle, $contours using 1:2 with lines lc rgb '#444444' dt 3 "
              "title 'contours', ";
  } else {
    script += "plot ";
  }
  script += "$curve using 1:2 with lines lw 3 lc rgb '#c0392b' title 'target " + tl +
            "°', $design using 1:2 with points pt 6 ps 1.5 lc rgb 'black' title 'design runs', "
            "$chosen using 1:2 with points pt 7 ps 2.5 lc rgb '#2ecc71' title 'chosen'\n";
  plot(sec, "Response surface (first two factors) with the target contour and the chosen point", script,
       plots / "surface.png", report);
}

// The quadratic's band of settings consistent with the target, drawn as the sequential
// strategy's is, so that the two answers compare as sets.
void surfaceBandPlot(Section& sec, const json& s, double target, const fs::path& plots, json& report) {
  const json band = s.value("band", json());
  if (!band.is_object()) return;
  const std::size_t k = band["plane"].size();
  std::vector<std::vector<double>> runs;
  for (const auto& r : s["design"]["runs"]) {
    std::vector<double> row;
    for (std::size_t i = 0; i < k; ++i) row.push_back(r["x"][i].get<double>());
    row.push_back(r["y"].get<double>());
    runs.push_back(row);
  }
  std::vector<double> chosen;
  for (std::size_t i = 0; i < k; ++i) chosen.push_back(s["chosen"][i].get<double>());
  addBandPlot(sec, band, runs, chosen, s["predicted_deg"], report["factors"], target, plots / "surface_band.png",
              report,
              "The band of settings consistent with the target by the quadratic's " +
                  num(json(100 * band["confidence"].get<double>()), "%.0f") +
                  " % confidence interval of the mean (green), its target contour, the runs and the chosen point");
  const std::string fixed = bandFixedFactors(band);
  sec.text.push_back(
      "The band (report.json: surface/band) holds the settings whose predicted mean is within t·√(SE² + "
      "SE of the target²) of the target: the same rule as the sequential strategy's, with Student's "
      "t on the fit's residual degrees of freedom" +
      (fixed.empty() ? std::string(".") : "; the plane's other factors at the chosen " + fixed + "."));
}

// The solve rule in words: "the target-curve point nearest the design's centre" or nearest given values.
std::string ruleWords(const json& rule, const json& factors) {
  const json& closest = rule.value("closest_to", json::object());
  if (closest.empty()) return "the point of the target curve nearest the design's centre, in coded units";
  std::string given;
  for (auto it = closest.begin(); it != closest.end(); ++it)
    given += (given.empty() ? "" : ", ") + factorColumn(factors, it.key()) + " = " + num(it.value());
  return "the point of the target curve nearest " + given + " (solve/closest_to), in coded units";
}

Section surfaceSection(const json& s, double target, const fs::path& plots, json& report) {
  Section sec{"Response surface", {}, {}, {}};
  if (s.value("skipped", false)) {
    sec.text.push_back("Skipped; the verification point was given.");
    return sec;
  }
  sec.tables.push_back(designTable("Design and responses (as Table 11)", s["design"], report["factors"]));
  sec.tables.push_back(
      anovaTable("ANOVA of the quadratic model (as Table 12)", s["analysis"], kSurfaceAlpha, report["factors"]));
  sec.tables.push_back(fitTable(s["analysis"]));
  sec.text.push_back("Coded units: " + equation(s["analysis"]["coefficients"]));
  sec.text.push_back("Actual units: " + equation(s["analysis"]["coefficients_actual"]));
  Table chosen{"Chosen point (" + ruleWords(s["rule"], report["factors"]) + ")", {}, {{}}};
  for (std::size_t i = 0; i < s["chosen"].size(); ++i) {
    chosen.header.push_back(factorColumn(report["factors"], s["design"]["factors"][i]));
    chosen.rows[0].push_back(num(s["chosen"][i]));
  }
  chosen.header.push_back("predicted angle [deg]");
  chosen.rows[0].push_back(num(s["predicted_deg"], "%.3f"));
  sec.tables.push_back(chosen);
  sec.text.push_back(std::to_string(s["target_curve"].size()) +
                     " points on the target curve (report.json: surface/target_curve).");
  char tl[64];
  std::snprintf(tl, sizeof tl, "%.4g", target);
  if (s["design"]["factors"].size() == 1)
    oneFactorSurfacePlot(sec, s, tl, plots, report);
  else
    twoFactorSurfacePlot(sec, s, tl, plots, report);
  surfaceBandPlot(sec, s, target, plots, report);
  return sec;
}

Section verificationSection(const json& v, const fs::path& plots, json& report) {
  Section sec{"Verification", {}, {}, {}};
  if (v.value("skipped", false)) {
    sec.text.push_back("Skipped.");
    return sec;
  }
  const json rounds = v.value("rounds", json::array());
  if (rounds.size() > 1) {
    std::string factorNames;  // the point holds every factor, in the config's order
    for (const auto& f : report["factors"])
      factorNames += (factorNames.empty() ? "" : ", ") + f["name"].get<std::string>();
    Table t{isSequentialReport(report)
                ? "Verification rounds (each adds its repeats to the surrogate, which chooses the next point)"
                : "Verification rounds (each moves the point by the level offset the previous one measured)",
            {"round", "point (" + factorNames + ")", "predicted [deg]", "mean [deg]", "SD [deg]", "n",
             "relative error of the mean %", "point's place"},
            {}};
    for (const auto& r : rounds) {
      std::string point;
      for (const auto& x : r["point"]) point += (point.empty() ? "" : ", ") + num(x, "%.4f");
      t.rows.push_back(
          {r["round"].dump(), point, num(r["predicted_deg"], "%.2f"), num(r["mean_deg"], "%.2f"),
           num(r["sd_deg"], "%.2f"), r["n"].dump(), num(r["mean_relative_error_pct"], "%.2f"),
           r.value("beyond_surface_box", false) ? "beyond the surface's box (extrapolated)" : "in the box"});
    }
    sec.tables.push_back(t);
    if (rounds.back().contains("not_moved"))
      sec.text.push_back("The point could not move after round " + rounds.back()["round"].dump() + ": " +
                         rounds.back()["not_moved"].get<std::string>() + ".");
    sec.text.push_back("Rounds stop once the mean is within " + num(v["tolerance_pct"], "%.3g") +
                       " % of the target, or after the configured number; the tables below are the last round's.");
  }
  Table runs{"Repeated simulations (as Table 14)", {"run", "random seed", "angle [deg]", "relative error %"}, {}};
  std::vector<std::vector<double>> sim, phys;
  for (std::size_t i = 0; i < v["values_deg"].size(); ++i) {
    runs.rows.push_back({std::to_string(i + 1), v["seeds"][i].dump(), num(v["values_deg"][i], "%.2f"),
                         num(v["relative_error_pct"][i], "%.2f")});
    sim.push_back({1.0, v["values_deg"][i].get<double>()});
  }
  sec.tables.push_back(runs);
  sec.tables.push_back({"Tests against the physical measurement (as Tables 15–16)",
                        {"", "simulated", "physical"},
                        {{"mean [deg]", num(v["mean_deg"], "%.3f"), num(v["target_deg"], "%.3f")},
                         {"SD [deg]", num(v["sd_deg"], "%.3f"), num(v["target_sd_deg"], "%.3f")},
                         {"n", std::to_string(v["values_deg"].size()), v["target_n"].dump()},
                         {"F (simulated/physical variance)", num(v["F"]), ""},
                         {"p of F, one-tailed (Excel F.TEST/2)", pValue(v["p_F"]), ""},
                         {"p of F, two-sided", pValue(v["p_F_two_sided"]), ""},
                         {"Welch t", num(v["t"]), ""},
                         {"df (Satterthwaite)", num(v["df"]), ""},
                         {"p of t, two-sided", pValue(v["p_t"]), ""},
                         {"relative error of the mean %", num(v["mean_relative_error_pct"], "%.2f"), ""}}});
  sec.text.push_back(std::string("At α = ") + num(v["alpha"]) + ": the means " +
                     (v["mean_differs"].get<bool>() ? "differ significantly" : "do not differ significantly") +
                     "; the variances " + (v["variance_differs"].get<bool>() ? "differ" : "do not differ") + ".");
  std::string script = dataBlock("sim", sim);
  std::string physPlot;
  if (!v["target_values_deg"].empty()) {
    for (const auto& x : v["target_values_deg"]) phys.push_back({2.0, x.get<double>()});
    script += dataBlock("phys", phys);
    physPlot = ", $phys using (2):2 with boxplot lc rgb '#c0392b' title 'physical'";
  } else {
    phys.push_back({2.0, v["target_deg"].get<double>(), v["target_sd_deg"].get<double>()});
    script += dataBlock("phys", phys);
    physPlot = ", $phys using 1:2:3 with yerrorbars pt 7 ps 1.5 lw 2 lc rgb '#c0392b' title 'physical (mean ± SD)'";
  }
  script +=
      "set style fill solid 0.3\nset boxwidth 0.4\nset xrange [0.3:2.7]\nset xtics ('simulated' 1, 'physical' 2)\n"
      "set ylabel 'repose angle [deg]'\nset grid y\nset key top right\n"
      "plot $sim using (1):2 with boxplot lc rgb '#3b6ea8' title 'simulated', $sim using (1):2 with points pt 7 "
      "lc rgb 'black' notitle" +
      physPlot + "\n";
  plot(sec, "Verification: simulated repeats against the physical measurement", script, plots / "verification.png",
       report);
  return sec;
}

// The report names no path of the machine that wrote it: a message that does (a plot gnuplot could
// not make, a picture that could not be read) names it relative to the workdir.
void relativeToWorkdir(std::vector<Section>& sections, const fs::path& workdir) {
  std::vector<std::string> prefixes{workdir.string() + "/"};
  if (const auto absolute = fs::absolute(workdir).lexically_normal().string() + "/"; absolute != prefixes[0])
    prefixes.push_back(absolute);
  const auto strip = [&](std::string& text) {
    for (const auto& prefix : prefixes)
      for (auto at = text.find(prefix); at != std::string::npos; at = text.find(prefix, at))
        text.erase(at, prefix.size());
  };
  for (auto& section : sections)
    for (auto* paragraphs : {&section.text, &section.lead, &section.warnings})
      for (auto& p : *paragraphs) strip(p);
}

}  // namespace

void writeReport(const fs::path& workdir, json& report) {
  const fs::path plots = workdir / "plots";
  fs::create_directories(plots);
  report["plot_errors"] = json::array();
  report["provenance"] = provenanceJson();
  const double target = report["target"]["mean_deg"];
  // The answer first (summary, factors, what to type in, how sure), then the stages as the paper
  // reports them, the diagnostics, the pictures and what it cost.
  std::vector<Section> sections;
  sections.push_back(summarySection(report));
  sections.push_back(factorSection(report));
  sections.push_back(materialSection(report, workdir));
  if (isSequentialReport(report)) {
    sections.push_back(sequentialSection(report, plots));
    sections.push_back(verificationSection(report["verification"], plots, report));
  } else {
    sections.push_back(uncertaintySection(report));
    sections.push_back(screeningSection(report["screening"], plots, report));
    sections.push_back(ascentSection(report["ascent"], target, plots, report));
    sections.push_back(surfaceSection(report["surface"], target, plots, report));
    sections.push_back(verificationSection(report["verification"], plots, report));
    sections.push_back(diagnosticsSection(report, plots));
  }
  for (auto& s : heapGallerySections(report, workdir, plots)) sections.push_back(std::move(s));
  sections.push_back(provenanceSection(report));
  char intro[512];
  std::snprintf(intro, sizeof intro, "Target: %.3f ± %.3f deg (n = %d%s). Response: %s. Written %s by repose %s.",
                target, report["target"]["sd_deg"].get<double>(), report["target"]["n"].get<int>(),
                report["target"].contains("photos") ? ", measured from photos" : "",
                report.value("response", "geometric") == "image"
                    ? "repose angle of the rendered heap, measured by the photo pipeline (mean of the views)"
                    : "geometric repose angle of the heap",
                report["provenance"]["written_utc"].get<std::string>().c_str(),
                report["provenance"]["repose_version"].get<std::string>().c_str());
  relativeToWorkdir(sections, workdir);
  writeFileAtomically(workdir / "report.json", report.dump(2) + "\n");
  writeFileAtomically(workdir / "report.md", reportMarkdown(sections, intro));
  writeFileAtomically(workdir / "report.html", reportHtml(sections, intro));
}

}  // namespace repose::cli
