#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "discharge_log.h"
#include "errors.h"
#include "gnuplot.h"
#include "repose/doe/stats_describe.h"
#include "text_table.h"

namespace repose::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct DischargeCommandOptions {
  std::vector<std::string> logs;
  std::string timeColumn = "time_s";
  std::string massColumn, massUnit;
  std::vector<double> window{0.2, 0.8};
  std::string plotDir;
  bool json = false;
};

struct Measured {
  DischargeLog log;
  doe::SteadyRate rate;
};

std::string fixed(double v, const char* format = "%.3f") {
  char b[64];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

// The log, the window shaded and the fitted line over it.
void plotLog(const Measured& m, const fs::path& png) {
  std::ostringstream s;
  s.precision(10);
  s << "$log << EOD\n";
  for (std::size_t i = 0; i < m.log.timeS.size(); ++i) s << m.log.timeS[i] << ' ' << m.log.massG[i] << '\n';
  s << "EOD\n";
  // The fitted line passes through the window's mean time and mass.
  const auto& r = m.rate;
  const auto n = static_cast<double>(r.lastSample - r.firstSample + 1);
  double tAvg = 0, mMid = 0;
  for (std::size_t i = r.firstSample; i <= r.lastSample; ++i) tAvg += m.log.timeS[i] / n, mMid += m.log.massG[i] / n;
  s << "set xlabel 'time [s]'\nset ylabel 'discharged mass [g]'\nset grid\nset key top left\n"
    << "set object 1 rect from " << r.windowStart << ", graph 0 to " << r.windowEnd
    << ", graph 1 fc rgb '#b8e0c2' fs solid 0.5 behind\n"
    << "set title " << gnuplotQuote(m.log.file.filename().string() + ": " + fixed(r.rate) + " g/s") << "\n"
    << "plot $log using 1:2 with lines lw 2 lc rgb '#3b6ea8' title 'scale log', "
    << "(x >= " << r.windowStart << " && x <= " << r.windowEnd << ") ? " << mMid << " + " << r.rate << " * (x - "
    << tAvg << ") : 1/0 with lines lw 3 lc rgb '#c0392b' title 'steady rate (least squares over the window)'\n";
  std::string error;
  if (!renderGnuplot(s.str(), png, error)) std::cerr << "repose: warning: " << png.string() << ": " << error << '\n';
}

json rateJson(const Measured& m) {
  const auto& r = m.rate;
  return {{"file", m.log.file.string()},
          {"rate_g_s", r.rate},
          {"se_g_s", r.standardError},
          {"ci_g_s", {r.ciLow, r.ciHigh}},
          {"confidence", r.confidence},
          {"window_s", {r.windowStart, r.windowEnd}},
          {"samples", r.lastSample - r.firstSample + 1},
          {"r2", r.r2},
          {"mass_rise_g", r.finalMass - r.initialMass}};
}

void run(const DischargeCommandOptions& o) {
  if (o.window.size() != 2 || !(o.window[0] >= 0 && o.window[0] < o.window[1] && o.window[1] <= 1))
    throw UsageError("--window: give LOW HIGH with 0 <= LOW < HIGH <= 1 (fractions of the mass's rise)");
  if (!o.massUnit.empty() && o.massUnit != "g" && o.massUnit != "kg")
    throw UsageError("--mass-unit: g or kg, got '" + o.massUnit + "'");
  DischargeLogColumns columns;
  columns.time = o.timeColumn;
  if (!o.massColumn.empty()) columns.mass = o.massColumn;
  if (!o.massUnit.empty()) columns.massUnit = o.massUnit;
  std::vector<Measured> measured;
  for (const auto& file : o.logs) {
    DischargeLog log = readDischargeLog(file, columns);
    const auto rate = dischargeRate(log, o.window[0], o.window[1]);
    measured.push_back({std::move(log), rate});
  }
  if (!o.plotDir.empty()) {
    fs::create_directories(o.plotDir);
    std::map<std::string, int> seen;
    for (const auto& m : measured) {
      std::string stem = m.log.file.stem().string();
      if (++seen[stem] > 1) stem += "-" + std::to_string(seen[stem]);
      plotLog(m, fs::path(o.plotDir) / (stem + "_discharge.png"));
    }
  }
  std::vector<double> rates;
  for (const auto& m : measured) rates.push_back(m.rate.rate);
  std::optional<doe::SampleSummary> summary;
  if (rates.size() >= 2) summary = doe::summarize(rates);
  if (o.json) {
    json out = {{"logs", json::array()}, {"window_fractions", o.window}};
    for (const auto& m : measured) out["logs"].push_back(rateJson(m));
    if (summary)
      out["summary"] = {{"mean_g_s", summary->mean}, {"sd_g_s", std::sqrt(summary->variance)}, {"n", summary->n}};
    std::cout << out.dump(2) << '\n';
    return;
  }
  std::vector<std::vector<std::string>> rows;
  for (const auto& m : measured) {
    const auto& r = m.rate;
    rows.push_back({m.log.file.string(), fixed(r.rate), fixed(r.ciLow) + "–" + fixed(r.ciHigh),
                    fixed(r.windowStart, "%.2f") + "–" + fixed(r.windowEnd, "%.2f"),
                    std::to_string(r.lastSample - r.firstSample + 1), fixed(r.r2, "%.5f")});
  }
  std::cout << formatTable({"log", "rate [g/s]", "95 % CI [g/s]", "window [s]", "samples", "R²"}, rows);
  if (summary)
    std::cout << summary->n << " logs: mean " << fixed(summary->mean) << " g/s, SD "
              << fixed(std::sqrt(summary->variance)) << " g/s\n";
}

}  // namespace

void addDischargeCommand(CLI::App& app) {
  auto o = std::make_shared<DischargeCommandOptions>();
  auto* sub = app.add_subcommand(
      "discharge",
      "Steady flow rate of discharge experiments from scale logs (CSV of time and mass; docs/DISCHARGE.md)");
  sub->add_option("logs", o->logs, "CSV logs with a time_s column and mass_g or mass_kg")->required();
  sub->add_option("--time-column", o->timeColumn, "the time column [s]")->capture_default_str();
  sub->add_option("--mass-column", o->massColumn, "the mass column (default: mass_g or mass_kg)");
  sub->add_option("--mass-unit", o->massUnit, "g or kg (default: from the mass column's name)");
  sub->add_option("--window", o->window, "LOW HIGH: the steady window as fractions of the mass's rise")
      ->expected(2)
      ->capture_default_str();
  sub->add_option("--plot", o->plotDir, "write <log>_discharge.png per log into this folder (gnuplot)");
  sub->add_flag("--json", o->json, "print JSON");
  sub->callback([o] { run(*o); });
}

}  // namespace repose::cli
