#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "repose/doe/coding.h"

namespace repose::cli {

/// Factor levels from a CSV file with columns factor, low, high (one row per factor), e.g.
/// `A,0.27,0.60`. Errors name the file, row and column.
std::vector<doe::Factor> readLevelsFile(const std::filesystem::path& file);

/// The factors of `names` from `levels`, in the order of `names`; throws naming a missing one.
std::vector<doe::Factor> selectFactors(const std::vector<doe::Factor>& levels, const std::vector<std::string>& names,
                                       const std::string& origin);

}  // namespace repose::cli
