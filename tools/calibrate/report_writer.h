#pragma once

#include <string>
#include <vector>

#include "report_section.h"

// The calibration report's sections as text: Markdown and self-contained HTML.
namespace repose::cli {

/// The anchor of a heading: its ASCII letters and digits in lower case, runs of anything else
/// as one '-' ("Screening (Plackett–Burman)" → "screening-plackett-burman").
std::string anchorOf(const std::string& heading);

/// The sections under a title and an intro line; a table of contents (links to every section
/// but the first) follows the first section, the summary.
std::string reportMarkdown(const std::vector<ReportSection>& sections, const std::string& intro);

/// The same as one HTML file with every picture embedded (base64 PNG); galleries in two
/// columns of equal width, wide tables scrolled inside their box.
std::string reportHtml(const std::vector<ReportSection>& sections, const std::string& intro);

}  // namespace repose::cli
