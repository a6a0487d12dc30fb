#pragma once

#include <stdexcept>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace repose::cli {

/// The repose angle read straight from particle positions: the free surface of the heap as the
/// highest sphere top per radial bin, in azimuthal slices about the heap axis, and a line fitted
/// per side in the same height window the image pipeline uses (fractions of the heap height above
/// the base). A vertical plane at azimuth φ has its right side at φ and its left side at φ + 180°,
/// as a camera looking along φ + 90° would see them.
struct HeapAngleOptions {
  double windowLow = 0.15;  ///< lower edge of the fit window, fraction of the heap height
  double windowHigh = 0.8;  ///< upper edge, > windowLow
  int slices = 8;           ///< viewing planes over 180°, each side a wedge of 180°/slices
  double binWidth = 0;      ///< radial bin [m]; 0 = the mean sphere diameter
  double baseZ = 0;         ///< height of the plate [m]
};

struct SideProfile {
  double angleDeg = 0;  ///< atan|k| of the fitted line
  double slope = 0;     ///< dz/dr of the fit (negative for a heap)
  double r2 = 0;
  int points = 0;  ///< radial bins inside the fit window
};

struct HeapAngleSlice {
  double azimuthDeg = 0;
  SideProfile left, right;
};

struct HeapAngle {
  double leftDeg = 0, rightDeg = 0, meanDeg = 0;   ///< means over the slices
  double sdDeg = 0;                                ///< SD of the 2·slices side angles
  double heightM = 0;                              ///< top of the heap above the base [m]
  Eigen::Vector2d axis = Eigen::Vector2d::Zero();  ///< heap axis (x, y) [m]
  std::vector<HeapAngleSlice> slices;
};

/// A side with fewer than 3 radial bins in the fit window: no slope to fit (no heap, or a heap
/// too small for wedges this thin).
struct TooFewProfilePoints : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Throws TooFewProfilePoints when a side has fewer than 3 bins in the window, std::runtime_error
/// on no spheres or bad options.
HeapAngle measureHeapAngle(const std::vector<Eigen::Vector3d>& centres, const std::vector<double>& radii,
                           const Eigen::Vector2d& axis, const HeapAngleOptions& options = {});

nlohmann::json toJson(const HeapAngle& angle);

}  // namespace repose::cli
