#include "report_material.h"

#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

#include "report_format.h"
#include "report_strategy.h"

namespace repose::cli {

namespace fs = std::filesystem;
using nlohmann::json;
using report_format::num;

namespace {

json readJson(const fs::path& file) {
  std::ifstream in(file);
  return in ? json::parse(in, nullptr, false) : json();
}

// A value at a JSON pointer of the config, or null.
const json& at(const json& config, const std::string& pointer) {
  static const json none;
  const json::json_pointer p(pointer);
  return config.contains(p) ? config[p] : none;
}

std::string value(const json& config, const std::string& pointer, const char* format = "%.4g") {
  const json& v = at(config, pointer);
  if (v.is_string()) return v.get<std::string>();
  return num(v, format);
}

// What the calibration did with each factor's key: "calibrated" (a significant factor) or "held"
// (a factor held at its centre).
json factorRoles(const json& report) {
  json roles = json::object();
  const json significant = calibratedFactorNames(report);
  for (const auto& f : report["factors"]) {
    const bool calibrated = std::find(significant.begin(), significant.end(), f["name"]) != significant.end();
    roles[f["key"].get<std::string>()] = calibrated ? "calibrated" : "held at its centre";
  }
  return roles;
}

// "0.1286 (calibrated)" for a calibrated key, "0.435 (held at its centre)" for a held factor.
std::string marked(const json& config, const json& roles, const std::string& pointer) {
  return value(config, pointer) + (roles.contains(pointer) ? " (" + roles[pointer].get<std::string>() + ")" : "");
}

ReportTable materialsTable(const json& c, const json& roles) {
  ReportTable t{"Materials", {"material", "density [kg/m³]", "shear modulus [Pa]", "Poisson's ratio [–]"}, {}};
  for (const auto& [label, section] : std::vector<std::pair<std::string, std::string>>{
           {"seed", "/seed_material"}, {"steel (plate and cylinder)", "/steel_material"}})
    t.rows.push_back({label, marked(c, roles, section + "/density_kg_m3"),
                      marked(c, roles, section + "/shear_modulus_pa"), marked(c, roles, section + "/poisson_ratio")});
  return t;
}

ReportTable interactionsTable(const json& c, const json& roles) {
  ReportTable t{
      "Interactions", {"contact", "coefficient of restitution [–]", "static friction [–]", "rolling friction [–]"}, {}};
  for (const auto& [label, section] :
       std::vector<std::pair<std::string, std::string>>{{"seed–seed", "/seed_seed"}, {"seed–steel", "/seed_steel"}})
    t.rows.push_back({label, marked(c, roles, section + "/restitution"), marked(c, roles, section + "/static_friction"),
                      marked(c, roles, section + "/rolling_friction")});
  return t;
}

// The verification runs' time step and seed count: "1.2e-05 s" or "a–b" when they differ.
std::string runRange(const json& report, const fs::path& workdir, const char* key, const char* format) {
  std::vector<double> v;
  for (const auto& r : report["verification"].value("runs", json::array())) {
    const json result = readJson(workdir / r["run"].get<std::string>() / "result.json");
    if (result.is_object() && result.value(key, json()).is_number()) v.push_back(result[key].get<double>());
  }
  if (v.empty()) return "–";
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return *lo == *hi ? num(json(*lo), format) : num(json(*lo), format) + "–" + num(json(*hi), format);
}

ReportTable modelTable(const json& c, const json& report, const fs::path& workdir) {
  ReportTable t{"Seed model, fill and time step", {"property", "value"}, {}};
  const json& templ = at(c, "/seed/template_file");
  t.rows.push_back({"particle model", templ.is_string()
                                          ? "clump template " + fs::path(templ.get<std::string>()).filename().string()
                                          : "parametric clump of " + value(c, "/seed/spheres") + " spheres"});
  t.rows.push_back({"seed size L × W × T [mm]", value(c, "/seed/length_mm") + " × " + value(c, "/seed/width_mm") +
                                                    " × " + value(c, "/seed/thickness_mm")});
  t.rows.push_back({"volume distribution [mm³]", "normal, mean " + value(c, "/volume_distribution/mean_mm3") + ", SD " +
                                                     value(c, "/volume_distribution/sd_mm3") + ", truncated at ± " +
                                                     value(c, "/volume_distribution/truncate_sd") + " SD"});
  const bool byHeight = at(c, "/fill/height_mm").is_number();
  t.rows.push_back({"fill", value(c, "/fill/method") + ", " +
                                (byHeight ? "to a settled height of " + value(c, "/fill/height_mm") + " mm (at most " +
                                                value(c, "/fill/count") + " seeds)"
                                          : value(c, "/fill/count") + " seeds")});
  t.rows.push_back({"seeds in the verification heaps", runRange(report, workdir, "seeds", "%.0f")});
  t.rows.push_back(
      {"cylinder diameter × height [mm]", value(c, "/cylinder/diameter_mm") + " × " + value(c, "/cylinder/height_mm")});
  t.rows.push_back(
      {"time step", at(c, "/solver/time_step_s").is_number()
                        ? value(c, "/solver/time_step_s") + " s (given)"
                        : value(c, "/solver/time_step_fraction") + " × the Rayleigh step of the smallest sphere"});
  t.rows.push_back({"time step of the verification runs [s]", runRange(report, workdir, "time_step_s", "%.4g")});
  t.rows.push_back({"rolling friction model", value(c, "/solver/rolling_model")});
  return t;
}

}  // namespace

ReportSection materialSection(const json& report, const fs::path& workdir) {
  ReportSection s{"Material and interactions", {}, {}, {}};
  const std::string file = report.value("calibrated_config", std::string("calibrated.json"));
  const json c = readJson(workdir / file);
  if (!c.is_object()) {
    s.text.push_back("(" + file + " could not be read: no material table.)");
    return s;
  }
  const json roles = factorRoles(report);
  s.lead.push_back("The calibrated configuration (" + file +
                   "), as the parameters of a DEM package's material and interaction tables.");
  s.tables.push_back(materialsTable(c, roles));
  s.tables.push_back(interactionsTable(c, roles));
  s.tables.push_back(modelTable(c, report, workdir));
  return s;
}

}  // namespace repose::cli
