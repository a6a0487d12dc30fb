#pragma once

#include <string>
#include <vector>

#include "repose/dem/world.h"

namespace repose::dem {

/// Writes one row per sphere with the header `x,y,z,radius,vx,vy,vz,clump` (SI: m, m/s; clump
/// is the body index). Written atomically (temporary file + rename); throws naming the file.
void writeSpheresCsv(const World& world, const std::string& path);

/// A ParaView time series: each write() adds `<name>_<n>.vtp` (spheres: radius, velocity,
/// clump) and `<name>_walls_<n>.vtp` (planes as squares, cylinders as open tubes) in `directory`
/// and rewrites `<name>.pvd` atomically so it always lists every frame written.
class VtkSeries {
 public:
  VtkSeries(std::string directory, std::string name, double wallExtent = 0.2);
  void write(const World& world);
  std::size_t frames() const { return times_.size(); }

 private:
  std::string directory_, name_;
  double wallExtent_;
  std::vector<double> times_;
};

}  // namespace repose::dem
