#include "repose/dem/output.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "repose/dem/atomic_file.h"

namespace repose::dem {

void writeSpheresCsv(const World& world, const std::string& path) {
  writeFileAtomically(path, [&world](std::ostream& out) {
    out << "x,y,z,radius,vx,vy,vz,clump\n" << std::setprecision(9);
    for (std::size_t s = 0; s < world.sphereCount(); ++s) {
      const Eigen::Vector3d x = world.spherePosition(s), v = world.sphereVelocity(s);
      out << x.x() << ',' << x.y() << ',' << x.z() << ',' << world.sphereRadius(s) << ',' << v.x() << ',' << v.y()
          << ',' << v.z() << ',' << world.sphereBody(s) << '\n';
    }
  });
}

namespace {

// VTK XML PolyData, ASCII: points plus optional vertex or polygon cells.
void writeSpheresVtp(const World& world, std::ostream& out) {
  const std::size_t n = world.sphereCount();
  out << std::setprecision(9);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" "
         "byte_order=\"LittleEndian\">\n<PolyData>\n"
      << "<Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n << "\">\n<PointData Scalars=\"radius\">\n"
      << "<DataArray type=\"Float64\" Name=\"radius\" format=\"ascii\">\n";
  for (std::size_t s = 0; s < n; ++s) out << world.sphereRadius(s) << '\n';
  out << "</DataArray>\n<DataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (std::size_t s = 0; s < n; ++s) {
    const Eigen::Vector3d v = world.sphereVelocity(s);
    out << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  }
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"clump\" format=\"ascii\">\n";
  for (std::size_t s = 0; s < n; ++s) out << world.sphereBody(s) << '\n';
  out << "</DataArray>\n</PointData>\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" "
         "format=\"ascii\">\n";
  for (std::size_t s = 0; s < n; ++s) {
    const Eigen::Vector3d x = world.spherePosition(s);
    out << x.x() << ' ' << x.y() << ' ' << x.z() << '\n';
  }
  out << "</DataArray>\n</Points>\n<Verts>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (std::size_t s = 0; s < n; ++s) out << s << '\n';
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t s = 0; s < n; ++s) out << s + 1 << '\n';
  out << "</DataArray>\n</Verts>\n</Piece>\n</PolyData>\n</VTKFile>\n";
}

// Walls as polygons: a plane as a square of side 2·extent around its point, a cylinder as a
// tube of 48 quads, an orifice plate as a ring of 48 quads around its hole.
void writeWallsVtp(const World& world, double extent, std::ostream& out) {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::vector<std::size_t>> polys;
  for (WallId k = 0; k < world.wallCount(); ++k) {
    if (world.wallKind(k) == World::WallKind::plane) {
      const PlaneDef p = world.wallPlane(k);
      const Eigen::Vector3d a = p.normal.unitOrthogonal(), b = p.normal.cross(a);
      const std::size_t first = points.size();
      for (int c = 0; c < 4; ++c)
        points.push_back(p.point + extent * ((c == 0 || c == 3 ? -1.0 : 1.0) * a + (c < 2 ? -1.0 : 1.0) * b));
      polys.push_back({first, first + 1, first + 2, first + 3});
    } else if (world.wallKind(k) == World::WallKind::orificePlate) {
      // A ring of 48 quads from the hole's rim out to `extent`.
      const OrificePlateDef o = world.wallOrificePlate(k);
      const Eigen::Vector3d a = o.normal.unitOrthogonal(), b = o.normal.cross(a);
      const int segments = 48;
      const std::size_t first = points.size();
      for (int i = 0; i < segments; ++i) {
        const double phi = 2 * M_PI * i / segments;
        const Eigen::Vector3d u = std::cos(phi) * a + std::sin(phi) * b;
        points.push_back(o.centre + o.holeRadius * u);
        points.push_back(o.centre + std::max(extent, 2 * o.holeRadius) * u);
      }
      for (int i = 0; i < segments; ++i) {
        const std::size_t p = first + 2 * i, q = first + 2 * ((i + 1) % segments);
        polys.push_back({p, q, q + 1, p + 1});
      }
    } else {
      const CylinderDef c = world.wallCylinder(k);
      const int segments = 48;
      const std::size_t first = points.size();
      for (int i = 0; i < segments; ++i) {
        const double phi = 2 * M_PI * i / segments;
        const Eigen::Vector3d r(c.radius * std::cos(phi), c.radius * std::sin(phi), 0);
        points.push_back(c.base + r);
        points.push_back(c.base + r + Eigen::Vector3d(0, 0, c.height));
      }
      for (int i = 0; i < segments; ++i) {
        const std::size_t a = first + 2 * i, b = first + 2 * ((i + 1) % segments);
        polys.push_back({a, b, b + 1, a + 1});
      }
    }
  }
  out << std::setprecision(9);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" "
         "byte_order=\"LittleEndian\">\n<PolyData>\n"
      << "<Piece NumberOfPoints=\"" << points.size() << "\" NumberOfPolys=\"" << polys.size() << "\">\n<Points>\n"
      << "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const auto& p : points) out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  out << "</DataArray>\n</Points>\n<Polys>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& poly : polys)
    for (std::size_t i : poly) out << i << '\n';
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  std::size_t offset = 0;
  for (const auto& poly : polys) out << (offset += poly.size()) << '\n';
  out << "</DataArray>\n</Polys>\n</Piece>\n</PolyData>\n</VTKFile>\n";
}

std::string frameName(const std::string& name, const char* part, std::size_t frame) {
  std::ostringstream s;
  s << name << part << '_' << std::setw(5) << std::setfill('0') << frame << ".vtp";
  return s.str();
}

}  // namespace

VtkSeries::VtkSeries(std::string directory, std::string name, double wallExtent)
    : directory_(std::move(directory)), name_(std::move(name)), wallExtent_(wallExtent) {
  std::error_code ec;
  std::filesystem::create_directories(directory_, ec);
  if (ec) throw std::runtime_error("VtkSeries: cannot create directory " + directory_ + ": " + ec.message());
}

void VtkSeries::write(const World& world) {
  const std::size_t frame = times_.size();
  const std::filesystem::path dir(directory_);
  writeFileAtomically((dir / frameName(name_, "", frame)).string(),
                      [&](std::ostream& o) { writeSpheresVtp(world, o); });
  writeFileAtomically((dir / frameName(name_, "_walls", frame)).string(),
                      [&](std::ostream& o) { writeWallsVtp(world, wallExtent_, o); });
  times_.push_back(world.time());
  writeFileAtomically((dir / (name_ + ".pvd")).string(), [&](std::ostream& o) {
    o << std::setprecision(12)
      << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
    for (std::size_t f = 0; f < times_.size(); ++f) {
      o << "<DataSet timestep=\"" << times_[f] << "\" part=\"0\" file=\"" << frameName(name_, "", f) << "\"/>\n";
      o << "<DataSet timestep=\"" << times_[f] << "\" part=\"1\" file=\"" << frameName(name_, "_walls", f) << "\"/>\n";
    }
    o << "</Collection>\n</VTKFile>\n";
  });
}

}  // namespace repose::dem
