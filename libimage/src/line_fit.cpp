#include "repose/image/line_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace repose::image {

namespace {

// The residuals' lag-1 autocorrelation and the slope's standard error (line_fit.h gives the formula).
void addSlopeError(LineFit& fit, const std::vector<double>& residuals, double sxx) {
  double sse = 0, lag1 = 0;
  for (std::size_t i = 0; i < residuals.size(); ++i) {
    sse += residuals[i] * residuals[i];
    if (i > 0) lag1 += residuals[i] * residuals[i - 1];
  }
  fit.residualLag1 = sse > 0 ? std::clamp(lag1 / sse, 0.0, 0.99) : 0;
  const double n = static_cast<double>(residuals.size());
  if (residuals.size() < 3) {
    fit.slopeSe = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  fit.slopeSe = std::sqrt(sse / (n - 2) / sxx) * std::sqrt((1 + fit.residualLag1) / (1 - fit.residualLag1));
}

}  // namespace

LineFit fitLeastSquares(std::span<const cv::Point2d> points) {
  const auto n = static_cast<double>(points.size());
  if (points.size() < 2) throw std::invalid_argument("line fit needs at least 2 points");
  // Centred sums keep the fit accurate for large pixel coordinates.
  double mx = 0, my = 0;
  for (const auto& p : points) mx += p.x, my += p.y;
  mx /= n, my /= n;
  double sxx = 0, sxy = 0, syy = 0;
  for (const auto& p : points) {
    const double dx = p.x - mx, dy = p.y - my;
    sxx += dx * dx, sxy += dx * dy, syy += dy * dy;
  }
  if (sxx == 0) throw std::invalid_argument("line fit: all points have the same x");
  LineFit fit;
  fit.slope = sxy / sxx;
  fit.intercept = my - fit.slope * mx;
  // Residuals summed directly: syy − k·sxy cancels catastrophically on near-exact lines.
  std::vector<double> residuals;
  residuals.reserve(points.size());
  double sse = 0;
  for (const auto& p : points) {
    const double r = p.y - (my + fit.slope * (p.x - mx));
    residuals.push_back(r);
    sse += r * r;
  }
  fit.r2 = syy > 0 ? 1 - sse / syy : 1;
  fit.rmsResidual = std::sqrt(sse / n);
  fit.points = static_cast<int>(points.size());
  addSlopeError(fit, residuals, sxx);
  return fit;
}

LineFit fitHuber(std::span<const cv::Point2d> points) {
  if (points.size() < 2) throw std::invalid_argument("line fit needs at least 2 points");
  std::vector<cv::Point2f> pts;
  pts.reserve(points.size());
  // Centred before the float conversion cv::fitLine needs, so large coordinates keep precision.
  double mx = 0, my = 0;
  for (const auto& p : points) mx += p.x, my += p.y;
  mx /= static_cast<double>(points.size()), my /= static_cast<double>(points.size());
  for (const auto& p : points) pts.emplace_back(static_cast<float>(p.x - mx), static_cast<float>(p.y - my));
  cv::Vec4f line;
  cv::fitLine(pts, line, cv::DIST_HUBER, 0, 0.01, 0.01);
  if (std::abs(line[0]) < 1e-9) throw std::invalid_argument("line fit: the points lie on a vertical line");
  LineFit fit;
  fit.slope = line[1] / line[0];
  fit.intercept = my + line[3] - fit.slope * (mx + line[2]);
  std::vector<double> residuals;
  residuals.reserve(points.size());
  double sse = 0, syy = 0, sxx = 0;
  for (const auto& p : points) {
    const double r = p.y - (fit.slope * p.x + fit.intercept);
    residuals.push_back(r);
    sse += r * r;
    syy += (p.y - my) * (p.y - my);
    sxx += (p.x - mx) * (p.x - mx);
  }
  fit.r2 = syy > 0 ? 1 - sse / syy : 1;
  fit.rmsResidual = std::sqrt(sse / static_cast<double>(points.size()));
  fit.points = static_cast<int>(points.size());
  addSlopeError(fit, residuals, sxx);
  return fit;
}

double reposeAngleDeg(double slope) {
  return std::atan(std::abs(slope)) * 180 / std::numbers::pi;
}

}  // namespace repose::image
