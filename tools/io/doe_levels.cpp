#include "doe_levels.h"

#include <stdexcept>

#include "csv_table.h"

namespace repose::cli {

std::vector<doe::Factor> readLevelsFile(const std::filesystem::path& file) {
  const auto table = CsvTable::read(file);
  const auto names = table.columnIndex("factor");
  const auto low = table.numbers("low"), high = table.numbers("high");
  std::vector<doe::Factor> factors;
  for (std::size_t r = 0; r < table.rowCount(); ++r) {
    const std::string& name = table.cell(r, names);
    const std::string where = file.string() + ": row " + std::to_string(r + 2) + ": ";
    if (name.empty()) throw std::runtime_error(where + "empty factor name");
    if (!(low[r] < high[r]))
      throw std::runtime_error(where + "factor '" + name + "': low (" + table.cell(r, table.columnIndex("low")) +
                               ") must be below high (" + table.cell(r, table.columnIndex("high")) + ")");
    for (const auto& f : factors)
      if (f.name == name) throw std::runtime_error(where + "factor '" + name + "' listed twice");
    factors.push_back({name, low[r], high[r]});
  }
  if (factors.empty()) throw std::runtime_error(file.string() + ": no factor rows");
  return factors;
}

std::vector<doe::Factor> selectFactors(const std::vector<doe::Factor>& levels, const std::vector<std::string>& names,
                                       const std::string& origin) {
  std::vector<doe::Factor> out;
  for (const auto& n : names) {
    bool found = false;
    for (const auto& f : levels)
      if (f.name == n) {
        out.push_back(f);
        found = true;
      }
    if (!found) throw std::runtime_error(origin + ": no levels for factor '" + n + "'");
  }
  return out;
}

}  // namespace repose::cli
