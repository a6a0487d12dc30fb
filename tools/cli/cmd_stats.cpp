#include <functional>
#include <memory>

#include "commands.h"
#include "stats_commands.h"

namespace repose::cli {

namespace {

CLI::App* addTest(CLI::App& stats, const std::string& name, const std::string& what, void (*run)(const StatsOptions&),
                  std::shared_ptr<StatsOptions>& o) {
  o = std::make_shared<StatsOptions>();
  auto* sub = stats.add_subcommand(name, what);
  sub->add_option("file", o->input.file, "CSV file with a header row");
  sub->add_option("--column", o->input.columns, "column of the CSV file (repeat for more samples)")
      ->allow_extra_args(false);
  sub->add_option("--values", o->input.valueLists, "values on the command line, e.g. 1.2,3.4 (repeat for more samples)")
      ->allow_extra_args(false);
  sub->add_flag("--json", o->json, "print JSON");
  auto opts = o;
  sub->callback([opts, run] { run(*opts); });
  return sub;
}

void addLevels(CLI::App* sub, StatsOptions& o) {
  sub->add_option("--alpha", o.alpha, "significance level of the critical values")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  sub->add_option("--confidence", o.confidence, "confidence level of the interval")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  sub->add_option("--summary", o.input.summaries, "summary statistics MEAN,VARIANCE,N of a sample (repeatable)")
      ->allow_extra_args(false);
}

}  // namespace

void addStatsCommand(CLI::App& app) {
  auto* stats =
      app.add_subcommand("stats", "Statistical tests on CSV columns or values (normality, F, t, ANOVA, outliers)");
  stats->require_subcommand(1);
  std::shared_ptr<StatsOptions> o;

  auto* describe =
      addTest(*stats, "describe", "n, mean, SD, variance, min, max, quartiles, CV of each sample", runStatsDescribe, o);
  describe->add_option("--quantile-type", o->quantileType, "R quantile type 1..9 for the quartiles")
      ->capture_default_str()
      ->check(CLI::Range(1, 9));

  addTest(*stats, "shapiro", "Shapiro-Wilk normality test (Royston's AS R94, as R shapiro.test)", runStatsShapiro, o);
  addTest(*stats, "lilliefors", "Lilliefors (KS with estimated mean, SD) normality test, as nortest::lillie.test",
          runStatsLilliefors, o);
  addTest(*stats, "ad", "Anderson-Darling normality test, as nortest::ad.test", runStatsAndersonDarling, o);

  auto* ks = addTest(*stats, "ks", "Kolmogorov-Smirnov test: one sample vs a normal (--mean, --sd), or two samples",
                     runStatsKolmogorovSmirnov, o);
  ks->add_option("--mean", o->mean, "mean of the reference normal distribution");
  ks->add_option("--sd", o->sd, "standard deviation of the reference normal distribution");
  ks->add_option("--alternative", o->alternative, "two-sided, less or greater")
      ->capture_default_str()
      ->check(CLI::IsMember({"two-sided", "less", "greater"}));
  ks->add_flag("--exact", o->exact, "exact p-value");
  ks->add_flag("--asymptotic", o->asymptotic, "asymptotic p-value");

  auto* f = addTest(*stats, "ftest", "F-test of two variances (R var.test, Excel F.TEST / F-Test Two-Sample)",
                    runStatsFTest, o);
  addLevels(f, *o);
  f->add_option("--ratio", o->ratio, "hypothesised variance ratio")->capture_default_str()->check(CLI::PositiveNumber);
  f->add_flag("--excel", o->excel, "show Excel ToolPak's one-tail P and critical value");

  auto* t = addTest(*stats, "ttest", "t-test: Welch (default), pooled, paired or one-sample", runStatsTTest, o);
  addLevels(t, *o);
  t->add_option("--mu", o->mu, "hypothesised mean (one sample) or mean difference (two samples)");
  t->add_flag("--paired", o->paired, "paired test on the differences of two equally long samples");
  t->add_flag("--pooled", o->pooled, "pooled-variance (equal variances) test");
  t->add_flag("--excel", o->excel, "round Welch's df as Excel's ToolPak does");

  auto* anova = addTest(*stats, "anova", "one-way ANOVA of groups: --column X --group G, or one sample per group",
                        runStatsAnova, o);
  anova->add_option("--group", o->input.group, "column of group labels, rows aligned with --column");

  auto* out =
      addTest(*stats, "outliers", "outliers: Tukey fences for one sample, Mahalanobis distance for several columns",
              runStatsOutliers, o);
  out->add_option("--method", o->method, "tukey or mahalanobis (default: tukey for one column, else mahalanobis)")
      ->check(CLI::IsMember({"tukey", "mahalanobis"}));
  out->add_option("--quantile-type", o->quantileType, "R quantile type 1..9 for the quartiles")
      ->capture_default_str()
      ->check(CLI::Range(1, 9));
  out->add_flag("--hinges", o->hinges, "Tukey's hinges (R fivenum, boxplot.stats) instead of quantiles");
  out->add_option("--inner", o->inner, "inner fence coefficient k (q1 - k IQR, q3 + k IQR)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  out->add_option("--outer", o->outer, "outer fence coefficient")->capture_default_str()->check(CLI::PositiveNumber);
  out->add_option("--probability", o->probability, "quantile of the Mahalanobis cut-off")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  out->add_option("--cutoff", o->cutoff, "chisq (chi-square) or beta (in-sample, Hotelling)")
      ->capture_default_str()
      ->check(CLI::IsMember({"chisq", "beta"}));
}

}  // namespace repose::cli
