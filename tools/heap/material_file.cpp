#include "material_file.h"

#include <algorithm>
#include <stdexcept>
#include <utility>
#include <vector>

#include "json_config.h"

namespace repose::cli {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kFormat = "repose-material/1";

// Where each material-file value goes in a heap config.
const std::vector<std::pair<const char*, const char*>>& heapKeyOf() {
  static const std::vector<std::pair<const char*, const char*>> keys{
      {"/density_kg_m3", "/seed_material/density_kg_m3"},
      {"/shear_modulus_pa", "/seed_material/shear_modulus_pa"},
      {"/poisson_ratio", "/seed_material/poisson_ratio"},
      {"/restitution/seed_seed", "/seed_seed/restitution"},
      {"/restitution/seed_steel", "/seed_steel/restitution"},
      {"/static_friction/seed_seed", "/seed_seed/static_friction"},
      {"/static_friction/seed_steel", "/seed_steel/static_friction"},
      {"/volume_distribution/mean_mm3", "/volume_distribution/mean_mm3"},
      {"/volume_distribution/sd_mm3", "/volume_distribution/sd_mm3"},
      {"/size/length_mm", "/seed/length_mm"},
      {"/size/width_mm", "/seed/width_mm"},
      {"/size/thickness_mm", "/seed/thickness_mm"}};
  return keys;
}

// The keys of the format (docs/MATERIAL.md): the heap takes the ones above; the others
// (statistics, the Young's modulus, the physical heaps' angle, ...) describe the tests.
void requireKnownKeys(const json& m, const std::string& name) {
  static const std::vector<std::string> top{
      "format",           "name",        "density_kg_m3",   "poisson_ratio",       "youngs_modulus_pa",
      "shear_modulus_pa", "restitution", "static_friction", "volume_distribution", "size",
      "repose_angle",     "statistics",  "inputs",          "not_measured"};
  const auto fail = [&](const std::string& key) {
    throw std::runtime_error(name + ": /" + key + ": not a key of a " + kFormat + " file (docs/MATERIAL.md)");
  };
  for (const auto& item : m.items())
    if (std::find(top.begin(), top.end(), item.key()) == top.end()) fail(item.key());
  for (const char* pair : {"restitution", "static_friction"}) {
    if (!m.contains(pair)) continue;
    if (!m[pair].is_object()) throw std::runtime_error(name + ": /" + pair + " must be an object");
    for (const auto& item : m[pair].items())
      if (item.key() != "seed_seed" && item.key() != "seed_steel") fail(std::string(pair) + "/" + item.key());
  }
}

// `over` laid over `under` key by key (objects merged, anything else replaced): unlike a JSON
// merge patch, a null in `over` stays a null, for the config's own checks to judge.
void layOver(json& under, const json& over) {
  for (const auto& item : over.items()) {
    if (item.value().is_object() && under.contains(item.key()) && under[item.key()].is_object())
      layOver(under[item.key()], item.value());
    else
      under[item.key()] = item.value();
  }
}

}  // namespace

json heapKeysOfMaterialFile(const fs::path& file) {
  const std::string name = file.string();
  const json m = readJsonFile(file);
  if (!m.is_object()) throw std::runtime_error(name + ": the top level must be a JSON object");
  if (m.value("format", json()) != kFormat)
    throw std::runtime_error(name + ": /format must be \"" + kFormat + "\" (the file `repose material` writes)");
  requireKnownKeys(m, name);
  if (m.contains("volume_distribution") && m["volume_distribution"].value("type", "normal") != "normal")
    throw std::runtime_error(name + ": /volume_distribution/type: only \"normal\" is simulated");
  json keys = json::object();
  for (const auto& [from, to] : heapKeyOf()) {
    const json::json_pointer at(from);
    if (!m.contains(at) || m[at].is_null()) continue;  // not measured
    if (!m[at].is_number()) throw std::runtime_error(name + ": " + from + " must be a number");
    keys[json::json_pointer(to)] = m[at];
  }
  return keys;
}

json withMaterialFile(const json& user, const std::string& origin, const fs::path& baseDir) {
  if (!user.is_object() || !user.contains("material_file") || user["material_file"].is_null()) return user;
  if (!user["material_file"].is_string() || user["material_file"].get<std::string>().empty())
    throw std::runtime_error(origin + ": /material_file must be a file name (the output of `repose material`) or null");
  const fs::path file = baseDir / user["material_file"].get<std::string>();
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    throw std::runtime_error(origin + ": /material_file: " + file.string() + ": no such file");
  json filled = heapKeysOfMaterialFile(file);
  layOver(filled, user);  // the config's own keys win
  filled.erase("material_file");
  return filled;
}

}  // namespace repose::cli
