#include "measure_report.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "repose/doe/stats_describe.h"

namespace repose::cli {

namespace {

nlohmann::ordered_json sideJson(const image::SideFit& f) {
  return {{"angle_deg", f.angleDeg},
          {"angle_se_deg", f.angleSeDeg},
          {"slope", f.slope},
          {"slope_se", f.slopeSe},
          {"intercept_px", f.intercept},
          {"r2", f.r2},
          {"rms_px", f.rmsPx},
          {"points", f.points}};
}

nlohmann::ordered_json statsJson(const std::vector<double>& v) {
  if (v.empty()) return {{"n", 0}, {"mean", nullptr}, {"sd", nullptr}, {"min", nullptr}, {"max", nullptr}};
  const doe::Description s = doe::describe(v);
  nlohmann::ordered_json sd = s.n > 1 ? nlohmann::ordered_json(s.sd) : nlohmann::ordered_json(nullptr);
  return {{"n", s.n}, {"mean", s.mean}, {"sd", sd}, {"min", s.min}, {"max", s.max}};
}

struct Angles {
  std::vector<double> left, right, mean;
  std::size_t failed = 0;
};

Angles collect(const std::vector<PhotoResult>& results) {
  Angles a;
  for (const auto& r : results) {
    if (!r.measurement) {
      ++a.failed;
      continue;
    }
    a.left.push_back(r.measurement->leftDeg);
    a.right.push_back(r.measurement->rightDeg);
    a.mean.push_back(r.measurement->meanDeg);
  }
  return a;
}

std::string number(double v, const char* format = "%.6g") {
  char buf[40];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string csvCell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return q + "\"";
}

std::string joined(const std::vector<std::string>& items, const char* separator) {
  std::string s;
  for (const auto& i : items) s += (s.empty() ? "" : separator) + i;
  return s;
}

}  // namespace

nlohmann::ordered_json measureReportJson(const std::vector<PhotoResult>& results, PxPerMm pxPerMm) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const auto& r : results) {
    if (!r.measurement) {
      list.push_back({{"file", r.file}, {"error", r.error}});
      continue;
    }
    const auto& m = *r.measurement;
    nlohmann::ordered_json j = {{"file", r.file},
                                {"left_deg", m.leftDeg},
                                {"right_deg", m.rightDeg},
                                {"mean_deg", m.meanDeg},
                                {"mean_se_deg", m.meanSeDeg},
                                {"left", sideJson(m.left)},
                                {"right", sideJson(m.right)},
                                {"height_px", m.heightPx},
                                {"base_width_px", m.baseWidthPx}};
    if (pxPerMm) {
      j["height_mm"] = m.heightPx / *pxPerMm;
      j["base_width_mm"] = m.baseWidthPx / *pxPerMm;
    }
    j["base_y_px"] = m.baseY;
    j["apex_y_px"] = m.apexY;
    j["fit_window_y_px"] = {m.fitTopY, m.fitBottomY};
    j["plate_found"] = m.plateFound;
    j["dark_heap"] = m.darkHeap;
    j["threshold"] = m.threshold < 0 ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(m.threshold);
    j["warnings"] = m.warnings;
    list.push_back(std::move(j));
  }
  const Angles a = collect(results);
  return {{"results", list},
          {"summary",
           {{"n", a.mean.size()},
            {"failed", a.failed},
            {"left_deg", statsJson(a.left)},
            {"right_deg", statsJson(a.right)},
            {"mean_deg", statsJson(a.mean)}}}};
}

