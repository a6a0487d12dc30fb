#pragma once

#include <functional>
#include <span>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "repose/image/heap_profile.h"
#include "repose/image/render.h"

// A simulated heap rendered from several azimuths, each view measured by the photo pipeline
// with the same options as a lab photo, and the views averaged (issue 7; result.json's
// `image: {views: [...], mean_deg}`).
namespace repose::image {

/// The default azimuths [deg]: four views 45° apart cover the heap's outline every 45°
/// (a view at φ and one at φ + 180° see the same silhouette, mirrored).
inline constexpr double kDefaultViewAzimuthsDeg[] = {0, 45, 90, 135};

/// One view: its azimuth and the pipeline's measurement of its render.
struct ViewMeasurement {
  double azimuthDeg = 0;        ///< view azimuth [deg]
  HeapMeasurement measurement;  ///< left, right and mean angle [deg], fits, warnings
};

/// All views and their averages.
struct MultiViewMeasurement {
  std::vector<ViewMeasurement> views;  ///< in the order of the azimuths given
  double meanDeg = 0;                  ///< mean over the views of each view's mean angle [deg]
  double leftMeanDeg = 0;              ///< mean of the views' left angles [deg]
  double rightMeanDeg = 0;             ///< mean of the views' right angles [deg]
  double spreadDeg = 0;                ///< sample standard deviation of the views' mean angles [deg] (0 for one view)
};

/// Called with each view's azimuth [deg], its render (BGR) and its measurement, e.g. to write
/// heap_<azimuth>.png and an overlay.
using ViewCallback = std::function<void(double azimuthDeg, const cv::Mat& render, const HeapMeasurement& m)>;

/// Renders `spheres` at each azimuth (options.azimuthDeg is replaced) and measures each render
/// with `measure`. Throws std::invalid_argument for no azimuths, and what the renderer and the
/// pipeline throw (a view's pipeline error is prefixed with "view <azimuth>°: ").
MultiViewMeasurement measureViews(HeapRenderer& renderer, std::span<const Sphere> spheres, const RenderOptions& options,
                                  std::span<const double> azimuthsDeg, const MeasureOptions& measure = {},
                                  const ViewCallback& onView = {});

}  // namespace repose::image
