#include "stl_writer.h"

#include <algorithm>
#include <cstdint>
#include <cstring>

#include <Eigen/Geometry>

namespace repose::cli {

namespace {

void put(std::string& out, const void* data, std::size_t n) {
  out.append(static_cast<const char*>(data), n);
}

void putVector(std::string& out, const Eigen::Vector3d& v) {
  const float f[3] = {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
  put(out, f, sizeof f);
}

}  // namespace

std::string binaryStl(const dem::TriangleMesh& mesh, double scale, const std::string& header) {
  // Binary STL: 80-byte header, uint32 count, then per facet 12 floats and a uint16 (little endian).
  std::string out(80, '\0');
  std::memcpy(out.data(), header.data(), std::min<std::size_t>(80, header.size()));
  const auto count = static_cast<std::uint32_t>(mesh.triangles.size());
  put(out, &count, sizeof count);
  out.reserve(out.size() + 50 * mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = scale * mesh.vertices[t[0]], b = scale * mesh.vertices[t[1]],
                          c = scale * mesh.vertices[t[2]];
    Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() > 0) n.normalize();
    putVector(out, n);
    putVector(out, a);
    putVector(out, b);
    putVector(out, c);
    const std::uint16_t attributes = 0;
    put(out, &attributes, sizeof attributes);
  }
  return out;
}

}  // namespace repose::cli
