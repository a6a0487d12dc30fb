#pragma once

#include <nlohmann/json.hpp>

#include "report_section.h"

namespace repose::cli {

/// report.json's provenance: {"written_utc", "repose_version", "commit", "machine": {"logical_cpus",
/// "usable_cpus", "cpu_model"}}, of this build and the machine writing the report.
nlohmann::json provenanceJson();

/// "Provenance and cost": when, by which build, on which machine; per stage its runs (executed
/// in this call, found finished, failed), wall time and the runs' summed CPU and wall time
/// (report.json timing), the totals, and whether this call resumed an earlier one.
ReportSection provenanceSection(const nlohmann::json& report);

}  // namespace repose::cli
