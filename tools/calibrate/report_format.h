#pragma once

#include <cmath>
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

// How the calibration report writes its numbers.
namespace repose::cli::report_format {

/// A number with a printf format; "–" for null (a value that does not exist).
inline std::string num(const nlohmann::json& v, const char* format = "%.4g") {
  if (!v.is_number()) return "–";
  char b[64];
  std::snprintf(b, sizeof b, format, v.get<double>());
  return b;
}

inline std::string pValue(const nlohmann::json& v) {
  if (!v.is_number()) return "–";
  return v.get<double>() < 0.0001 ? "< 0.0001" : num(v, "%.4f");
}

/// Seconds as "42 s", "12 min 29 s", "1 h 02 min".
inline std::string duration(double seconds) {
  char b[64];
  const long s = std::lround(seconds);
  if (seconds < 59.5)
    std::snprintf(b, sizeof b, seconds < 9.95 ? "%.1f s" : "%.0f s", seconds);
  else if (s < 3600)
    std::snprintf(b, sizeof b, "%ld min %02ld s", s / 60, s % 60);
  else {
    const long minutes = std::lround(seconds / 60);
    std::snprintf(b, sizeof b, "%ld h %02ld min", minutes / 60, minutes % 60);
  }
  return b;
}

}  // namespace repose::cli::report_format
