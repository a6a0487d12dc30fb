#include "material_output.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>

namespace repose::cli {

namespace {

using json = nlohmann::ordered_json;

json orNull(double v) {
  return std::isnan(v) ? json(nullptr) : json(v);
}

json statsJson(const QuantityStats& q, bool withLilliefors) {
  const auto& s = q.summary;
  json j{{"n", s.n},
         {"mean", s.mean},
         {"sd", s.sd},
         {"min", s.min},
         {"max", s.max},
         {"shapiro_wilk_p", orNull(s.shapiroWilkP)},
         {"outlier_rows", q.removedRows}};
  if (withLilliefors) j["lilliefors_p"] = orNull(q.lillieforsP);
  return j;
}

// Every reported quantity in the order of the paper, with its statistics key, label and unit.
struct Row {
  const char* key;
  const char* label;
  const char* unit;
  const std::optional<QuantityStats>* stats;
};

std::vector<Row> rowsOf(const MaterialSummary& m) {
  return {{"length_mm", "length L", "mm", &m.lengthMm},
          {"width_mm", "width W", "mm", &m.widthMm},
          {"thickness_mm", "thickness T", "mm", &m.thicknessMm},
          {"volume_mm3", "volume V (eq. 1)", "mm3", &m.volumeMm3},
          {"density_kg_m3", "density", "kg/m3", &m.densityKgM3},
          {"youngs_modulus_mpa", "Young's modulus E (eq. 12)", "MPa", &m.youngsModulusMpa},
          {"shear_modulus_mpa", "shear modulus G (eq. 14)", "MPa", &m.shearModulusMpa},
          {"restitution_seed_seed", "restitution seed-seed (eq. 15)", "-", &m.restitutionSeedSeed},
          {"restitution_seed_steel", "restitution seed-steel (eq. 15)", "-", &m.restitutionSeedSteel},
          {"static_friction_seed_seed", "static friction seed-seed", "-", &m.frictionSeedSeed},
          {"static_friction_seed_steel", "static friction seed-steel", "-", &m.frictionSeedSteel},
          {"repose_left_deg", "repose angle left", "deg", &m.reposeLeftDeg},
          {"repose_right_deg", "repose angle right", "deg", &m.reposeRightDeg},
          {"repose_mean_deg", "repose angle mean", "deg", &m.reposeMeanDeg}};
}

std::string fmt(double v, int digits) {
  if (std::isnan(v)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// Digits to print: enough for the quantity's scale (the paper prints 2 decimals throughout).
int digitsFor(const SampleSummary& s) {
  return std::abs(s.mean) >= 1000 ? 1 : (std::abs(s.mean) < 1 ? 3 : 2);
}

std::string rowsText(const std::vector<std::size_t>& rows) {
  if (rows.empty()) return "none";
  std::string s;
  for (auto r : rows) s += (s.empty() ? "" : ", ") + std::to_string(r);
  return s;
}

}  // namespace

nlohmann::ordered_json materialJson(const MaterialSummary& m, const MaterialTests& t) {
  json j;
  j["format"] = "repose-material/1";
  j["name"] = m.name;
  if (m.densityKgM3) j["density_kg_m3"] = m.densityKgM3->summary.mean;
  j["poisson_ratio"] = m.poissonRatio;
  if (m.youngsModulusMpa) j["youngs_modulus_pa"] = m.youngsModulusMpa->summary.mean * 1e6;
  if (m.shearModulusMpa) j["shear_modulus_pa"] = m.shearModulusMpa->summary.mean * 1e6;
  const auto pair = [&](const char* key, const std::optional<QuantityStats>& seed,
                        const std::optional<QuantityStats>& steel) {
    json p = json::object();
    if (seed) p["seed_seed"] = seed->summary.mean;
    if (steel) p["seed_steel"] = steel->summary.mean;
    if (!p.empty()) j[key] = p;
  };
  pair("restitution", m.restitutionSeedSeed, m.restitutionSeedSteel);
  pair("static_friction", m.frictionSeedSeed, m.frictionSeedSteel);
  if (m.volumeMm3)
    j["volume_distribution"] = {{"type", "normal"},
                                {"mean_mm3", m.volumeMm3->summary.mean},
                                {"sd_mm3", m.volumeMm3->summary.sd},
                                {"min_mm3", m.volumeMm3->summary.min},
                                {"max_mm3", m.volumeMm3->summary.max}};
  if (m.lengthMm)
    j["size"] = {{"length_mm", m.lengthMm->summary.mean},
                 {"width_mm", m.widthMm->summary.mean},
                 {"thickness_mm", m.thicknessMm->summary.mean}};
  if (m.reposeMeanDeg)
    j["repose_angle"] = {{"mean_deg", m.reposeMeanDeg->summary.mean},
                         {"sd_deg", m.reposeMeanDeg->summary.sd},
                         {"n", m.reposeMeanDeg->summary.n},
                         {"left_deg", m.reposeLeftDeg->summary.mean},
                         {"right_deg", m.reposeRightDeg->summary.mean}};
  json stats = json::object();
  for (const auto& r : rowsOf(m))
    if (*r.stats) stats[r.key] = statsJson(**r.stats, std::string(r.key) == "volume_mm3");
  j["statistics"] = stats;
  json inputs = json::object();
  const auto input = [&](const char* key, const std::filesystem::path& p) {
    if (!p.empty()) inputs[key] = p.string();
  };
  input("size", t.sizeFile);
  input("density", t.densityFile);
  input("compression", t.compressionFile);
  input("restitution", t.restitutionFile);
  input("friction", t.frictionFile);
  input("repose", t.reposeFile);
  j["inputs"] = inputs;
  j["not_measured"] = m.notMeasured;
  return j;
}

std::string materialTable(const MaterialSummary& m) {
  std::ostringstream o;
  char line[256];
  std::snprintf(line, sizeof line, "%-32s %6s %5s %10s %9s %10s %10s %7s  %s\n", "quantity", "unit", "n", "mean", "sd",
                "min", "max", "SW p", "outlier rows");
  o << "material " << m.name << " (Poisson ratio " << m.poissonRatio << ")\n" << line;
  for (const auto& r : rowsOf(m)) {
    if (!*r.stats) continue;
    const auto& q = **r.stats;
    const auto& s = q.summary;
    const int d = digitsFor(s);
    std::snprintf(line, sizeof line, "%-32s %6s %5zu %10s %9s %10s %10s %7s  %s\n", r.label, r.unit, s.n,
                  fmt(s.mean, d).c_str(), fmt(s.sd, d).c_str(), fmt(s.min, d).c_str(), fmt(s.max, d).c_str(),
                  fmt(s.shapiroWilkP, 3).c_str(), rowsText(q.removedRows).c_str());
    o << line;
  }
  if (m.volumeMm3) o << "volume KS (Lilliefors) p: " << fmt(m.volumeMm3->lillieforsP, 3) << '\n';
  if (!m.notMeasured.empty()) {
    o << "not measured:";
    for (const auto& f : m.notMeasured) o << ' ' << f;
    o << '\n';
  }
  return o.str();
}

std::string materialReportMarkdown(const MaterialSummary& m, const MaterialTests& t) {
  std::ostringstream o;
  o << "# Material " << m.name << "\n\n"
    << "Computed by `repose material` from the physical tests (Wang et al. 2022, §2.1, §3, §4.1). "
    << "Poisson ratio " << m.poissonRatio << " (an input of the Hertz formula, eq. 12, not measured).\n\n";
  const auto table = [&](const char* title, const std::filesystem::path& file,
                         const std::vector<std::pair<const char*, const std::optional<QuantityStats>*>>& rows) {
    bool any = false;
    for (const auto& r : rows) any = any || r.second->has_value();
    if (!any) return;
    o << "## " << title << "\n\nFrom `" << file.string() << "`.\n\n"
      << "| quantity | n | mean | SD | min | max | SW p | outlier rows removed |\n"
      << "|---|---|---|---|---|---|---|---|\n";
    for (const auto& [label, st] : rows) {
      if (!*st) continue;
      const auto& q = **st;
      const auto& s = q.summary;
      const int d = digitsFor(s);
      o << "| " << label << " | " << s.n << " | " << fmt(s.mean, d) << " | " << fmt(s.sd, d) << " | " << fmt(s.min, d)
        << " | " << fmt(s.max, d) << " | " << fmt(s.shapiroWilkP, 3) << " | " << rowsText(q.removedRows) << " |\n";
    }
    o << '\n';
  };
  table("Size and volume (§2.1, eq. 1)", t.sizeFile,
        {{"length L [mm]", &m.lengthMm},
         {"width W [mm]", &m.widthMm},
         {"thickness T [mm]", &m.thicknessMm},
         {"volume V [mm³]", &m.volumeMm3}});
  if (m.volumeMm3)
    o << "Volume normality, Kolmogorov–Smirnov with Lilliefors' correction: p = " << fmt(m.volumeMm3->lillieforsP, 3)
      << ". Volume distribution for the particle factory: normal, " << fmt(m.volumeMm3->summary.mean, 2) << " ± "
      << fmt(m.volumeMm3->summary.sd, 2) << " mm³.\n\n";
  table("Density (§3.1, immersion)", t.densityFile, {{"density [kg/m³]", &m.densityKgM3}});
  table("Young's and shear modulus (§3.2, Table 2; eq. 12–14)", t.compressionFile,
        {{"Young's modulus E [MPa]", &m.youngsModulusMpa}, {"shear modulus G [MPa]", &m.shearModulusMpa}});
  table("Coefficient of restitution (§3.3, Table 3; eq. 15)", t.restitutionFile,
        {{"seed–seed", &m.restitutionSeedSeed}, {"seed–steel (Q235)", &m.restitutionSeedSteel}});
  table("Coefficient of static friction (§3.4, Table 4; μ = tan θ)", t.frictionFile,
        {{"seed–seed", &m.frictionSeedSeed}, {"seed–steel (Q235)", &m.frictionSeedSteel}});
  table("Angle of repose (§4.1, Table 5; Mahalanobis outliers over (ρL, ρR) removed)", t.reposeFile,
        {{"ρL [°]", &m.reposeLeftDeg}, {"ρR [°]", &m.reposeRightDeg}, {"ρ0 = (ρL + ρR)/2 [°]", &m.reposeMeanDeg}});
  if (!m.notMeasured.empty()) {
    o << "Not measured:";
    for (const auto& f : m.notMeasured) o << " `" << f << '`';
    o << "\n";
  }
  return o.str();
}

}  // namespace repose::cli
