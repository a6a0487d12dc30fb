// `repose stats` tests of single samples: describe, shapiro, lilliefors, ad, ks, outliers.
#include <cmath>
#include <cstdio>
#include <functional>

#include "errors.h"
#include "repose/doe/stats.h"
#include "stats_commands.h"
#include "stats_output.h"

namespace repose::cli {

namespace {

using Json = nlohmann::ordered_json;

Json number(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

// Runs `test` on every sample and reports {"test": name, "results": [...]}.
void perSample(const StatsOptions& o, const std::string& name, const std::string& title,
               const std::function<Json(const NamedSample&)>& test) {
  Json j{{"test", name}, {"results", Json::array()}};
  for (const auto& s : readSamples(o.input)) {
    Json r{{"name", s.name}};
    r.update(test(s));
    j["results"].push_back(r);
  }
  printStatsResult(title, j, o.json);
}

doe::Alternative alternativeOf(const std::string& a) {
  return a == "less" ? doe::Alternative::Less : a == "greater" ? doe::Alternative::Greater : doe::Alternative::TwoSided;
}

Json ksJson(const doe::KolmogorovSmirnov& r, const std::string& alternative) {
  Json j{{"n", r.n1}};
  if (r.n2 > 0) j["n2"] = r.n2;
  j["alternative"] = alternative;
  j[r.alternative == doe::Alternative::TwoSided ? "D" : r.alternative == doe::Alternative::Greater ? "D+" : "D-"] = r.D;
  j["p"] = r.p;
  j["exact"] = r.exact;
  j["ties"] = r.ties;
  return j;
}

std::vector<std::size_t> oneBased(const std::vector<std::size_t>& v) {
  std::vector<std::size_t> out;
  for (auto i : v) out.push_back(i + 1);
  return out;
}

}  // namespace

void runStatsDescribe(const StatsOptions& o) {
  const auto type = static_cast<doe::QuantileType>(o.quantileType);
  perSample(o, "describe", "Descriptive statistics (quartiles: R type " + std::to_string(o.quantileType) + ")",
            [&](const NamedSample& s) {
              const auto d = doe::describe(s.values, type);
              return Json{{"n", d.n},     {"mean", d.mean}, {"sd", number(d.sd)}, {"variance", number(d.variance)},
                          {"min", d.min}, {"q1", d.q1},     {"median", d.median}, {"q3", d.q3},
                          {"max", d.max}, {"iqr", d.iqr},   {"cv", number(d.cv)}, {"quantile_type", o.quantileType}};
            });
}

void runStatsShapiro(const StatsOptions& o) {
  perSample(o, "shapiro_wilk", "Shapiro-Wilk normality test (Royston 1995, AS R94)", [](const NamedSample& s) {
    const auto r = doe::shapiroWilk(s.values);
    return Json{{"n", r.n}, {"W", r.W}, {"p", r.p}};
  });
}

void runStatsLilliefors(const StatsOptions& o) {
  perSample(o, "lilliefors", "Lilliefors (Kolmogorov-Smirnov) normality test", [](const NamedSample& s) {
    const auto r = doe::lilliefors(s.values);
    return Json{{"n", r.n}, {"D", r.D}, {"p", r.p}};
  });
}

void runStatsAndersonDarling(const StatsOptions& o) {
  perSample(o, "anderson_darling", "Anderson-Darling normality test", [](const NamedSample& s) {
    const auto r = doe::andersonDarling(s.values);
    return Json{{"n", r.n}, {"A", r.A}, {"A_modified", r.AModified}, {"p", r.p}};
  });
}

void runStatsKolmogorovSmirnov(const StatsOptions& o) {
  if (o.exact && o.asymptotic) throw UsageError("stats ks: choose one of --exact and --asymptotic");
  const doe::KsOptions ko{alternativeOf(o.alternative), o.exact        ? doe::KsMethod::Exact
                                                        : o.asymptotic ? doe::KsMethod::Asymptotic
                                                                       : doe::KsMethod::Auto};
  if (o.mean.has_value() != o.sd.has_value())
    throw UsageError("stats ks: give both --mean and --sd of the reference normal distribution");
  if (o.mean) {
    char title[160];
    std::snprintf(title, sizeof title,
                  "One-sample Kolmogorov-Smirnov test against the normal distribution (mean %g, sd %g)", *o.mean,
                  *o.sd);
    perSample(o, "ks_one_sample", title, [&](const NamedSample& s) {
      Json j{{"mean", *o.mean}, {"sd", *o.sd}};
      j.update(ksJson(doe::ksOneSampleNormal(s.values, *o.mean, *o.sd, ko), o.alternative));
      return j;
    });
    return;
  }
  const auto samples = readSamples(o.input);
  if (samples.size() != 2)
    throw UsageError("stats ks: give --mean and --sd for a one-sample test, or exactly two samples, got " +
                     std::to_string(samples.size()) + " sample(s)");
  Json j{{"test", "ks_two_sample"}, {"samples", {samples[0].name, samples[1].name}}};
  j.update(ksJson(doe::ksTwoSample(samples[0].values, samples[1].values, ko), o.alternative));
  printStatsResult("Two-sample Kolmogorov-Smirnov test", j, o.json);
}

void runStatsOutliers(const StatsOptions& o) {
  const std::string method = !o.method.empty()                                        ? o.method
                             : o.input.columns.size() + o.input.valueLists.size() > 1 ? "mahalanobis"
                                                                                      : "tukey";
  if (method == "tukey") {
    if (o.outer < o.inner) throw UsageError("stats outliers: --outer must be at least --inner");
    const doe::TukeyFenceOptions to{static_cast<doe::QuantileType>(o.quantileType), o.hinges, o.inner, o.outer};
    perSample(o, "tukey_fences",
              std::string("Tukey box-plot fences (quartiles: ") +
                  (o.hinges ? "Tukey's hinges" : "R type " + std::to_string(o.quantileType)) + ")",
              [&](const NamedSample& s) {
                const auto f = doe::tukeyFences(s.values, to);
                Json outliers = Json::array(), extreme = Json::array();
                for (auto i : f.outliers) outliers.push_back(s.values[i]);
                for (auto i : f.extreme) extreme.push_back(s.values[i]);
                return Json{{"n", s.values.size()},
                            {"q1", f.q1},
                            {"q3", f.q3},
                            {"iqr", f.iqr},
                            {"inner_fences", {f.lowerInner, f.upperInner}},
                            {"outer_fences", {f.lowerOuter, f.upperOuter}},
                            {"whiskers", {f.lowerWhisker, f.upperWhisker}},
                            {"outliers", outliers},
                            {"outlier_positions", oneBased(f.outliers)},
                            {"extreme", extreme}};
              });
    return;
  }
  const auto columns = readAlignedColumns(o.input);
  Eigen::MatrixXd X(static_cast<Eigen::Index>(columns[0].values.size()), static_cast<Eigen::Index>(columns.size()));
  for (std::size_t c = 0; c < columns.size(); ++c)
    for (std::size_t r = 0; r < columns[c].values.size(); ++r)
      X(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = columns[c].values[r];
  const auto m = doe::mahalanobisOutliers(
      X, {o.probability, o.cutoff == "beta" ? doe::MahalanobisCutoff::Beta : doe::MahalanobisCutoff::ChiSquare});
  Json names = Json::array(), center = Json::array(), d2 = Json::array();
  for (const auto& c : columns) names.push_back(c.name);
  for (Eigen::Index i = 0; i < m.center.size(); ++i) center.push_back(m.center(i));
  for (Eigen::Index i = 0; i < m.distanceSquared.size(); ++i) d2.push_back(m.distanceSquared(i));
  Json j{{"test", "mahalanobis"},
         {"columns", names},
         {"n", X.rows()},
         {"center", center},
         {"D2", d2},
         {"cutoff_distribution", o.cutoff},
         {"probability", o.probability},
         {"cutoff", m.cutoff},
         {"outlier_rows", oneBased(m.flagged)}};
  printStatsResult("Mahalanobis distance outliers (rows numbered from 1 after the header)", j, o.json);
}

}  // namespace repose::cli
