#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "repose/doe/steady_rate.h"

// A lab discharge experiment's scale log (docs/DISCHARGE.md): the mass under the orifice
// against time, read from CSV, and its steady flow rate, as a calibration's target or as
// `repose discharge` reports it.
namespace repose::cli {

/// Which columns hold the log and in which unit the mass is.
struct DischargeLogColumns {
  std::string time = "time_s";
  /// Null: "mass_g" or "mass_kg", whichever the file has.
  std::optional<std::string> mass;
  /// "g" or "kg"; null: from the mass column's name (…_g, …_kg).
  std::optional<std::string> massUnit;
};

struct DischargeLog {
  std::filesystem::path file;
  std::vector<double> timeS;
  std::vector<double> massG;  ///< in grams whatever the file's unit
};

/// Reads a log. Errors name the file, and the row for a bad cell or a time that does not increase.
DischargeLog readDischargeLog(const std::filesystem::path& file, const DischargeLogColumns& columns = {});

/// The steady rate of a log [g/s] over the window's fractions of the mass's rise. Errors name
/// the file (and the row of a time that does not increase).
doe::SteadyRate dischargeRate(const DischargeLog& log, double lowFraction = 0.2, double highFraction = 0.8);

}  // namespace repose::cli
