#pragma once

#include <filesystem>

#include "repose/dem/triangle_mesh.h"

namespace repose::cli {

/// Reads a closed surface mesh (STL, PLY, OBJ, or any format assimp reads), joins identical
/// vertices and scales it by `metresPerUnit`. Throws std::runtime_error naming the file when it
/// cannot be read, holds no triangles or is not closed.
dem::TriangleMesh loadClosedMesh(const std::filesystem::path& file, double metresPerUnit);

}  // namespace repose::cli
