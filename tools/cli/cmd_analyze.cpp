#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "atomic_file.h"
#include "commands.h"
#include "csv_table.h"
#include "doe_json.h"
#include "doe_levels.h"
#include "errors.h"
#include "repose/doe/analysis.h"
#include "repose/doe/optimize.h"
#include "repose/doe/surface.h"
#include "text_table.h"

namespace repose::cli {

namespace {

struct AnalyzeOptions {
  std::string data;
  std::string response;
  std::vector<std::string> factors;
  std::string model = "linear";
  std::string levels;
  std::string saveModel;
  bool noIntercept = false;
  bool noInterceptCoded = false;
  bool noCurvature = false;
  bool json = false;
};

doe::ModelTerms modelTerms(const AnalyzeOptions& o) {
  const bool intercept = !o.noIntercept && !o.noInterceptCoded;
  if (o.model == "linear") return doe::ModelTerms::linear(o.factors, intercept);
  if (o.model == "interaction") return doe::ModelTerms::interaction(o.factors, intercept);
  if (o.model == "quadratic") return doe::ModelTerms::quadratic(o.factors, intercept);
  try {
    return doe::ModelTerms::parse(o.model, o.factors, intercept);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--model: ") + e.what() + " (or use linear, interaction, quadratic)");
  }
}

std::vector<std::vector<std::string>> coefficientRows(const std::vector<doe::CoefficientRow>& rows, bool vif) {
  std::vector<std::vector<std::string>> out;
  for (const auto& r : rows) {
    std::vector<std::string> cells{r.term, formatNumber(r.estimate, 7), formatNumber(r.stdError, 4),
                                   formatNumber(r.t, 4), formatP(r.p)};
    if (vif) cells.push_back(formatNumber(r.vif, 4));
    out.push_back(cells);
  }
  return out;
}

std::string equation(const std::string& response, const doe::Analysis& a) {
  std::ostringstream s;
  s << response << " =";
  for (std::size_t i = 0; i < a.coefficientsActual.size(); ++i) {
    const double b = a.coefficientsActual[i].estimate;
    s << (i == 0 ? " " : (b < 0 ? " - " : " + ")) << formatNumber(i == 0 ? b : std::abs(b), 7);
    if (!a.actualTerms.terms[i].isIntercept()) s << "*" << a.coefficientsActual[i].term;
  }
  return s.str();
}

void printHuman(const AnalyzeOptions& o, const doe::Analysis& a) {
  std::cout << "Response " << o.response << ": " << a.statistics.n << " runs, " << a.statistics.p << " model terms";
  if (a.curvatureTested) std::cout << ", centre points tested as curvature";
  if (a.fittedInActualUnits)
    std::cout << ", no intercept: through the origin of the actual units";
  else if (!a.terms.hasIntercept())
    std::cout << ", no intercept: through the design centre (the coded origin)";
  std::cout << "\nCoding:";
  for (const auto& f : a.factors) std::cout << " " << f.name << " [" << f.low << ", " << f.high << "] -> [-1, 1];";
  std::cout << "\n\nANOVA (partial sums of squares, " << (a.fittedInActualUnits ? "actual" : "coded") << " units)\n";
  std::vector<std::vector<std::string>> rows;
  for (const auto& r : a.anova)
    rows.push_back({r.source, formatNumber(r.ss, 6), std::to_string(r.df), formatNumber(r.ms, 6), formatNumber(r.F, 5),
                    formatP(r.p)});
  std::cout << formatTable({"Source", "Sum of squares", "df", "Mean square", "F value", "p-value"}, rows);
  const auto& s = a.statistics;
  std::cout << "\nFit statistics\n"
            << formatTable({"Statistic", "Value"}, {{"Std. dev.", formatNumber(s.residualSd)},
                                                    {"Mean", formatNumber(s.mean)},
                                                    {"C.V. %", formatNumber(s.cvPct)},
                                                    {"R-squared", formatNumber(s.r2)},
                                                    {"Adj R-squared", formatNumber(s.r2Adj)},
                                                    {"Pred R-squared", formatNumber(s.r2Pred)},
                                                    {"PRESS", formatNumber(s.press)},
                                                    {"Adeq precision", formatNumber(s.adeqPrecision)}});
  std::cout << "\nCoefficients (coded units)\n"
            << formatTable({"Term", "Estimate", "Std error", "t", "p-value", "VIF"},
                           coefficientRows(a.coefficients, true));
  std::cout << "\nCoefficients (actual units)\n"
            << formatTable({"Term", "Estimate", "Std error", "t", "p-value"},
                           coefficientRows(a.coefficientsActual, false))
            << "\n"
            << equation(o.response, a) << "\n";
  if (!a.effects.empty()) {
    std::vector<std::vector<std::string>> eff;
    for (const auto& e : a.effects)
      eff.push_back({e.term, formatNumber(e.effect, 5), formatNumber(e.ss, 6), formatNumber(e.contributionPct, 4)});
    std::cout << "\nStandardized effects (two-level design)\n"
              << formatTable({"Term", "Effect", "Sum of squares", "% contribution"}, eff);
  }
}

// Stationary point of a second-order model (coded and actual units), or null when the model has
// none (first order, singular second-order part, or terms beyond order 2).
nlohmann::json canonicalJson(const doe::Analysis& a) {
  try {
    const auto c = doe::canonicalAnalysis(doe::quadraticForm(a.terms, a.coded));
    nlohmann::json j{{"kind", c.kind}, {"stationary_value", c.stationaryValue}};
    for (std::size_t f = 0; f < a.factors.size(); ++f) {
      const double x = c.stationaryPoint(static_cast<Eigen::Index>(f));
      j["stationary_point_coded"][a.factors[f].name] = x;
      j["stationary_point_actual"][a.factors[f].name] = doe::decode(a.factors[f], x);
    }
    j["eigenvalues"] = std::vector<double>(c.eigenvalues.data(), c.eigenvalues.data() + c.eigenvalues.size());
    return j;
  } catch (const std::invalid_argument&) {
    return nullptr;
  }
}

// 1, 2, ..., n in row order: a run number that was not named run or std (Excel's "No." or
// "Index"). Such a column is not refused, only flagged: a factor set to 1..n by design is possible.
bool isRunIndex(const std::vector<double>& column) {
  if (column.size() < 3) return false;
  for (std::size_t r = 0; r < column.size(); ++r)
    if (column[r] != static_cast<double>(r + 1)) return false;
  return true;
}

void runAnalyze(AnalyzeOptions o) {
  const auto table = CsvTable::read(o.data);
  const auto y = table.numbers(o.response);
  const bool defaultFactors = o.factors.empty();
  if (defaultFactors)
    for (const auto& c : table.columns())
      if (c != o.response && c != "run" && c != "std" && c != "Run" && c != "Std") o.factors.push_back(c);
  if (o.factors.empty()) throw UsageError("--factors: the data has no factor columns besides the response");
  std::vector<std::vector<double>> columns;
  std::vector<std::string> warnings;
  for (const auto& f : o.factors) {
    columns.push_back(table.numbers(f));
    if (defaultFactors && isRunIndex(columns.back()))
      warnings.push_back("column '" + f + "' is 1, 2, ..., " + std::to_string(columns.back().size()) +
                         " in row order, a run index, and is fitted as a factor: name the factors with --factors");
  }
  for (const auto& w : warnings) std::cerr << "repose: warning: " << w << '\n';
  doe::Matrix x(y.size(), std::vector<double>(o.factors.size()));
  for (std::size_t r = 0; r < y.size(); ++r)
    for (std::size_t c = 0; c < o.factors.size(); ++c) x[r][c] = columns[c][r];
  const auto factors = o.levels.empty() ? doe::factorsFromRuns(o.factors, x)
                                        : selectFactors(readLevelsFile(o.levels), o.factors, o.levels);
  const auto terms = modelTerms(o);
  doe::AnalysisOptions options;
  options.curvature = !o.noCurvature;
  options.origin = o.noInterceptCoded ? doe::Origin::coded : doe::Origin::actual;
  const auto a = doe::analyze(x, y, factors, terms, options);
  if (!o.saveModel.empty())
    writeFileAtomically(o.saveModel, modelJson(doe::responseModel(a, o.response, y)).dump(2) + "\n");
  if (o.json) {
    auto j = analysisJson(a);
    j["response"] = o.response;
    j["canonical"] = canonicalJson(a);
    j["warnings"] = warnings;
    std::cout << j.dump(2) << '\n';
  } else {
    printHuman(o, a);
  }
}

}  // namespace

void addAnalyzeCommand(CLI::App& app) {
  auto o = std::make_shared<AnalyzeOptions>();
  auto* sub = app.add_subcommand(
      "analyze", "Fit a response-surface model to a design's results: ANOVA, fit statistics, coefficients");
  sub->add_option("data", o->data, "CSV file with one row per run")->required()->check(CLI::ExistingFile);
  sub->add_option("--response", o->response, "response column")->required();
  sub->add_option("--factors", o->factors, "factor columns (default: every column but the response, run, std)")
      ->delimiter(',');
  sub->add_option("--model", o->model, "linear, interaction, quadratic, or terms such as 'A+B+AB+A^2'")
      ->capture_default_str();
  sub->add_option("--levels", o->levels, "CSV factor,low,high giving the coding (default: each column's min and max)")
      ->check(CLI::ExistingFile);
  auto* noIntercept = sub->add_flag("--no-intercept", o->noIntercept,
                                    "fit without an intercept, through the origin of the actual units (R's y ~ x - 1)");
  sub->add_flag("--no-intercept-coded", o->noInterceptCoded,
                "fit without an intercept in coded units, through the design centre")
      ->excludes(noIntercept);
  sub->add_flag("--no-curvature", o->noCurvature, "pool centre points of a two-level design into the fit");
  sub->add_option("--save-model", o->saveModel, "write the fitted model as JSON for 'repose optimize'");
  sub->add_flag("--json", o->json, "print JSON");
  sub->callback([o] { runAnalyze(*o); });
}

}  // namespace repose::cli
