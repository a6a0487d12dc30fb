#pragma once

#include <filesystem>
#include <vector>

#include "repose/image/render.h"

namespace repose::cli {

/// The spheres of a DEM state snapshot: a CSV whose header begins x,y,z,radius,vx,vy,vz,clump
/// (SI metres; other columns are ignored, so only x, y, z and radius are required). Errors name
/// the file, row and column; a radius ≤ 0 is an error too.
std::vector<image::Sphere> readSphereCsv(const std::filesystem::path& file);

}  // namespace repose::cli
