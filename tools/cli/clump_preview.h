#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "repose/dem/clump_shape.h"

namespace repose::cli {

/// A PNG image (encoded bytes) of a clump in three orthographic views — top (x–y), side (x–z)
/// and end (y–z) — spheres shaded by depth, the target box [lower, upper] [m] outlined in red
/// and `caption` written underneath. Throws std::runtime_error if encoding fails.
std::vector<unsigned char> clumpPreviewPng(const dem::ClumpShape& shape, const Eigen::Vector3d& lower,
                                           const Eigen::Vector3d& upper, const std::string& caption);

}  // namespace repose::cli
