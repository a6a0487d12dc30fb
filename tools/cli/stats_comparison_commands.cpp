// `repose stats` tests that compare samples: ftest, ttest, anova.
#include <cmath>

#include "csv_table.h"
#include "errors.h"
#include "repose/doe/stats.h"
#include "stats_commands.h"
#include "stats_output.h"

namespace repose::cli {

namespace {

using Json = nlohmann::ordered_json;

struct Summarized {
  std::string name;
  doe::SampleSummary summary;
  std::vector<double> values;  // empty for --summary input
};

// Samples from columns and --values, then --summary triples, each with its summary statistics.
std::vector<Summarized> summarizedSamples(const StatsInput& in) {
  std::vector<Summarized> out;
  if (!in.columns.empty() || !in.valueLists.empty() || !in.file.empty())
    for (auto& s : readSamples(in)) out.push_back({s.name, doe::summarize(s.values), s.values});
  for (auto& [name, s] : readSummaries(in)) out.push_back({name, s, {}});
  if (out.empty())
    throw UsageError("no data: give FILE.csv --column NAME, --values 1.2,3.4,... or --summary MEAN,VARIANCE,N");
  return out;
}

Json samplesJson(const std::vector<Summarized>& s) {
  Json a = Json::array();
  for (const auto& x : s)
    a.push_back({{"name", x.name}, {"n", x.summary.n}, {"mean", x.summary.mean}, {"variance", x.summary.variance}});
  return a;
}

const char* kindName(doe::TTestKind k) {
  switch (k) {
    case doe::TTestKind::Welch:
      return "welch_t";
    case doe::TTestKind::Pooled:
      return "pooled_t";
    case doe::TTestKind::Paired:
      return "paired_t";
    default:
      return "one_sample_t";
  }
}

const char* kindTitle(doe::TTestKind k) {
  switch (k) {
    case doe::TTestKind::Welch:
      return "Welch two-sample t-test (unequal variances)";
    case doe::TTestKind::Pooled:
      return "Two-sample t-test (pooled variance)";
    case doe::TTestKind::Paired:
      return "Paired t-test";
    default:
      return "One-sample t-test";
  }
}

}  // namespace

void runStatsFTest(const StatsOptions& o) {
  const auto s = summarizedSamples(o.input);
  if (s.size() != 2) throw UsageError("stats ftest takes two samples, got " + std::to_string(s.size()));
  const auto r = doe::varianceFTest(s[0].summary, s[1].summary, {o.ratio, o.confidence, o.alpha});
  Json j{{"test", "f_test_variances"}, {"samples", samplesJson(s)}, {"F", r.F}, {"df1", r.df1}, {"df2", r.df2}};
  j["variance_ratio"] = r.varianceRatio;
  j["p_lower"] = r.pLower;
  j["p_upper"] = r.pUpper;
  j["p_two_sided"] = r.pTwoSided;
  j["p_one_sided_excel"] = r.pOneSidedExcel;
  j["F_critical_one_sided_excel"] = r.criticalOneSidedExcel;
  j["F_critical_lower"] = r.criticalLower;
  j["F_critical_upper"] = r.criticalUpper;
  j["F_critical_two_sided"] = {r.criticalTwoSidedLower, r.criticalTwoSidedUpper};
  j["conf_int"] = {r.confidenceInterval[0], r.confidenceInterval[1]};
  j["confidence"] = r.confidence;
  j["alpha"] = r.alpha;
  if (o.excel && !o.json) {
    // Excel ToolPak's "F-Test Two-Sample for Variances" layout (the paper's Table 15).
    Json e{{"Mean", {s[0].summary.mean, s[1].summary.mean}},
           {"Variance", {s[0].summary.variance, s[1].summary.variance}},
           {"Observations", {s[0].summary.n, s[1].summary.n}},
           {"df", {r.df1, r.df2}},
           {"F", r.F},
           {r.F < 1 ? "P(F<=f) one-tail" : "P(F>f) one-tail", r.pOneSidedExcel},
           {"F Critical one-tail", r.criticalOneSidedExcel}};
    printStatsResult("F-Test Two-Sample for Variances (Excel layout): " + s[0].name + " vs " + s[1].name, e, false);
    return;
  }
  printStatsResult("F-test of two variances", j, o.json);
}

void runStatsTTest(const StatsOptions& o) {
  const doe::TTestOptions to{o.mu.value_or(0), o.confidence, o.alpha, o.excel};
  if (o.paired && o.pooled) throw UsageError("stats ttest: choose one of --paired and --pooled");
  const auto s = summarizedSamples(o.input);
  doe::TTest r;
  if (s.size() == 1) {
    if (o.paired || o.pooled) throw UsageError("stats ttest: --paired and --pooled need two samples");
    if (!o.mu) throw UsageError("stats ttest: one sample needs --mu, the hypothesised mean");
    r = doe::oneSampleTTest(s[0].summary, to);
  } else if (s.size() == 2) {
    if (o.paired) {
      if (s[0].values.empty() || s[1].values.empty())
        throw UsageError("stats ttest --paired needs the values, not --summary");
      r = doe::pairedTTest(s[0].values, s[1].values, to);
    } else {
      r = o.pooled ? doe::pooledTTest(s[0].summary, s[1].summary, to) : doe::welchTTest(s[0].summary, s[1].summary, to);
    }
  } else {
    throw UsageError("stats ttest takes one or two samples, got " + std::to_string(s.size()));
  }
  Json j{{"test", kindName(r.kind)}, {"samples", samplesJson(s)}, {"t", r.t}, {"df", r.df}};
  if (r.kind == doe::TTestKind::Welch) {
    j["df_satterthwaite"] = r.dfSatterthwaite;
    j["excel_rounded_df"] = o.excel;
  }
  j["estimate"] = r.estimate;
  j["mu"] = r.mu;
  j["std_error"] = r.standardError;
  j["p_two_sided"] = r.pTwoSided;
  j["p_one_sided"] = r.pOneSided;
  j["p_less"] = r.pLess;
  j["p_greater"] = r.pGreater;
  j["t_critical_two_sided"] = r.criticalTwoSided;
  j["t_critical_one_sided"] = r.criticalOneSided;
  j["conf_int"] = {r.confidenceInterval[0], r.confidenceInterval[1]};
  j["confidence"] = r.confidence;
  j["alpha"] = r.alpha;
  printStatsResult(
      std::string(kindTitle(r.kind)) + (o.excel && r.kind == doe::TTestKind::Welch ? " (Excel: df rounded)" : ""), j,
      o.json);
}

void runStatsAnova(const StatsOptions& o) {
  doe::OneWayAnova a;
  if (!o.input.group.empty()) {
    if (o.input.file.empty() || o.input.columns.size() != 1)
      throw UsageError("stats anova --group G needs FILE.csv and exactly one --column with the values");
    const CsvTable table = CsvTable::read(o.input.file);
    const auto values = table.numbers(o.input.columns[0]);
    const auto g = table.columnIndex(o.input.group);
    std::vector<std::string> labels;
    for (std::size_t r = 0; r < table.rowCount(); ++r) {
      if (table.cell(r, g).empty())
        throw std::runtime_error(o.input.file + ": row " + std::to_string(r + 2) + ", column '" + o.input.group +
                                 "': empty cell");
      labels.push_back(table.cell(r, g));
    }
    a = doe::oneWayAnova(values, labels);
  } else {
    const auto samples = readSamples(o.input);
    std::vector<std::vector<double>> groups;
    std::vector<std::string> names;
    for (const auto& s : samples) {
      groups.push_back(s.values);
      names.push_back(s.name);
    }
    a = doe::oneWayAnova(groups, names);
  }
  auto source = [](const doe::OneWayAnova::Source& s, bool withMs) {
    // Degrees of freedom of a one-way ANOVA are counts: whole numbers, as analyze's.
    Json j{{"ss", s.sumOfSquares}, {"df", std::llround(s.df)}};
    if (withMs) j["ms"] = s.meanSquare;
    return j;
  };
  Json groups = Json::array();
  for (const auto& g : a.groups)
    groups.push_back({{"name", g.label},
                      {"n", g.n},
                      {"mean", g.mean},
                      {"variance", std::isfinite(g.variance) ? Json(g.variance) : Json(nullptr)}});
  Json j{{"test", "oneway_anova"},
         {"between", source(a.between, true)},
         {"within", source(a.within, true)},
         {"total", source(a.total, false)},
         {"F", a.F},
         {"p", a.p},
         {"r2", a.rSquared},
         {"residual_sd", a.residualSd},
         {"groups", groups}};
  printStatsResult("One-way ANOVA", j, o.json);
}

}  // namespace repose::cli
