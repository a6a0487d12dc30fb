#include "render_camera.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>

namespace repose::image::detail {

namespace {

[[noreturn]] void reject(const std::string& what, double value, const std::string& rule) {
  std::ostringstream s;
  s << "render: " << what << " = " << value << ": " << rule;
  throw std::invalid_argument(s.str());
}

bool colourValid(const cv::Scalar& c) {
  for (int i = 0; i < 3; ++i)
    if (!(c[i] >= 0 && c[i] <= 255)) return false;
  return true;
}

cv::Point2d boundingBoxCentre(std::span<const Sphere> spheres) {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const auto& s : spheres) {
    x0 = std::min(x0, s.x - s.r), x1 = std::max(x1, s.x + s.r);
    y0 = std::min(y0, s.y - s.r), y1 = std::max(y1, s.y + s.r);
  }
  return spheres.empty() ? cv::Point2d{0, 0} : cv::Point2d{(x0 + x1) / 2, (y0 + y1) / 2};
}

}  // namespace

void validate(std::span<const Sphere> spheres, const RenderOptions& o) {
  if (o.width <= 0) reject("width", o.width, "must be > 0 px");
  if (o.height <= 0) reject("height", o.height, "must be > 0 px");
  if (!(o.pxPerMm > 0) || !std::isfinite(o.pxPerMm)) reject("px_per_mm", o.pxPerMm, "must be > 0");
  if (!std::isfinite(o.azimuthDeg)) reject("azimuth_deg", o.azimuthDeg, "must be finite");
  if (!(o.baseRowFraction >= 0 && o.baseRowFraction <= 1))
    reject("base_row_fraction", o.baseRowFraction, "must be in [0, 1]");
  if (!std::isfinite(o.baseZM)) reject("base_z_m", o.baseZM, "must be finite");
  if (o.projection == Projection::perspective) {
    if (!(o.cameraDistanceMm > 0) || !std::isfinite(o.cameraDistanceMm))
      reject("camera_distance_mm", o.cameraDistanceMm, "must be > 0");
    if (!std::isfinite(o.cameraHeightMm)) reject("camera_height_mm", o.cameraHeightMm, "must be finite");
  }
  if (!(o.shading >= 0 && o.shading <= 1)) reject("shading", o.shading, "must be in [0, 1]");
  if (!(o.plateWidthMm >= 0)) reject("plate_width_mm", o.plateWidthMm, "must be >= 0");
  if (!(o.plateThicknessMm >= 0)) reject("plate_thickness_mm", o.plateThicknessMm, "must be >= 0");
  if (o.supersampling < 1 || o.supersampling > 4) reject("supersampling", o.supersampling, "must be in 1..4");
  if (!colourValid(o.backgroundBgr) || !colourValid(o.seedBgr) || !colourValid(o.plateBgr))
    throw std::invalid_argument("render: colours must have components in 0..255");
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const auto& s = spheres[i];
    if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.z))
      reject("sphere " + std::to_string(i) + " centre", std::isfinite(s.x) ? (std::isfinite(s.y) ? s.z : s.y) : s.x,
             "must be finite");
    if (!(s.r > 0) || !std::isfinite(s.r)) reject("sphere " + std::to_string(i) + " radius", s.r, "must be > 0");
  }
}

Camera makeCamera(std::span<const Sphere> spheres, const RenderOptions& o) {
  validate(spheres, o);
  const int k = o.supersampling;
  const double phi = o.azimuthDeg * std::numbers::pi / 180;
  const double ux = std::cos(phi), uy = std::sin(phi);   // image right
  const double fx = -std::sin(phi), fy = std::cos(phi);  // viewing direction
  const cv::Point2d axis = o.axisM ? *o.axisM : boundingBoxCentre(spheres);
  const bool perspective = o.projection == Projection::perspective;
  // Perspective: the eye sits at distance D in front of the axis, at height hc above the base.
  // Orthographic: depth is measured from the same plane; the height does not matter.
  const double distance = o.cameraDistanceMm, eyeHeight = perspective ? o.cameraHeightMm : 0;

  Camera c;
  c.width = o.width * k;
  c.height = o.height * k;
  c.perspective = perspective;
  c.principalColumn = k * o.width / 2.0;
  // A point on the axis at height h [mm] lands at row baseRow − s·h in both projections, so the
  // principal point sits s·hc above the base row.
  c.principalRow = k * (o.baseRowFraction * o.height - o.pxPerMm * eyeHeight);
  c.scale = k * o.pxPerMm * (perspective ? distance : 1);

  c.spheres.reserve(spheres.size());
  double nearest = std::numeric_limits<double>::infinity(), farthest = -nearest;
  for (const auto& s : spheres) {
    const double dx = (s.x - axis.x) * 1e3, dy = (s.y - axis.y) * 1e3, r = s.r * 1e3;
    const double ex = dx * ux + dy * uy, ey = (s.z - o.baseZM) * 1e3 - eyeHeight, ez = dx * fx + dy * fy + distance;
    nearest = std::min(nearest, ez - r), farthest = std::max(farthest, ez + r);
    c.spheres.push_back(
        {static_cast<float>(ex), static_cast<float>(ey), static_cast<float>(ez), static_cast<float>(r)});
  }
  // Front to back by nearest point (ties broken by position, so the input order never matters):
  // hidden pixels then fail the depth test before they are shaded.
  std::sort(c.spheres.begin(), c.spheres.end(), [](const ViewSphere& a, const ViewSphere& b) {
    return std::make_tuple(a.z - a.r, a.x, a.y, a.r) < std::make_tuple(b.z - b.r, b.x, b.y, b.r);
  });
  if (perspective && !spheres.empty() && nearest <= 0)
    reject("camera_distance_mm", distance,
           "puts the camera inside or behind the heap (nearest surface at " + std::to_string(nearest) +
               " mm from the eye)");
  if (!spheres.empty()) {
    // A small margin keeps the farthest and nearest surfaces strictly inside the depth range.
    const double margin = 1e-3 * (farthest - nearest) + 1e-3;
    c.nearMm = nearest - margin, c.farMm = farthest + margin;
  }
  return c;
}

}  // namespace repose::image::detail
