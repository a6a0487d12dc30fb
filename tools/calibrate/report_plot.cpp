#include "report_plot.h"

#include <sstream>

#include "gnuplot.h"

namespace repose::cli {

std::string gnuplotDataBlock(const std::string& name, const std::vector<std::vector<double>>& rows) {
  std::ostringstream s;
  s.precision(10);
  s << "$" << name << " << EOD\n";
  for (const auto& r : rows) {
    for (const double v : r) s << v << ' ';
    s << '\n';
  }
  s << "EOD\n";
  return s.str();
}

void addPlot(ReportSection& section, const std::string& caption, const std::string& script,
             const std::filesystem::path& png, nlohmann::json& report, int width, int height) {
  std::string error;
  if (renderGnuplot(script, png, error, width, height))
    section.images.push_back({caption, png, {}});
  else
    report["plot_errors"].push_back(error), section.text.push_back("(plot not made: " + error + ")");
}

}  // namespace repose::cli