std::string measureReportCsv(const std::vector<PhotoResult>& results, PxPerMm pxPerMm) {
  std::vector<std::string> header = {"file",        "left_deg",     "right_deg",  "mean_deg",
                                     "left_se_deg", "right_se_deg", "mean_se_deg"};
  for (const char* side : {"left", "right"})
    for (const char* column : {"_slope", "_r2", "_rms_px", "_points"}) header.push_back(std::string(side) + column);
  header.insert(header.end(), {"height_px", "base_width_px"});
  if (pxPerMm) header.insert(header.end(), {"height_mm", "base_width_mm"});
  header.insert(header.end(), {"base_y_px", "plate_found", "warnings", "error"});
  std::ostringstream out;
  out << joined(header, ",") << '\n';
  for (const auto& r : results) {
    out << csvCell(r.file) << ',';
    if (!r.measurement) {
      // Every column but the file and the error left empty.
      out << std::string(header.size() - 2, ',') << csvCell(r.error) << '\n';
      continue;
    }
    const auto& m = *r.measurement;
    for (double v : {m.leftDeg, m.rightDeg, m.meanDeg, m.left.angleSeDeg, m.right.angleSeDeg, m.meanSeDeg})
      out << number(v) << ',';
    for (const auto* s : {&m.left, &m.right})
      out << number(s->slope) << ',' << number(s->r2) << ',' << number(s->rmsPx) << ',' << s->points << ',';
    out << number(m.heightPx) << ',' << number(m.baseWidthPx) << ',';
    if (pxPerMm) out << number(m.heightPx / *pxPerMm) << ',' << number(m.baseWidthPx / *pxPerMm) << ',';
    out << m.baseY << ',' << (m.plateFound ? "true" : "false") << ',' << csvCell(joined(m.warnings, "; ")) << ",\n";
  }
  return out.str();
}

void printMeasureTable(std::ostream& out, const std::vector<PhotoResult>& results, PxPerMm pxPerMm) {
  const char* unit = pxPerMm ? "mm" : "px";
  const double scale = pxPerMm ? 1 / *pxPerMm : 1;
  int width = 4;
  for (const auto& r : results) width = std::max(width, static_cast<int>(r.file.size()));
  char line[512];
  // "±" is two bytes: the angle cells are padded to 14 bytes for 13 characters.
  std::snprintf(line, sizeof line, "%-*s  %-14s %-14s %-14s %8s %8s %10s %10s\n", width, "file", "left deg ±SE",
                "right deg ±SE", "mean deg ±SE", "R2 left", "R2 right", (std::string("height ") + unit).c_str(),
                (std::string("width ") + unit).c_str());
  out << line;
  for (const auto& r : results) {
    if (!r.measurement) {
      out << r.file << "  error: " << r.error << '\n';
      continue;
    }
    const auto& m = *r.measurement;
    // Each angle with its standard error: "21.35 ±0.12".
    const auto angle = [](double deg, double se) { return number(deg, "%.2f") + " ±" + number(se, "%.2f"); };
    std::snprintf(line, sizeof line, "%-*s  %-14s %-14s %-14s %8.4f %8.4f %10.1f %10.1f\n", width, r.file.c_str(),
                  angle(m.leftDeg, m.left.angleSeDeg).c_str(), angle(m.rightDeg, m.right.angleSeDeg).c_str(),
                  angle(m.meanDeg, m.meanSeDeg).c_str(), m.left.r2, m.right.r2, m.heightPx * scale,
                  m.baseWidthPx * scale);
    out << line;
    for (const auto& w : m.warnings) out << "    warning: " << w << '\n';
  }
  const Angles a = collect(results);
  out << "\nn = " << a.mean.size();
  if (a.failed) out << " (" << a.failed << " failed)";
  out << '\n';
  if (a.mean.empty()) return;
  std::snprintf(line, sizeof line, "%-8s %8s %8s %8s %8s\n", "angle", "mean", "SD", "min", "max");
  out << line;
  const std::pair<const char*, const std::vector<double>*> rows[] = {
      {"left", &a.left}, {"right", &a.right}, {"mean", &a.mean}};
  for (const auto& [name, values] : rows) {
    const doe::Description s = doe::describe(*values);
    const std::string sd = s.n > 1 ? number(s.sd, "%.2f") : "-";
    std::snprintf(line, sizeof line, "%-8s %8.2f %8s %8.2f %8.2f\n", name, s.mean, sd.c_str(), s.min, s.max);
    out << line;
  }
}

}  // namespace repose::cli
