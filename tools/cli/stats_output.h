#pragma once

#include <string>

#include <nlohmann/json.hpp>

// `repose stats` results are built once as ordered JSON whose keys name the statistics as the
// literature does (W, D, A, t, F, df, p_two_sided, ...); --json prints it, otherwise the same
// keys are printed as an aligned, human-readable list under a title.
namespace repose::cli {

void printStatsResult(const std::string& title, const nlohmann::ordered_json& result, bool json);

}  // namespace repose::cli
