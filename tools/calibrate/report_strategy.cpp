#include "report_strategy.h"

namespace repose::cli {

using nlohmann::json;

bool isSequentialReport(const json& report) {
  return report.value("strategy", std::string()) == "sequential";
}

json calibratedFactorNames(const json& report) {
  json names = json::array();
  if (isSequentialReport(report)) {
    for (const auto& f : report.value("sequential", json::object()).value("factors", json::array()))
      names.push_back(f["name"]);
    return names;
  }
  return report.value("screening", json::object()).value("significant", json::array());
}

}  // namespace repose::cli
