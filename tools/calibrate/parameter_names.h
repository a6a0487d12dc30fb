#pragma once

#include <string>

#include <nlohmann/json.hpp>

// What a config key is, in words, for the calibration report's tables.
namespace repose::cli {

struct ParameterName {
  std::string name;  ///< e.g. "seed–seed static friction"
  std::string unit;  ///< e.g. "kg/m³"; "–" for a dimensionless quantity
};

/// The physical name and unit of a heap config key given as a JSON pointer
/// ("/seed_seed/static_friction"). A key it does not know is named by its own words, with the
/// unit its suffix gives (_mm, _s, _pa, _kg_m3, _deg), else "–".
ParameterName parameterName(const std::string& key);

/// A factor's column header: "A (seed–seed static friction)", with " [unit]" when it has one.
/// `factors` is report.json's factors ([{name, key, low, high}]); a name not among them is
/// returned as it is.
std::string factorColumn(const nlohmann::json& factors, const std::string& name);

}  // namespace repose::cli
