#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

// The parts of the calibration report (tools/calibrate/calibration_report.cpp), written out as Markdown and
// as self-contained HTML (report_writer.h).
namespace repose::cli {

struct ReportTable {
  ReportTable(std::string title = {}, std::vector<std::string> header = {},
              std::vector<std::vector<std::string>> rows = {})
      : title(std::move(title)), header(std::move(header)), rows(std::move(rows)) {}

  std::string title;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  /// Cells that link somewhere: (row, column) → a path relative to the workdir.
  std::map<std::pair<std::size_t, std::size_t>, std::string> links;
};

/// A picture: PNG file in WORKDIR/plots/ (Markdown links it there, HTML embeds it), with links
/// (text, path relative to the workdir) to the files it was made from.
struct ReportImage {
  std::string caption;
  std::filesystem::path png;
  std::vector<std::pair<std::string, std::string>> links;
};

struct ReportSection {
  ReportSection(std::string heading = {}, std::vector<std::string> text = {}, std::vector<ReportTable> tables = {},
                std::vector<ReportImage> images = {}, bool gallery = false)
      : heading(std::move(heading)),
        text(std::move(text)),
        tables(std::move(tables)),
        images(std::move(images)),
        gallery(gallery) {}

  std::string heading;
  std::vector<std::string> text;  ///< paragraphs after the tables
  std::vector<ReportTable> tables;
  std::vector<ReportImage> images;
  bool gallery = false;  ///< show the images side by side, two to a row
  /// Shown first and set apart: what a reader must not miss (a response that misses the target).
  std::vector<std::string> warnings;
  /// Paragraphs before the tables.
  std::vector<std::string> lead;
};

}  // namespace repose::cli
