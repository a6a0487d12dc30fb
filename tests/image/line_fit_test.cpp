#include <cmath>
#include <stdexcept>
#include <vector>

#include <doctest/doctest.h>

#include "repose/image/line_fit.h"

using namespace repose;

TEST_CASE("least-squares line recovers an exact slope and its angle") {
  std::vector<cv::Point2d> pts;
  const double k = -std::tan(30 * M_PI / 180);
  for (int x = 1000; x < 1100; ++x) pts.emplace_back(x, 2000 + k * x);
  const auto fit = image::fitLeastSquares(pts);
  CHECK(fit.slope == doctest::Approx(k).epsilon(1e-12));
  CHECK(fit.r2 == doctest::Approx(1));
  CHECK(fit.rmsResidual < 1e-9);
  CHECK(fit.points == 100);
  CHECK(image::reposeAngleDeg(fit.slope) == doctest::Approx(30).epsilon(1e-12));
}

TEST_CASE("least-squares line reports residuals of noisy points") {
  // Alternating ±1 px about y = 0.5 x: slope stays 0.5, RMS residual is 1.
  std::vector<cv::Point2d> pts;
  for (int x = 0; x < 200; ++x) pts.emplace_back(x, 0.5 * x + (x % 2 ? 1.0 : -1.0));
  const auto fit = image::fitLeastSquares(pts);
  CHECK(fit.slope == doctest::Approx(0.5).epsilon(1e-3));
  CHECK(fit.rmsResidual == doctest::Approx(1).epsilon(1e-3));
  CHECK(fit.r2 < 1);
}

TEST_CASE("least-squares line rejects degenerate input") {
  std::vector<cv::Point2d> one{{1, 1}};
  CHECK_THROWS_AS(image::fitLeastSquares(one), std::invalid_argument);
  std::vector<cv::Point2d> vertical{{3, 1}, {3, 2}, {3, 5}};
  CHECK_THROWS_AS(image::fitLeastSquares(vertical), std::invalid_argument);
}

TEST_CASE("least-squares slope error: textbook for uncorrelated residuals, widened for correlated ones") {
  // Residual patterns orthogonal to 1 and x (x = 0..7), so the fit is exactly y = 2x + 3 and the
  // residuals are the pattern: SSE = 8, Sxx = 42, textbook SE = √(8 / 6 / 42).
  const double textbook = std::sqrt(8.0 / 6 / 42);
  const auto fitWith = [](const std::vector<double>& residuals) {
    std::vector<cv::Point2d> pts;
    for (int x = 0; x < 8; ++x) pts.emplace_back(x, 2 * x + 3 + residuals[x]);
    return image::fitLeastSquares(pts);
  };
  // Alternating signs: lag-1 correlation −1/8, clamped to 0.
  const auto alternating = fitWith({1, -1, -1, 1, 1, -1, -1, 1});
  CHECK(alternating.slope == doctest::Approx(2).epsilon(1e-12));
  CHECK(alternating.residualLag1 == 0);
  CHECK(alternating.slopeSe == doctest::Approx(textbook).epsilon(1e-12));
  // Runs of two: lag-1 correlation 3/8, effective sample size cut by (1 − ρ)/(1 + ρ).
  const auto runs = fitWith({1, 1, -1, -1, -1, -1, 1, 1});
  CHECK(runs.slope == doctest::Approx(2).epsilon(1e-12));
  CHECK(runs.residualLag1 == doctest::Approx(3.0 / 8).epsilon(1e-12));
  CHECK(runs.slopeSe == doctest::Approx(textbook * std::sqrt(1.375 / 0.625)).epsilon(1e-12));
  // Two points leave no residual degree of freedom.
  std::vector<cv::Point2d> two{{0, 0}, {1, 1}};
  CHECK(std::isnan(image::fitLeastSquares(two).slopeSe));
}
