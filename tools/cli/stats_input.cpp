#include "stats_input.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "csv_table.h"
#include "errors.h"

namespace repose::cli {

namespace {

void requireSource(const StatsInput& in) {
  if (!in.columns.empty() && in.file.empty())
    throw UsageError("--column needs a CSV file: repose stats <test> FILE.csv --column NAME");
  if (!in.file.empty() && in.columns.empty()) throw UsageError(in.file + ": name the data with --column NAME");
}

std::vector<NamedSample> fromColumns(const StatsInput& in, bool aligned) {
  std::vector<NamedSample> out;
  if (in.columns.empty()) return out;
  const CsvTable table = CsvTable::read(in.file);
  for (const auto& c : in.columns) {
    auto values = aligned ? table.numbers(c) : table.nonEmptyNumbers(c);
    if (values.empty()) throw std::runtime_error(in.file + ": column '" + c + "' has no values");
    out.push_back({c, std::move(values)});
  }
  return out;
}

}  // namespace

std::vector<double> parseNumberList(const std::string& text, const std::string& option) {
  std::vector<double> out;
  std::stringstream s(text);
  std::string item;
  while (std::getline(s, item, ',')) {
    const auto b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
    const std::string v = b == std::string::npos ? "" : item.substr(b, e - b + 1);
    if (v.empty()) throw UsageError(option + ": empty entry in '" + text + "'");
    errno = 0;
    char* end = nullptr;
    const double d = std::strtod(v.c_str(), &end);
    if (end != v.c_str() + v.size() || errno == ERANGE) throw UsageError(option + ": '" + v + "' is not a number");
    if (!std::isfinite(d)) throw UsageError(option + ": '" + v + "' is not a finite number");
    out.push_back(d);
  }
  if (out.empty()) throw UsageError(option + ": no values given");
  return out;
}

namespace {

std::vector<NamedSample> gather(const StatsInput& in, bool aligned) {
  requireSource(in);
  auto out = fromColumns(in, aligned);
  for (std::size_t i = 0; i < in.valueLists.size(); ++i)
    out.push_back({"values " + std::to_string(i + 1), parseNumberList(in.valueLists[i], "--values")});
  if (out.empty()) throw UsageError("no data: give FILE.csv --column NAME, or --values 1.2,3.4,...");
  return out;
}

}  // namespace

std::vector<NamedSample> readSamples(const StatsInput& in) {
  return gather(in, false);
}

std::vector<NamedSample> readAlignedColumns(const StatsInput& in) {
  auto out = gather(in, true);
  for (const auto& s : out)
    if (s.values.size() != out[0].values.size())
      throw UsageError("'" + s.name + "' has " + std::to_string(s.values.size()) + " values, '" + out[0].name +
                       "' has " + std::to_string(out[0].values.size()) + ": rows must line up");
  return out;
}

std::vector<std::pair<std::string, doe::SampleSummary>> readSummaries(const StatsInput& in) {
  std::vector<std::pair<std::string, doe::SampleSummary>> out;
  for (std::size_t i = 0; i < in.summaries.size(); ++i) {
    const auto v = parseNumberList(in.summaries[i], "--summary");
    if (v.size() != 3 || v[2] < 1 || v[2] != std::floor(v[2]) || v[1] < 0)
      throw UsageError("--summary: expected MEAN,VARIANCE,N with VARIANCE >= 0 and a whole N >= 1, got '" +
                       in.summaries[i] + "'");
    out.push_back({"summary " + std::to_string(i + 1), doe::SampleSummary{static_cast<std::size_t>(v[2]), v[0], v[1]}});
  }
  return out;
}

}  // namespace repose::cli
