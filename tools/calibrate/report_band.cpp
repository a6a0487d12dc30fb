#include "report_band.h"

#include <sstream>
#include <string>

#include "gnuplot.h"
#include "parameter_names.h"
#include "report_format.h"
#include "report_plot.h"

namespace repose::cli {

namespace fs = std::filesystem;
using nlohmann::json;
using report_format::num;

std::string bandFixedFactors(const json& band) {
  std::string fixed;
  for (auto it = band["fixed"].begin(); it != band["fixed"].end(); ++it)
    fixed += (fixed.empty() ? "" : ", ") + it.key() + " = " + num(it.value(), "%.4g");
  return fixed;
}

void addBandPlot(ReportSection& sec, const json& band, const std::vector<std::vector<double>>& runs,
                 const std::vector<double>& chosenOnPlane, const json& chosenPredicted, const json& factors,
                 double target, const fs::path& png, json& report, const std::string& caption) {
  const json& plane = band["plane"];
  std::vector<std::vector<double>> chosen{chosenOnPlane};
  const std::string tl = num(json(target), "%.4g");
  std::string script;
  if (plane.size() == 2) {
    // One scan line per row, a blank line between them: gnuplot's contouring needs the grid's rows.
    std::ostringstream grid;
    grid.precision(10);
    grid << "$grid << EOD\n";
    for (std::size_t iy = 0; iy < band["axes"][1].size(); ++iy) {
      for (std::size_t ix = 0; ix < band["axes"][0].size(); ++ix)
        grid << band["axes"][0][ix].get<double>() << ' ' << band["axes"][1][iy].get<double>() << ' '
             << band["mean_deg"][iy][ix].get<double>() << ' ' << (band["in_band"][iy][ix].get<bool>() ? 1 : 0) << '\n';
      grid << '\n';
    }
    grid << "EOD\n";
    script = grid.str() + gnuplotDataBlock("runs", runs) + gnuplotDataBlock("chosen", chosen) + "set xlabel " +
             gnuplotQuote(factorColumn(factors, plane[0].get<std::string>())) + "\nset ylabel " +
             gnuplotQuote(factorColumn(factors, plane[1].get<std::string>())) +
             "\nset key outside bottom center horizontal\nset palette defined (0 'white', 1 '#b8e0c2')\n"
             "unset colorbox\nset cbrange [0:1]\n"
             "set contour base\nset cntrparam levels discrete " +
             tl +
             "\nunset surface\nset table $target\nsplot $grid using 1:2:3 with lines\nunset table\nunset contour\n"
             "set autoscale xfix\nset autoscale yfix\n"
             "plot $grid using 1:2:4 with image notitle, "
             "$target using 1:2 with lines lw 3 lc rgb '#c0392b' title 'predicted mean = target " +
             tl +
             "°', $runs using 1:2 with points pt 6 ps 1.3 lc rgb 'black' title 'runs (projected)', "
             "$chosen using 1:2 with points pt 7 ps 2.5 lc rgb '#1e7b34' title 'chosen'\n";
  } else {
    std::vector<std::vector<double>> line;
    const double z = band.value("quantile", 1.959963984540054);
    for (std::size_t ix = 0; ix < band["axes"][0].size(); ++ix) {
      const double m = band["mean_deg"][0][ix], sd = band["sd_deg"][0][ix];
      line.push_back({band["axes"][0][ix].get<double>(), m, m - z * sd, m + z * sd});
    }
    chosen[0].push_back(chosenPredicted.is_number() ? chosenPredicted.get<double>() : target);
    script = gnuplotDataBlock("line", line) + gnuplotDataBlock("runs", runs) + gnuplotDataBlock("chosen", chosen) +
             "set xlabel " + gnuplotQuote(factorColumn(factors, plane[0].get<std::string>())) +
             "\nset ylabel 'repose angle [deg]'\nset key outside bottom center horizontal\nset grid\n"
             "plot $line using 1:3:4 with filledcurves fc rgb '#b8e0c2' title '95 % band of the mean', "
             "$line using 1:2 with lines lw 2 lc rgb '#3b6ea8' title 'predicted mean', " +
             tl +
             " with lines dt 2 lw 2 lc rgb '#c0392b' title 'target', $runs using 1:2 with points pt 6 lc rgb "
             "'black' title 'runs', $chosen using 1:2 with points pt 7 ps 2.5 lc rgb '#1e7b34' title 'chosen'\n";
  }
  addPlot(sec, caption, script, png, report);
}

}  // namespace repose::cli
