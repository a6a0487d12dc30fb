#include "report_design_table.h"

#include <algorithm>

#include "parameter_names.h"
#include "report_format.h"

namespace repose::cli {

using nlohmann::json;
using report_format::num;

namespace {

// The mean of a run's numbers over its replicate fills, skipping the fills not measured.
json fillMean(const json& values) {
  double sum = 0;
  int n = 0;
  for (const auto& v : values)
    if (v.is_number()) sum += v.get<double>(), ++n;
  return n ? json(sum / n) : json();
}

bool anyNumber(const json& runs, const char* key) {
  return std::any_of(runs.begin(), runs.end(), [&](const json& r) {
    const json& v = r.value(key, json::array());
    return std::any_of(v.begin(), v.end(), [](const json& x) { return x.is_number(); });
  });
}

}  // namespace

ReportTable designTable(const std::string& title, const json& design, const json& factors, const std::string& first) {
  ReportTable t{title, {first}, {}};
  for (const auto& f : design["factors"]) t.header.push_back(factorColumn(factors, f.get<std::string>()));
  const json& runs = design["runs"];
  const std::string response = design.value("response", "geometric");
  const bool imageResponse = response == "image";
  const bool withImage = anyNumber(runs, "image_deg");
  // With replicate fills the angle is their mean, and the fills are listed beside it.
  const bool replicated =
      std::any_of(runs.begin(), runs.end(), [](const json& r) { return r.value("values", json::array()).size() > 1; });
  const std::string mean = replicated ? "mean " : "";
  t.header.push_back(mean + response + " angle [deg] (calibrated)");
  if (replicated) t.header.push_back("replicate fills [deg]");
  if (withImage) t.header.push_back(mean + "SE of the image angle over the views [deg]");
  if (imageResponse || withImage) t.header.push_back(mean + (imageResponse ? "geometric" : "image") + " angle [deg]");
  int i = 1;
  for (const auto& r : runs) {
    std::vector<std::string> row{std::to_string(i++)};
    for (const auto& x : r["x"]) row.push_back(num(x));
    row.push_back(num(r["y"], "%.2f"));
    if (replicated) {
      std::string fills;
      for (const auto& v : r["values"]) fills += (fills.empty() ? "" : ", ") + num(v, "%.2f");
      row.push_back(fills);
    }
    if (withImage) row.push_back(num(fillMean(r.value("image_se_deg", json::array())), "%.2f"));
    if (imageResponse || withImage)
      row.push_back(num(fillMean(r.value(imageResponse ? "geometric_deg" : "image_deg", json::array())), "%.2f"));
    t.rows.push_back(row);
  }
  return t;
}

}  // namespace repose::cli
