#include "material_stats.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Core>

#include "repose/doe/outliers.h"
#include "repose/doe/stats_describe.h"
#include "repose/doe/stats_normality.h"

namespace repose::cli {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Box plots as SPSS draws them (the paper's software): quartiles are Tukey's hinges, fences at
// 1.5 IQR beyond them.
const doe::TukeyFenceOptions kBoxPlot{.quantileType = doe::QuantileType::R7, .tukeyHinges = true};

// Multivariate outliers as commonly screened in SPSS (Tabachnick & Fidell): D² above the χ²
// quantile at p = 0.001 with one degree of freedom per variable.
const doe::MahalanobisOptions kMahalanobis{.probability = 0.999, .cutoff = doe::MahalanobisCutoff::ChiSquare};

// A test that cannot be run on this sample (too few values, all equal) reports NaN.
template <class F>
double pOrNaN(F&& f) {
  try {
    return f();
  } catch (const std::invalid_argument&) {
    return kNaN;
  }
}

}  // namespace

SampleSummary summarize(const std::vector<double>& values) {
  if (values.empty()) throw std::invalid_argument("summarize: no values");
  const auto d = doe::describe(values);
  SampleSummary s;
  s.n = d.n;
  s.mean = d.mean;
  s.sd = d.n > 1 ? d.sd : 0.0;
  s.min = d.min;
  s.max = d.max;
  s.shapiroWilkP = values.size() >= 3 ? pOrNaN([&] { return doe::shapiroWilk(values).p; }) : kNaN;
  return s;
}

double lillieforsP(const std::vector<double>& values) {
  return values.size() >= 5 ? pOrNaN([&] { return doe::lilliefors(values).p; }) : kNaN;
}

std::vector<std::size_t> boxPlotOutliers(const std::vector<double>& values) {
  return doe::tukeyFences(values, kBoxPlot).outliers;
}

std::vector<std::size_t> mahalanobisOutliers(const std::vector<std::array<double, 2>>& points) {
  if (points.size() <= 3) return {};  // the covariance needs n > p + 1 points
  Eigen::MatrixXd rows(static_cast<Eigen::Index>(points.size()), 2);
  for (std::size_t i = 0; i < points.size(); ++i) {
    rows(static_cast<Eigen::Index>(i), 0) = points[i][0];
    rows(static_cast<Eigen::Index>(i), 1) = points[i][1];
  }
  try {
    return doe::mahalanobisOutliers(rows, kMahalanobis).flagged;
  } catch (const std::invalid_argument&) {
    return {};  // singular covariance (e.g. identical heaps): nothing to screen
  }
}

}  // namespace repose::cli
