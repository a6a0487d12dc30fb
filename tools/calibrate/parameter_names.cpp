#include "parameter_names.h"

#include <array>
#include <utility>

namespace repose::cli {

namespace {

// The config's sections (docs/CONFIG.md) as the report names what they hold.
std::string sectionWords(const std::string& section) {
  static const std::array<std::pair<const char*, const char*>, 6> known{{{"seed_seed", "seed–seed"},
                                                                         {"seed_steel", "seed–steel"},
                                                                         {"seed_material", "seed"},
                                                                         {"steel_material", "steel"},
                                                                         {"seed", "seed"},
                                                                         {"fill", "fill"}}};
  for (const auto& [k, words] : known)
    if (section == k) return words;
  return section;
}

struct Quantity {
  const char* key;
  const char* words;
  const char* unit;
  bool whole = false;  ///< the words name it without the section's
};

constexpr std::array<Quantity, 9> kQuantities{{{"static_friction", "static friction", "–"},
                                               {"rolling_friction", "rolling friction", "–"},
                                               {"restitution", "coefficient of restitution", "–"},
                                               {"density_kg_m3", "density", "kg/m³"},
                                               {"shear_modulus_pa", "shear modulus", "Pa"},
                                               {"poisson_ratio", "Poisson's ratio", "–"},
                                               {"count", "seed count", "–", true},
                                               {"height_mm", "fill height", "mm", true},
                                               {"spheres", "spheres per seed", "–", true}}};

// "lift_speed_mm_s" → {"lift speed", "mm/s"}: the unit from the key's suffix.
std::pair<std::string, std::string> splitUnit(const std::string& field) {
  static const std::array<std::pair<const char*, const char*>, 6> suffixes{
      {{"_mm_s", "mm/s"}, {"_kg_m3", "kg/m³"}, {"_mm", "mm"}, {"_pa", "Pa"}, {"_deg", "deg"}, {"_s", "s"}}};
  for (const auto& [suffix, unit] : suffixes) {
    const std::string s = suffix;
    if (field.size() > s.size() && field.compare(field.size() - s.size(), s.size(), s) == 0)
      return {field.substr(0, field.size() - s.size()), unit};
  }
  return {field, "–"};
}

std::string spaced(std::string words) {
  for (char& c : words)
    if (c == '_') c = ' ';
  return words;
}

}  // namespace

ParameterName parameterName(const std::string& key) {
  const auto slash = key.rfind('/');
  const std::string field = key.substr(slash == std::string::npos ? 0 : slash + 1);
  std::string section = slash == std::string::npos || slash == 0 ? "" : key.substr(1, slash - 1);
  if (const auto inner = section.rfind('/'); inner != std::string::npos) section = section.substr(inner + 1);
  const std::string prefix = section.empty() ? "" : sectionWords(section) + " ";
  for (const auto& q : kQuantities)
    if (field == q.key && (!q.whole || section == "fill" || section == "seed"))
      return {q.whole ? q.words : prefix + q.words, q.unit};
  const auto [words, unit] = splitUnit(field);
  return {prefix + spaced(words), unit};
}

std::string factorColumn(const nlohmann::json& factors, const std::string& name) {
  for (const auto& f : factors) {
    if (f.value("name", "") != name || !f.contains("key")) continue;
    const auto p = parameterName(f["key"].get<std::string>());
    return name + " (" + p.name + ")" + (p.unit == "–" ? "" : " [" + p.unit + "]");
  }
  return name;
}

}  // namespace repose::cli
