#include "discharge_log.h"

#include <stdexcept>

#include "csv_table.h"

namespace repose::cli {

namespace {

std::string unitOf(const std::string& column) {
  if (column.size() > 3 && column.ends_with("_kg")) return "kg";
  if (column.size() > 2 && column.ends_with("_g")) return "g";
  return "";
}

}  // namespace

DischargeLog readDischargeLog(const std::filesystem::path& file, const DischargeLogColumns& columns) {
  const CsvTable t = CsvTable::read(file);
  std::string mass;
  if (columns.mass) {
    mass = *columns.mass;
  } else {
    for (const char* name : {"mass_g", "mass_kg"})
      if (t.hasColumn(name)) mass = name;
    if (mass.empty()) t.columnIndex("mass_g");  // throws, listing the columns there are
  }
  const std::string unit = columns.massUnit.value_or(unitOf(mass));
  if (unit != "g" && unit != "kg")
    throw std::runtime_error(file.string() + ": the unit of column '" + mass +
                             "' is not known: name it …_g or …_kg, or give the unit (g or kg)");
  DischargeLog log{file, t.numbers(columns.time), t.numbers(mass)};
  if (unit == "kg")
    for (double& m : log.massG) m *= 1000;
  if (log.timeS.size() < 3)
    throw std::runtime_error(file.string() + ": " + std::to_string(log.timeS.size()) +
                             " samples; a discharge log needs at least 3");
  return log;
}

doe::SteadyRate dischargeRate(const DischargeLog& log, double lowFraction, double highFraction) {
  try {
    return doe::steadyRate(log.timeS, log.massG, lowFraction, highFraction);
  } catch (const doe::TimeNotIncreasing& e) {
    throw std::runtime_error(log.file.string() + ": row " + std::to_string(e.index + 2) + ": " + e.what());
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(log.file.string() + ": " + e.what());
  }
}

}  // namespace repose::cli
