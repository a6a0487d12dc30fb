#include "csv_table.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string_view>

namespace repose::cli {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::vector<std::string> splitRow(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.push_back(trim(cell));
      cell.clear();
    } else {
      cell += c;
    }
  }
  cells.push_back(trim(cell));
  return cells;
}

}  // namespace

CsvTable CsvTable::read(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot open for reading");
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), file.string());
}

CsvTable CsvTable::parse(const std::string& text, const std::string& origin) {
  CsvTable t;
  t.origin_ = origin;
  // Excel's "CSV UTF-8" starts the file with a byte-order mark, which would open the first name.
  constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";
  std::istringstream in(text.starts_with(kUtf8Bom) ? text.substr(kUtf8Bom.size()) : text);
  std::string line;
  std::size_t lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    if (trim(line).empty()) continue;
    auto cells = splitRow(line);
    if (t.columns_.empty()) {
      t.columns_ = std::move(cells);
      continue;
    }
    if (cells.size() > t.columns_.size())
      throw std::runtime_error(origin + ": row " + std::to_string(lineNo) + " has " + std::to_string(cells.size()) +
                               " cells, the header has " + std::to_string(t.columns_.size()));
    cells.resize(t.columns_.size());
    t.rows_.push_back(std::move(cells));
  }
  if (t.columns_.empty()) throw std::runtime_error(origin + ": empty CSV file (no header row)");
  return t;
}

bool CsvTable::hasColumn(const std::string& name) const {
  for (const auto& c : columns_)
    if (c == name) return true;
  return false;
}

std::size_t CsvTable::columnIndex(const std::string& name) const {
  for (std::size_t i = 0; i < columns_.size(); ++i)
    if (columns_[i] == name) return i;
  std::string known;
  for (const auto& c : columns_) known += (known.empty() ? "" : ", ") + c;
  throw std::runtime_error(origin_ + ": no column '" + name + "' (columns: " + known + ")");
}

double CsvTable::number(std::size_t row, std::size_t column) const {
  const std::string& s = rows_[row][column];
  const std::string where = origin_ + ": row " + std::to_string(row + 2) + ", column '" + columns_[column] + "'";
  if (s.empty()) throw std::runtime_error(where + ": empty cell");
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || errno == ERANGE) throw std::runtime_error(where + ": not a number: '" + s + "'");
  if (v != v) throw std::runtime_error(where + ": NaN is not a value");
  if (!std::isfinite(v)) throw std::runtime_error(where + ": '" + s + "' is not a finite value");
  return v;
}

std::vector<double> CsvTable::numbers(const std::string& column) const {
  const auto c = columnIndex(column);
  std::vector<double> out;
  out.reserve(rows_.size());
  for (std::size_t r = 0; r < rows_.size(); ++r) out.push_back(number(r, c));
  return out;
}

std::vector<double> CsvTable::nonEmptyNumbers(const std::string& column) const {
  const auto c = columnIndex(column);
  std::vector<double> out;
  for (std::size_t r = 0; r < rows_.size(); ++r)
    if (!rows_[r][c].empty()) out.push_back(number(r, c));
  return out;
}

}  // namespace repose::cli
