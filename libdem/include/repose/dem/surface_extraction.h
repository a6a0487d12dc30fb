#pragma once

#include "repose/dem/triangle_mesh.h"
#include "repose/dem/voxel_grid.h"

namespace repose::dem {

/// A closed, outward-oriented triangle surface of a voxelised solid: marching tetrahedra on the
/// signed distance at the voxel centres (six tetrahedra per cell, so no ambiguous cases).
TriangleMesh extractSurface(const VoxelGrid& grid);

}  // namespace repose::dem
