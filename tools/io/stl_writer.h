#pragma once

#include <string>

#include "repose/dem/triangle_mesh.h"

namespace repose::cli {

/// The bytes of a binary STL file of `mesh`, coordinates multiplied by `scale` (e.g. 1000 for
/// metres → millimetres). Facet normals come from the winding (right-hand rule).
std::string binaryStl(const dem::TriangleMesh& mesh, double scale, const std::string& header);

}  // namespace repose::cli
