#include "stats_output.h"

#include <cmath>
#include <cstdio>
#include <iostream>

namespace repose::cli {

namespace {

std::string scalar(const nlohmann::ordered_json& v) {
  if (v.is_null()) return "undefined";
  if (v.is_number_float()) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.6g", v.get<double>());
    return buf;
  }
  if (v.is_string()) return v.get<std::string>();
  if (v.is_array()) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + scalar(v[i]);
    return s + "]";
  }
  return v.dump();
}

bool isTable(const nlohmann::ordered_json& v) {
  return v.is_array() && !v.empty() && v[0].is_object();
}

void printObject(const nlohmann::ordered_json& o, int indent) {
  std::size_t width = 0;
  for (const auto& [k, v] : o.items())
    if (!v.is_object() && !isTable(v)) width = std::max(width, k.size());
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  for (const auto& [k, v] : o.items()) {
    if (k == "test" || (indent > 2 && k == "name")) continue;
    if (v.is_object()) {
      std::cout << pad << k << ":\n";
      printObject(v, indent + 2);
    } else if (isTable(v)) {
      // Rows of a table are headed by their sample's name when they have one.
      for (const auto& row : v) {
        std::string head = k;
        if (row.contains("name")) head = row["name"].get<std::string>();
        std::cout << pad << head << ":\n";
        printObject(row, indent + 2);
      }
    } else {
      std::cout << pad << k << std::string(width - k.size() + 2, ' ') << scalar(v) << '\n';
    }
  }
}

}  // namespace

void printStatsResult(const std::string& title, const nlohmann::ordered_json& result, bool json) {
  if (json) {
    std::cout << result.dump(2) << '\n';
    return;
  }
  std::cout << title << '\n';
  printObject(result, 2);
}

}  // namespace repose::cli
