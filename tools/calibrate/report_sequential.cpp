#include "report_sequential.h"

#include <sstream>
#include <string>
#include <vector>

#include "gnuplot.h"
#include "parameter_names.h"
#include "report_band.h"
#include "report_design_table.h"
#include "report_format.h"
#include "report_plot.h"

namespace repose::cli {

namespace fs = std::filesystem;
using nlohmann::json;
using report_format::num;

namespace {

std::string values(const json& point) {
  std::string s;
  for (const auto& x : point) s += (s.empty() ? "" : ", ") + num(x, "%.4g");
  return s;
}

std::string names(const json& factors) {
  std::string s;
  for (const auto& f : factors) s += (s.empty() ? "" : ", ") + f["name"].get<std::string>();
  return s;
}

// Every run of every stage in one design, with the stage beside each run.
ReportTable runsTable(const json& s, const json& factors) {
  json merged = json::object();
  std::vector<std::string> stageOfRun;
  for (const auto& stage : s["stages"]) {
    const json& d = stage["design"];
    if (merged.empty()) merged = {{"factors", d["factors"]}, {"response", d["response"]}, {"runs", json::array()}};
    for (const auto& r : d["runs"]) {
      merged["runs"].push_back(r);
      stageOfRun.push_back(stage["stage"]);
    }
  }
  if (merged.empty()) return {};
  ReportTable t = designTable("Runs of the search (each its own fill seed)", merged, factors);
  t.header.insert(t.header.begin() + 1, "stage");
  t.header.push_back("fill seed");
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    t.rows[i].insert(t.rows[i].begin() + 1, stageOfRun[i]);
    t.rows[i].push_back(merged["runs"][i]["seeds"][0].dump());
  }
  return t;
}

ReportTable convergenceTable(const json& s) {
  ReportTable t{"Convergence: one line per fit of the surrogate",
                {"fit", "runs", "chosen (" + names(s["factors"]) + ")", "predicted [deg]", "SD of the mean [deg]",
                 "expected error [deg]", "P(within ±" + num(s["tolerance_deg"], "%.3g") + "°)",
                 "band's share of the box", "noise SD of a run [deg]"},
                {}};
  int i = 1;
  for (const auto& it : s["iterations"]) {
    std::string label = std::to_string(i++);
    if (it.contains("after_verification_round"))
      label += " (after verification round " + it["after_verification_round"].dump() + ")";
    const double noise = it["noise"]["variance"];
    t.rows.push_back({label, it["runs"].dump(), values(it["chosen"]), num(it["predicted_deg"], "%.2f"),
                      num(it["sd_deg"], "%.2f"), num(it.value("expected_error_deg", json()), "%.2f"),
                      num(it["probability"], "%.3f"), num(it["band_fraction"], "%.3f"),
                      num(json(std::sqrt(noise)), "%.2f")});
  }
  return t;
}

// The runs projected onto the band's plane (the others' values differ from the fixed ones).
std::vector<std::vector<double>> runsOnPlane(const json& s, const json& plane) {
  std::vector<std::size_t> columns;
  for (const auto& name : plane)
    for (std::size_t i = 0; i < s["factors"].size(); ++i)
      if (s["factors"][i]["name"] == name) columns.push_back(i);
  std::vector<std::vector<double>> rows;
  for (const auto& stage : s["stages"])
    for (const auto& r : stage["design"]["runs"]) {
      std::vector<double> row;
      for (const auto c : columns) row.push_back(r["x"][c].get<double>());
      row.push_back(r["y"].get<double>());
      rows.push_back(row);
    }
  return rows;
}

void bandPlot(ReportSection& sec, const json& s, const json& report, double target, const fs::path& plots,
              json& reportOut) {
  const json& plane = s["band"]["plane"];
  std::vector<double> chosen;
  for (const auto& name : plane)
    for (std::size_t i = 0; i < s["factors"].size(); ++i)
      if (s["factors"][i]["name"] == name) chosen.push_back(s["chosen"]["point"][i].get<double>());
  addBandPlot(sec, s["band"], runsOnPlane(s, plane), chosen, s["chosen"]["predicted_deg"], report["factors"], target,
              plots / "sequential_band.png", reportOut,
              "The band of settings consistent with the target (green), the surrogate's target contour, the runs "
              "and the chosen point");
}

void convergencePlot(ReportSection& sec, const json& s, const fs::path& plots, json& report) {
  std::vector<std::vector<double>> rows;
  for (const auto& it : s["iterations"])
    rows.push_back({it["runs"].get<double>(), it["probability"].get<double>(), it["band_fraction"].get<double>(),
                    it.value("expected_error_deg", 0.0)});
  addPlot(sec,
          "Convergence against the runs: the chosen point's probability of being within the tolerance and its "
          "expected error √((m − target)² + SD²), and the band's share of the box",
          gnuplotDataBlock("c", rows) +
              "set xlabel 'runs'\nset ylabel 'probability / share'\nset yrange [0:1]\nset grid\n"
              "set y2label 'expected error [deg]'\nset y2range [0:*]\nset y2tics\n"
              "set key outside bottom center horizontal\n"
              "plot $c using 1:2 with linespoints pt 7 lw 2 title 'P(within tolerance) at the chosen point', "
              "$c using 1:3 with linespoints pt 5 lw 2 title 'band share of the box', "
              "$c using 1:4 axes x1y2 with linespoints pt 9 lw 2 title 'expected error [deg]', " +
              num(s["probability"]) + " with lines dt 2 lc rgb '#c0392b' title 'stop at'\n",
          plots / "sequential_convergence.png", report);
}

}  // namespace

