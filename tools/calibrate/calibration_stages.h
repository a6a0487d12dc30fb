#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "repose/doe/analysis.h"
#include "repose/doe/coding.h"
#include "repose/doe/optimize.h"

// The analysis of each calibration stage (Wang et al. 2022, §4.3–§5) as pure functions of the
// stage's design and responses, so that the workflow's decisions can be checked on the paper's
// own tables without running a simulation.
namespace repose::cli {

/// Plackett–Burman screening: first-order model (with Design-Expert's centre-point curvature
/// term), the factors whose term has p < alpha are significant (paper Table 9).
struct ScreeningAnalysis {
  doe::Analysis analysis;
  std::vector<std::size_t> significant;  ///< indices into the factors, in factor order
};
ScreeningAnalysis analyzeScreening(const std::vector<doe::Factor>& factors, const doe::Matrix& actual,
                                   const std::vector<double>& y, double alpha);

/// The screening design in actual units: a Plackett–Burman of `runs` runs over the factors, then
/// `centrePoints` centre runs (paper Table 8: 12 + 1).
doe::Matrix screeningDesign(const std::vector<doe::Factor>& factors, std::size_t runs, std::size_t centrePoints);

/// Steepest ascent as in Table 10: the significant factors move together from their low to
/// their high level in `steps` equal steps (steps + 1 points); the others stay at their centre.
doe::Matrix ascentPath(const std::vector<doe::Factor>& factors, const std::vector<std::size_t>& significant,
                       std::size_t steps);

/// The step whose relative error to the target is smallest (the paper's "best step").
struct AscentChoice {
  std::vector<double> relativeErrorPct;  ///< |y − target| / target · 100 per step
  std::size_t best = 0;                  ///< index of the smallest
};
AscentChoice chooseAscentStep(const std::vector<double>& y, double target);

/// The response-surface factors: the significant factors centred on the best ascent step with
/// ± one ascent step as the coded ±1 (Table 11), shifted (not shrunk) where that range would leave
/// the screening box, so every run stays physical.
std::vector<doe::Factor> surfaceFactors(const std::vector<doe::Factor>& factors,
                                        const std::vector<std::size_t>& significant, const doe::Matrix& path,
                                        std::size_t best);

/// The response-surface design in actual units over `surface` factors: "grid" (3^k, Table 11),
/// "bbd" (Box–Behnken, k >= 3) or "ccd" (face-centred central composite), plus `centrePoints`
/// extra centre runs.
doe::Matrix surfaceDesign(const std::vector<doe::Factor>& surface, const std::string& kind, std::size_t centrePoints);

/// The chosen point's rule: the target-curve point nearest (in coded units) to the given values
/// of some factors; with none given, nearest to the centre of the response-surface design.
struct SolveRule {
  std::vector<std::optional<double>> closestTo;  ///< per surface factor, actual units
};

/// Quadratic fit with ANOVA, the target curve inside the design's box and the chosen point.
struct SurfaceAnalysis {
  doe::Analysis analysis;
  doe::ResponseModel model;
  /// Points where the prediction equals the target (actual units, one value per surface factor),
  /// in order along the curve; for one factor, the roots on its range.
  std::vector<std::vector<double>> curve;
  std::vector<double> chosen;  ///< actual units, one per surface factor
  double predicted = 0;        ///< model prediction at the chosen point
};
/// Throws std::runtime_error when the target is not reached inside the box (with the predicted
/// range, so the user can widen the box).
SurfaceAnalysis analyzeSurface(const std::vector<doe::Factor>& surface, const doe::Matrix& actual,
                               const std::vector<double>& y, double target, const SolveRule& rule);

/// A finished run's two repose angles (docs/CALIBRATE.md "response"): the geometric one, and the
/// image one when its heap was rendered and measured, with its uncertainty over the views.
struct RunAngles {
  double geometricDeg = 0;
  std::optional<double> imageDeg;    ///< mean over the rendered views
  std::optional<double> imageSdDeg;  ///< SD of the views' angles
  std::optional<double> imageSeDeg;  ///< standard error of their mean
};

/// One design point's finished runs: its fills (seeds) and their responses.
struct DesignPoint {
  std::vector<double> x;          ///< the point in the stage's factors (actual units)
  std::vector<double> values;     ///< the responses of its finished runs [deg], one per replicate fill
  std::vector<unsigned> seeds;    ///< their fill seeds
  std::vector<RunAngles> angles;  ///< both angles of each of those runs
  double mean() const;            ///< over the replicates
};

/// A design stage's results: per point (for the tables and the ascent's choice) and per run
/// (the fits use every replicate, so that their residual holds the pure error).
struct DesignRuns {
  std::vector<DesignPoint> points;                       ///< points with at least one finished run
  std::vector<std::optional<std::size_t>> indexOfPoint;  ///< design row → index into points
  doe::Matrix runRows;                                   ///< every finished run's point
  std::vector<double> runValues;                         ///< and its response
};

/// Solves a fitted surface (`s.analysis`, `s.model`) again for another target: sets the target
/// curve, the chosen point and its prediction; throws as analyzeSurface when it is out of reach.
void solveSurface(SurfaceAnalysis& s, const std::vector<doe::Factor>& surface, double target, const SolveRule& rule);

/// The surface's box widened for a target that it cannot reach: each factor's range grows by its
/// half-width on both sides, within that factor's limits (the config's low and high).
std::vector<doe::Factor> widenedBox(const std::vector<doe::Factor>& box, const std::vector<doe::Factor>& limits);

/// A verification round's solve: the surface solved again for `target` inside its design's box, or,
/// where the box cannot reach it, inside widenedBox(box, limits), where the quadratic is
/// extrapolated (the next round measures that point). Returns true for the widened box; throws as
/// solveSurface, naming both boxes, when neither reaches the target.
bool solveForRound(SurfaceAnalysis& s, const std::vector<doe::Factor>& box, const std::vector<doe::Factor>& limits,
                   double target, const SolveRule& rule);

/// The physical measurement the calibration aims at.
struct TargetSample {
  double mean = 0;             ///< [deg]
  double sd = 0;               ///< [deg], >= 0
  std::size_t n = 0;           ///< repeats
  std::vector<double> values;  ///< the measurements, when known
};

/// Verification (Tables 14–16): relative errors, F-test of the variances (simulated over
/// physical, Excel's one-tailed P as the paper prints, and two-sided) and Welch's t-test.
struct Verification {
  double mean = 0, sd = 0;
  std::vector<double> relativeErrorPct;
  double meanRelativeErrorPct = 0;  ///< |mean − target| / target · 100
  double F = 0, pFOneTailed = 0, pFTwoSided = 0;
  double t = 0, df = 0, pT = 0;                       ///< Welch, Satterthwaite df, two-sided p
  bool varianceDiffers = false, meanDiffers = false;  ///< at alpha
};
Verification verify(const std::vector<double>& simulated, const TargetSample& target, double alpha);

}  // namespace repose::cli
