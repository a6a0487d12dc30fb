#pragma once

#include <optional>
#include <string>

#include "stats_input.h"

// The `repose stats <test>` subcommands: one options struct for all of them (each test reads the
// fields it needs) and one run function per test. cmd_stats.cpp wires them to CLI11.
namespace repose::cli {

struct StatsOptions {
  StatsInput input;
  bool json = false;
  int quantileType = 7;                   ///< describe, outliers: R quantile type 1..9
  std::optional<double> mean, sd;         ///< ks: reference normal distribution
  std::string alternative = "two-sided";  ///< ks: two-sided, less, greater
  bool exact = false, asymptotic = false;
  double alpha = 0.05, confidence = 0.95;
  double ratio = 1;          ///< ftest: hypothesised variance ratio
  std::optional<double> mu;  ///< ttest: hypothesised mean / difference
  bool paired = false, pooled = false, excel = false;
  std::string method;               ///< outliers: tukey or mahalanobis (default by column count)
  double inner = 1.5, outer = 3.0;  ///< outliers: Tukey fence coefficients
  bool hinges = false;              ///< outliers: Tukey's hinges (R boxplot.stats)
  double probability = 0.975;       ///< outliers: Mahalanobis cut-off quantile
  std::string cutoff = "chisq";     ///< outliers: chisq or beta
};

void runStatsDescribe(const StatsOptions& o);
void runStatsShapiro(const StatsOptions& o);
void runStatsLilliefors(const StatsOptions& o);
void runStatsAndersonDarling(const StatsOptions& o);
void runStatsKolmogorovSmirnov(const StatsOptions& o);
void runStatsFTest(const StatsOptions& o);
void runStatsTTest(const StatsOptions& o);
void runStatsAnova(const StatsOptions& o);
void runStatsOutliers(const StatsOptions& o);

}  // namespace repose::cli