ReportSection sequentialSection(json& report, const fs::path& plots) {
  ReportSection sec{"Sequential search", {}, {}, {}};
  const json s = report["sequential"];
  const json& factors = report["factors"];
  const double target = report["target"]["mean_deg"];
  const std::size_t initial = s["stages"].empty() ? 0 : s["stages"][0]["design"]["runs"].size();
  sec.lead.push_back("A Gaussian-process surrogate of the angle over " + names(s["factors"]) +
                     " (docs/SEQUENTIAL.md): " + std::to_string(initial) +
                     " initial runs (a Latin hypercube and replicate fills of the centre for the noise), "
                     "then batches of " +
                     s["batch"].dump() + " chosen where they teach the most about which settings give the target. " +
                     s["runs_before_verification"].dump() + " runs before the verification.");
  const json& chosen = s["chosen"];
  const std::string p = num(chosen["probability"], "%.3f");
  sec.lead.push_back(s["stopped"] == "probability"
                         ? "Stopped because the chosen point's mean angle is within ±" +
                               num(s["tolerance_deg"], "%.3g") + "° of the target with probability " + p + " ≥ " +
                               num(s["probability"]) + "."
                         : "Stopped at the budget of " + s["budget"].dump() + " runs: the chosen point is within ±" +
                               num(s["tolerance_deg"], "%.3g") + "° of the target with probability " + p +
                               " only (the rule asks " + num(s["probability"]) + ").");
  sec.lead.push_back("The surrogate predicts " + num(chosen["predicted_deg"], "%.2f") + " ± " +
                     num(chosen["sd_deg"], "%.2f") + "° (SD of the mean) at the chosen point " + names(s["factors"]) +
                     " = " + values(chosen["point"]) + ".");
  sec.tables.push_back(convergenceTable(s));
  sec.tables.push_back(runsTable(s, factors));
  const std::string fixed = bandFixedFactors(s["band"]);
  sec.text.push_back(
      "The band holds the settings whose predicted mean angle is within z·√(SD² + SE²) of the target, at " +
      num(json(100 * s["band"]["confidence"].get<double>()), "%.0f") + " % (SE " + num(s["target_se_deg"], "%.3g") +
      "°, the lab mean's standard error): every one of them is as good an answer as the chosen point. "
      "report.json holds its points (sequential/band/points)" +
      (fixed.empty() ? std::string(".") : "; the plane's other factors are held at the chosen " + fixed + "."));
  bandPlot(sec, s, report, target, plots, report);
  convergencePlot(sec, s, plots, report);
  return sec;
}

}  // namespace repose::cli
