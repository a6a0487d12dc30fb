#include "camera_config.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace repose::cli {

namespace {

// Margins around a heap sized to fit (as the renders have always had): 15 mm on each side, 20 mm
// above the top.
constexpr double kSideMarginMm = 15, kTopMarginMm = 20;
// The base of the heap sits at this fraction of the picture's height from its top (RenderOptions).
constexpr double kBaseRow = 0.8;

cv::Scalar colour(const ConfigReader& r, const std::string& pointer) {
  const nlohmann::json& v = r.at(pointer);
  if (!v.is_array() || v.size() != 3 || !std::all_of(v.begin(), v.end(), [](const nlohmann::json& c) {
        return c.is_number_integer() && c.get<int>() >= 0 && c.get<int>() <= 255;
      }))
    r.fail(pointer, "must be [red, green, blue], each a whole number from 0 to 255");
  return {v[2].get<double>(), v[1].get<double>(), v[0].get<double>()};  // OpenCV's blue, green, red
}

// A point at depth d in front of the axis plane looks D / (D − d) times larger to a perspective
// camera at distance D: the nearest side of a heap of radius `reachMm` is the largest.
double nearSideMagnification(const CameraConfig& c, double reachMm) {
  return c.projection == image::Projection::perspective ? c.distanceMm / (c.distanceMm - reachMm) : 1.0;
}

}  // namespace

std::vector<double> equallySpacedAzimuths(int views, double firstDeg) {
  std::vector<double> a;
  for (int k = 0; k < views; ++k) a.push_back(firstDeg + 180.0 * k / views);
  return a;
}

void refuseMovedCameraKeys(const nlohmann::json& user, const std::string& origin) {
  if (!user.is_object() || !user.contains("output") || !user["output"].is_object()) return;
  const auto& o = user["output"];
  if (o.contains("views_deg"))
    throw std::runtime_error(origin +
                             ": /output/views_deg moved to /camera: /camera/views (a count of equally "
                             "spaced views) or /camera/azimuths_deg (the list)");
  if (o.contains("px_per_mm")) throw std::runtime_error(origin + ": /output/px_per_mm moved to /camera/px_per_mm");
}

CameraConfig readCameraConfig(const ConfigReader& r, const HeapExtentBounds& bounds) {
  CameraConfig c;
  c.projection = r.oneOf("/camera/projection", {"orthographic", "perspective"}) == "perspective"
                     ? image::Projection::perspective
                     : image::Projection::orthographic;
  c.pxPerMm = r.within("/camera/px_per_mm", 0.05, 100, false, false, "px/mm");
  if (c.projection == image::Projection::perspective) {
    c.distanceMm = r.positive("/camera/distance_mm");
    if (c.distanceMm <= bounds.minRadiusMm)
      r.fail("/camera/distance_mm", "stands inside the heap, which reaches at least " +
                                        formatNumber(std::round(bounds.minRadiusMm)) +
                                        " mm from its axis: place the camera farther away");
    c.heightMm = r.number("/camera/height_mm");
  }
  if (!r.isNull("/camera/width_px")) {
    c.widthPx = r.integer("/camera/width_px", 16, 20'000);
    const double across = *c.widthPx / c.pxPerMm;
    if (across < 2 * bounds.minRadiusMm)
      r.fail("/camera/width_px", "at " + formatNumber(c.pxPerMm) + " px/mm shows " + formatNumber(across) +
                                     " mm across, narrower than the heap, which spans at least " +
                                     formatNumber(std::round(2 * bounds.minRadiusMm)) +
                                     " mm: widen the picture or lower /camera/px_per_mm");
  }
  if (!r.isNull("/camera/height_px")) {
    c.heightPx = r.integer("/camera/height_px", 16, 20'000);
    const double above = kBaseRow * *c.heightPx / c.pxPerMm;
    if (above < bounds.minHeightMm)
      r.fail("/camera/height_px", "at " + formatNumber(c.pxPerMm) + " px/mm shows " + formatNumber(above) +
                                      " mm above the plate, lower than the heap, which stands at least " +
                                      formatNumber(std::round(bounds.minHeightMm)) + " mm tall");
  }
  if (r.isNull("/camera/azimuths_deg")) {
    c.azimuthsDeg = equallySpacedAzimuths(r.integer("/camera/views", 1, 360), 0);
  } else {
    c.azimuthsDeg = r.numbers("/camera/azimuths_deg");
    if (c.azimuthsDeg.empty()) r.fail("/camera/azimuths_deg", "must list at least one azimuth, or be null");
    for (std::size_t i = 0; i < c.azimuthsDeg.size(); ++i)
      for (std::size_t k = 0; k < i; ++k)
        if (c.azimuthsDeg[i] == c.azimuthsDeg[k])
          r.fail("/camera/azimuths_deg", "lists " + formatNumber(c.azimuthsDeg[i]) + " twice");
  }
  c.backgroundBgr = colour(r, "/camera/background_rgb");
  c.plateBgr = colour(r, "/camera/plate_rgb");
  c.seedBgr = colour(r, "/camera/seed_rgb");
  c.shading = r.within("/camera/shading", 0, 1, false, false);
  return c;
}

image::RenderOptions heapRenderOptions(const CameraConfig& c, double reachMm, double topMm) {
  if (c.projection == image::Projection::perspective && c.distanceMm <= reachMm)
    throw std::runtime_error("/camera/distance_mm = " + formatNumber(c.distanceMm) +
                             ": the camera stands inside the heap, which reaches " + formatNumber(reachMm) +
                             " mm from its axis");
  const double k = nearSideMagnification(c, reachMm);
  image::RenderOptions o;
  o.pxPerMm = c.pxPerMm;
  o.axisM = cv::Point2d(0, 0);
  o.projection = c.projection;
  o.cameraDistanceMm = c.distanceMm;
  o.cameraHeightMm = c.heightMm;
  o.backgroundBgr = c.backgroundBgr;
  o.plateBgr = c.plateBgr;
  o.seedBgr = c.seedBgr;
  o.shading = c.shading;
  o.baseRowFraction = kBaseRow;
  const double halfWidthPx = k * reachMm * c.pxPerMm, heightPx = k * topMm * c.pxPerMm;
  o.width = c.widthPx.value_or(static_cast<int>(std::ceil(2 * (k * reachMm + kSideMarginMm) * c.pxPerMm)));
  o.height = c.heightPx.value_or(static_cast<int>(std::ceil((k * topMm + kTopMarginMm) * c.pxPerMm / kBaseRow)));
  if (2 * halfWidthPx > o.width)
    throw std::runtime_error("/camera/width_px = " + std::to_string(o.width) + ": the heap spans " +
                             formatNumber(2 * halfWidthPx) + " px at " + formatNumber(c.pxPerMm) +
                             " px/mm and does not fit the picture");
  if (heightPx > kBaseRow * o.height)
    throw std::runtime_error("/camera/height_px = " + std::to_string(o.height) + ": the heap stands " +
                             formatNumber(heightPx) + " px tall at " + formatNumber(c.pxPerMm) +
                             " px/mm and does not fit above the plate in the picture");
  return o;
}

}  // namespace repose::cli
