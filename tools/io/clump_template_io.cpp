#include "clump_template_io.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "json_config.h"

namespace repose::cli {

nlohmann::json clumpTemplateJson(const dem::ClumpShape& shape, const nlohmann::json& report) {
  nlohmann::json j = report;
  j["format"] = "repose-clump-template";
  j["version"] = 1;
  j["units"] = "mm";
  j["sphere_count"] = shape.radii.size();
  auto& spheres = j["spheres"] = nlohmann::json::array();
  for (std::size_t i = 0; i < shape.radii.size(); ++i) {
    const auto c = 1e3 * shape.centres[i];
    spheres.push_back({{"x", c.x()}, {"y", c.y()}, {"z", c.z()}, {"r", 1e3 * shape.radii[i]}});
  }
  return j;
}

ClumpTemplate readClumpTemplate(const std::filesystem::path& file) {
  const auto j = readJsonFile(file);
  const std::string name = file.string();
  auto fail = [&](const std::string& pointer, const std::string& what) {
    throw std::runtime_error(name + ": " + pointer + " " + what);
  };
  if (!j.is_object()) fail("/", "must be an object");
  if (!j.contains("units") || j["units"] != "mm") fail("/units", "must be \"mm\"");
  if (!j.contains("spheres") || !j["spheres"].is_array() || j["spheres"].empty())
    fail("/spheres", "must be a non-empty array");
  auto number = [&](const nlohmann::json& o, const std::string& pointer, const char* key, bool positive) {
    const std::string at = pointer + "/" + key;
    if (!o.contains(key) || !o[key].is_number()) fail(at, "must be a number");
    const double v = o[key].get<double>();
    if (!std::isfinite(v) || (positive && !(v > 0))) fail(at, positive ? "must be a number > 0" : "must be finite");
    return v;
  };
  ClumpTemplate t;
  const auto& spheres = j["spheres"];
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const std::string at = "/spheres/" + std::to_string(i);
    if (!spheres[i].is_object()) fail(at, "must be an object {x, y, z, r}");
    t.shape.centres.emplace_back(1e-3 * number(spheres[i], at, "x", false), 1e-3 * number(spheres[i], at, "y", false),
                                 1e-3 * number(spheres[i], at, "z", false));
    t.shape.radii.push_back(1e-3 * number(spheres[i], at, "r", true));
  }
  t.volume = 1e-9 * number(j, "", "volume_mm3", true);
  t.solidVolume = j.contains("solid_volume_mm3") ? 1e-9 * number(j, "", "solid_volume_mm3", true) : t.volume;
  if (j.contains("source")) t.source = j["source"];
  return t;
}

}  // namespace repose::cli
