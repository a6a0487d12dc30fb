#include "heap_angle.h"

#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>

#include "repose/image/line_fit.h"

namespace repose::cli {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

// Highest sphere top per radial bin of one wedge, fitted as z(r) in the height window.
SideProfile fitSide(const std::vector<Eigen::Vector3d>& c, const std::vector<double>& radii,
                    const Eigen::Vector2d& axis, double azimuth, double halfWidth, double bin, double zLow,
                    double zHigh, const std::string& name) {
  std::map<long, double> top;  // bin index → highest surface point
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Eigen::Vector2d d = c[i].head<2>() - axis;
    const double r = d.norm();
    double delta = std::atan2(d.y(), d.x()) - azimuth;
    delta = std::remainder(delta, 2 * std::numbers::pi);
    if (std::abs(delta) > halfWidth && r > bin) continue;
    const long k = static_cast<long>(std::floor(r / bin));
    const double z = c[i].z() + radii[i];
    auto [it, inserted] = top.emplace(k, z);
    if (!inserted && z > it->second) it->second = z;
  }
  std::vector<cv::Point2d> pts;
  for (const auto& [k, z] : top)
    if (z >= zLow && z <= zHigh) pts.emplace_back((static_cast<double>(k) + 0.5) * bin, z);
  if (pts.size() < 3)
    throw TooFewProfilePoints("no heap slope on the " + name + " side at azimuth " +
                              std::to_string(static_cast<int>(std::lround(azimuth * kDeg))) + "° (" +
                              std::to_string(pts.size()) + " profile points in the fit window)");
  const auto fit = image::fitLeastSquares(pts);
  return {image::reposeAngleDeg(fit.slope), fit.slope, fit.r2, fit.points};
}

}  // namespace

HeapAngle measureHeapAngle(const std::vector<Eigen::Vector3d>& centres, const std::vector<double>& radii,
                           const Eigen::Vector2d& axis, const HeapAngleOptions& o) {
  if (centres.empty() || centres.size() != radii.size()) throw std::runtime_error("heap angle: no spheres");
  if (!(o.windowHigh > o.windowLow) || o.slices < 1) throw std::runtime_error("heap angle: bad options");
  double meanRadius = 0, top = o.baseZ;
  for (std::size_t i = 0; i < centres.size(); ++i) {
    meanRadius += radii[i];
    top = std::max(top, centres[i].z() + radii[i]);
  }
  meanRadius /= static_cast<double>(radii.size());
  const double bin = o.binWidth > 0 ? o.binWidth : 2 * meanRadius;
  HeapAngle out;
  out.axis = axis;
  out.heightM = top - o.baseZ;
  const double zLow = o.baseZ + o.windowLow * out.heightM, zHigh = o.baseZ + o.windowHigh * out.heightM;
  const double halfWidth = std::numbers::pi / (2.0 * o.slices);
  std::vector<double> all;
  for (int s = 0; s < o.slices; ++s) {
    const double phi = s * std::numbers::pi / o.slices;
    HeapAngleSlice slice;
    slice.azimuthDeg = phi * kDeg;
    slice.right = fitSide(centres, radii, axis, phi, halfWidth, bin, zLow, zHigh, "right");
    slice.left = fitSide(centres, radii, axis, phi + std::numbers::pi, halfWidth, bin, zLow, zHigh, "left");
    out.leftDeg += slice.left.angleDeg;
    out.rightDeg += slice.right.angleDeg;
    all.push_back(slice.left.angleDeg);
    all.push_back(slice.right.angleDeg);
    out.slices.push_back(slice);
  }
  out.leftDeg /= o.slices;
  out.rightDeg /= o.slices;
  out.meanDeg = 0.5 * (out.leftDeg + out.rightDeg);
  double ss = 0;
  for (double a : all) ss += (a - out.meanDeg) * (a - out.meanDeg);
  out.sdDeg = all.size() > 1 ? std::sqrt(ss / static_cast<double>(all.size() - 1)) : 0;
  return out;
}

nlohmann::json toJson(const HeapAngle& a) {
  auto side = [](const SideProfile& s) {
    return nlohmann::json{{"angle_deg", s.angleDeg}, {"slope", s.slope}, {"r2", s.r2}, {"points", s.points}};
  };
  nlohmann::json slices = nlohmann::json::array();
  for (const auto& s : a.slices)
    slices.push_back({{"azimuth_deg", s.azimuthDeg},
                      {"left_deg", s.left.angleDeg},
                      {"right_deg", s.right.angleDeg},
                      {"left", side(s.left)},
                      {"right", side(s.right)}});
  return {{"left_deg", a.leftDeg}, {"right_deg", a.rightDeg},      {"mean_deg", a.meanDeg},
          {"sd_deg", a.sdDeg},     {"height_mm", a.heightM * 1e3}, {"axis_mm", {a.axis.x() * 1e3, a.axis.y() * 1e3}},
          {"slices", slices}};
}

}  // namespace repose::cli
