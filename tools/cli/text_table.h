#pragma once

#include <string>
#include <vector>

namespace repose::cli {

/// Columns padded to their widest cell, the first left-aligned and the rest right-aligned, a
/// rule under the header: the human-readable form of a result table.
std::string formatTable(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);

/// A number with `significant` significant digits ("-" for NaN).
std::string formatNumber(double v, int significant = 5);
/// A P value as Design-Expert prints it: 4 decimals, "< 0.0001" below that ("-" for NaN).
std::string formatP(double p);

}  // namespace repose::cli
