#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace repose::cli {

/// A CSV file read as text: a header row of column names and data rows. Cells are trimmed;
/// quoted cells ("a,b") are supported; a UTF-8 byte-order mark before the header is skipped.
/// Errors name the file, the row (1-based, header = 1) and the column.
class CsvTable {
 public:
  /// Reads a file. Throws std::runtime_error if it cannot be read, is empty, or a row has more
  /// cells than the header.
  static CsvTable read(const std::filesystem::path& file);
  /// Parses text; `origin` names the source in error messages.
  static CsvTable parse(const std::string& text, const std::string& origin);

  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t rowCount() const { return rows_.size(); }
  const std::string& cell(std::size_t row, std::size_t column) const { return rows_.at(row).at(column); }

  /// Index of a column. Throws naming the column and listing those that exist.
  std::size_t columnIndex(const std::string& name) const;
  bool hasColumn(const std::string& name) const;

  /// Every cell of a column as a number; an empty, non-numeric or non-finite (NaN, inf) cell is an
  /// error naming it.
  std::vector<double> numbers(const std::string& column) const;
  /// The non-empty cells of a column as numbers (samples of different lengths side by side).
  std::vector<double> nonEmptyNumbers(const std::string& column) const;

 private:
  double number(std::size_t row, std::size_t column) const;

  std::string origin_;
  std::vector<std::string> columns_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace repose::cli
