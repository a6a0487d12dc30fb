#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

// The repose angle of a heap seen from the front (Wang et al. 2022, §4.1, Fig. 10): grayscale →
// binarise → orient (heap = white) → close and fill holes → base line → keep the heap → left and
// right boundary curves → crop to the fit window → straight line per side → ρ = atan|k|·180/π
// (eq. 16). The same function measures lab photos and rendered simulations. Each stage is its own
// function (heap_stages.h); measureHeap runs them in order and can hand every intermediate image to
// a callback. Image coordinates throughout: x to the right, y down, pixel (i, j) centred at (i, j).
namespace repose::image {

/// How the grayscale image is split into heap and background.
enum class ThresholdMethod {
  otsu,      ///< Otsu's between-class variance maximum (default, MATLAB's graythresh).
  triangle,  ///< Zack's triangle method: for a small heap on a large uniform background.
  adaptive,  ///< Local mean over a block minus an offset: for strong uneven lighting.
  fixed,     ///< A given gray level.
};

/// Which side of the threshold the heap is on.
enum class Polarity {
  automatic,  ///< The background is the majority class on the image's top and upper side borders.
  darkHeap,   ///< The heap is darker than the background (dark seeds on a white backdrop).
  lightHeap,  ///< The heap is lighter than the background.
};

/// How a straight line is fitted to each boundary curve.
enum class FitMethod {
  leastSquares,  ///< Ordinary least squares of y on x, as in the paper (default).
  huber,         ///< Huber M-estimator (cv::fitLine, DIST_HUBER): robust to stray boundary points.
};

/// One image the pipeline produced, handed to MeasureOptions::onStage. The image is valid only
/// during the call (the pipeline reuses its buffers): copy it to keep it.
using StageCallback = std::function<void(const std::string& name, const cv::Mat& image)>;

/// Everything measureHeap can be told. The defaults reproduce the paper's procedure.
struct MeasureOptions {
  /// Binarisation method.
  ThresholdMethod threshold = ThresholdMethod::otsu;
  /// Gray level [0, 255] for ThresholdMethod::fixed.
  double fixedThreshold = 128;
  /// Block side [px] for ThresholdMethod::adaptive, odd ≥ 3; 0 = a quarter of the shorter image side.
  int adaptiveBlockPx = 0;
  /// Offset [gray levels] subtracted from the local mean for ThresholdMethod::adaptive.
  double adaptiveOffset = 0;
  /// Which side of the threshold the heap is on.
  Polarity polarity = Polarity::automatic;
  /// Side [px] of the square closing kernel, ≥ 1; 0 = 0.5 % of the shorter image side (odd, ≥ 3).
  int closeKernelPx = 0;
  /// Lower edge of the fit window as a fraction of the heap height above the base, in [0, 1).
  /// The default 0.15–0.8 was chosen from 36 windows on 384 synthetic photos of sharp and rounded
  /// heaps: of those within 10 % of the lowest RMS error, the one with the smallest worst error
  /// (docs/IMAGE.md, "The fit window").
  double fitFrom = 0.15;
  /// Upper edge of the fit window as a fraction of the heap height above the base, in (fitFrom, 1].
  double fitTo = 0.8;
  /// Line fit per side.
  FitMethod fit = FitMethod::leastSquares;
  /// Image row of the base line (plate or floor top edge) [px]; unset = detect it.
  std::optional<int> baseY;
  /// Region of interest; unset = the whole image. Results are in full-image coordinates.
  std::optional<cv::Rect> roi;
  /// Called with every intermediate image (names "a-input" … "h-fit", as the paper's Fig. 10).
  StageCallback onStage;
};

/// The straight line fitted to one side of the heap.
struct SideFit {
  /// Repose angle of this side [deg]: atan|slope|·180/π (eq. 16).
  double angleDeg = 0;
  /// Standard error of angleDeg [deg] from the fit's residuals: slopeSe / (1 + slope²) in radians
  /// (the delta method on eq. 16). It measures how well the window's boundary points pin the line
  /// (a rough outline of big seeds, few points), not a bias of the window on a curved flank.
  double angleSeDeg = 0;
  /// dy/dx of the fitted line in image coordinates (left side < 0, right side > 0 for a heap).
  double slope = 0;
  /// Standard error of the slope from the residuals (LineFit::slopeSe).
  double slopeSe = 0;
  /// y of the fitted line at x = 0 [px].
  double intercept = 0;
  /// Coefficient of determination of y on x over the fit window.
  double r2 = 0;
  /// RMS vertical residual [px].
  double rmsPx = 0;
  /// Boundary points used (one per image row in the fit window).
  int points = 0;
};

/// The measurement of one heap image.
struct HeapMeasurement {
  /// Left side repose angle [deg].
  double leftDeg = 0;
  /// Right side repose angle [deg].
  double rightDeg = 0;
  /// Mean of the two sides [deg] (the paper's ρ0).
  double meanDeg = 0;
  /// Standard error of meanDeg [deg]: ½·√(SE_left² + SE_right²), the sides' outlines being
  /// independent.
  double meanSeDeg = 0;
  /// Line fits per side.
  SideFit left, right;
  /// Base line row [px]: the first row below the heap (plate top edge or floor).
  int baseY = 0;
  /// Top row of the heap silhouette [px].
  int apexY = 0;
  /// baseY − apexY [px].
  double heightPx = 0;
  /// Width of the silhouette on its lowest row [px].
  double baseWidthPx = 0;
  /// True when a plate band or a floor edge was detected (false also when baseY was given).
  bool plateFound = false;
  /// Rows [px] bounding the fit window: fitTopY < fitBottomY.
  int fitTopY = 0, fitBottomY = 0;
  /// Gray threshold used [0, 255] (for adaptive: the mean of the local thresholds is not defined, −1).
  double threshold = -1;
  /// True when the heap was found darker than the background.
  bool darkHeap = false;
  /// The silhouette's left and right boundary, one point per row from apex to base [px].
  std::vector<cv::Point2d> leftBoundary, rightBoundary;
  /// Human-readable warnings: sides differ by more than 5°, R² < 0.95, heap touching the image
  /// border, no plate found.
  std::vector<std::string> warnings;
};

/// Measures the heap in an 8-bit gray or BGR image. Throws std::invalid_argument for bad options
/// and std::runtime_error (a message naming the stage) for an empty image or one without a heap.
HeapMeasurement measureHeap(const cv::Mat& image, const MeasureOptions& options = {});

/// Names used on the command line and in JSON for the enums ("otsu", "dark", "huber", …).
std::string toString(ThresholdMethod m);
std::string toString(Polarity p);
std::string toString(FitMethod m);
/// Parses those names; throws std::invalid_argument listing the valid ones.
ThresholdMethod parseThresholdMethod(const std::string& name);
Polarity parsePolarity(const std::string& name);
FitMethod parseFitMethod(const std::string& name);

}  // namespace repose::image
