#pragma once

#include <string>
#include <vector>

#include "repose/doe/stats_describe.h"

// Where `repose stats` gets its data: columns of a CSV file (a column's values are its non-empty
// cells, so samples of different lengths can sit side by side), value lists on the command line
// and published summary statistics. Errors name the file, column, row or option.
namespace repose::cli {

struct StatsInput {
  std::string file;                     ///< CSV file (optional when --values or --summary is used)
  std::vector<std::string> columns;     ///< --column, repeatable
  std::vector<std::string> valueLists;  ///< --values 1.2,3.4,..., repeatable
  std::vector<std::string> summaries;   ///< --summary MEAN,VARIANCE,N, repeatable (F- and t-tests)
  std::string group;                    ///< --group: column of group labels (ANOVA)
};

struct NamedSample {
  std::string name;            ///< column name, or "values 1", "values 2", ...
  std::vector<double> values;  ///< the sample
};

/// The samples named by --column (non-empty cells, in file order) then --values, in order.
/// Throws UsageError when no data are given or --column lacks a file; runtime_error for a missing
/// column, a bad cell, or a column without values.
std::vector<NamedSample> readSamples(const StatsInput& input);

/// Columns read row by row (every cell must be a number: an empty cell is an error naming its row).
std::vector<NamedSample> readAlignedColumns(const StatsInput& input);

/// --summary MEAN,VARIANCE,N triples, named "summary 1", ...
std::vector<std::pair<std::string, doe::SampleSummary>> readSummaries(const StatsInput& input);

/// "1.2,3.4,5" as numbers; `option` names the option in errors (UsageError).
std::vector<double> parseNumberList(const std::string& text, const std::string& option);

}  // namespace repose::cli
