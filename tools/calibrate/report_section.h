#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

// The parts of the calibration report (tools/calibrate/calibration_report.cpp), written out as Markdown and
// as self-contained HTML.
namespace repose::cli {

struct ReportTable {
  std::string title;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

struct ReportSection {
  std::string heading;
  std::vector<std::string> text;
  std::vector<ReportTable> tables;
  /// Caption and PNG file, in WORKDIR/plots/ (Markdown links it there, HTML embeds it).
  std::vector<std::pair<std::string, std::filesystem::path>> images;
  bool gallery = false;  ///< show the images side by side as thumbnails
};

}  // namespace repose::cli
