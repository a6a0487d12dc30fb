#pragma once

// Inputs of the heap-lift benchmark shared with the LIGGGHTS decks in bench/liggghts/: the
// sphere list of a LIGGGHTS dump (the settled packing both codes start from), the clump
// template file (x y z r in mm, as LIGGGHTS' particletemplate/multisphere reads it) and the
// pose of a clump recovered from the positions of its spheres. Header-only: bench/ globs one
// executable per bench_*.cpp.

#include <cmath>
#include <cstddef>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/SVD>

#include "repose/dem/clump_shape.h"
#include "repose/dem/types.h"

namespace bench {

/// One sphere of a LIGGGHTS dump ("ITEM: ATOMS id ... x y z ... radius").
struct DumpSphere {
  long id = 0;                                         ///< LIGGGHTS atom id (1-based).
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< Centre [m].
  double radius = 0;                                   ///< [m]
};

/// Reads the last snapshot of a LIGGGHTS custom dump with at least the columns id, x, y, z,
/// radius; returns the spheres sorted by id. Throws naming the file and line on bad input.
inline std::vector<DumpSphere> readLiggghtsDump(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open LIGGGHTS dump '" + path + "'");
  std::map<long, DumpSphere> spheres;
  std::map<std::string, std::size_t> column;
  std::string line;
  std::size_t lineNo = 0;
  bool inAtoms = false;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.rfind("ITEM:", 0) == 0) {
      inAtoms = line.rfind("ITEM: ATOMS", 0) == 0;
      if (inAtoms) {  // a new snapshot: keep only the last one
        spheres.clear();
        column.clear();
        std::istringstream h(line.substr(11));
        std::string name;
        for (std::size_t c = 0; h >> name; ++c) column[name] = c;
        for (const char* need : {"id", "x", "y", "z", "radius"})
          if (!column.count(need))
            throw std::runtime_error(path + ":" + std::to_string(lineNo) + ": dump lacks column '" + need + "'");
      }
      continue;
    }
    if (!inAtoms || line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream row(line);
    std::vector<double> v;
    for (double x; row >> x;) v.push_back(x);
    if (v.size() < column.size())
      throw std::runtime_error(path + ":" + std::to_string(lineNo) + ": expected " + std::to_string(column.size()) +
                               " columns, got " + std::to_string(v.size()));
    DumpSphere s;
    s.id = static_cast<long>(v[column["id"]]);
    s.position = {v[column["x"]], v[column["y"]], v[column["z"]]};
    s.radius = v[column["radius"]];
    if (!(s.radius > 0))
      throw std::runtime_error(path + ":" + std::to_string(lineNo) + ": radius must be > 0, got " +
                               std::to_string(s.radius));
    spheres[s.id] = s;
  }
  if (spheres.empty()) throw std::runtime_error("LIGGGHTS dump '" + path + "' holds no atoms");
  std::vector<DumpSphere> out;
  out.reserve(spheres.size());
  for (auto& [id, s] : spheres) out.push_back(s);
  return out;
}

/// Reads a multisphere template ("x y z r" per line, '#' comments) scaled by `scale` (mm → m: 1e-3).
inline repose::dem::ClumpShape readClumpTemplate(const std::string& path, double scale) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open clump template '" + path + "'");
  repose::dem::ClumpShape shape;
  std::string line;
  for (std::size_t lineNo = 1; std::getline(in, line); ++lineNo) {
    line = line.substr(0, line.find('#'));
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream row(line);
    double x, y, z, r;
    if (!(row >> x >> y >> z >> r) || !(r > 0))
      throw std::runtime_error(path + ":" + std::to_string(lineNo) + ": expected 'x y z r' with r > 0");
    shape.centres.emplace_back(x * scale, y * scale, z * scale);
    shape.radii.push_back(r * scale);
  }
  if (shape.radii.empty()) throw std::runtime_error("clump template '" + path + "' holds no spheres");
  return shape;
}

/// The rigid motion that carries the template's sphere centres onto `placed` (same order):
/// least-squares rotation by the Kabsch SVD method (Kabsch 1976), translation from the
/// centroids. `rmsError` [m] returns the fit residual (0 for an exact rigid copy).
inline repose::dem::Pose fitClumpPose(const repose::dem::ClumpShape& shape, const std::vector<Eigen::Vector3d>& placed,
                                      double& rmsError) {
  const std::size_t n = shape.centres.size();
  if (placed.size() != n) throw std::invalid_argument("fitClumpPose: sphere count differs from the template");
  Eigen::Vector3d cTemplate = Eigen::Vector3d::Zero(), cPlaced = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < n; ++k) {
    cTemplate += shape.centres[k];
    cPlaced += placed[k];
  }
  cTemplate /= static_cast<double>(n);
  cPlaced /= static_cast<double>(n);
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (std::size_t k = 0; k < n; ++k) h += (shape.centres[k] - cTemplate) * (placed[k] - cPlaced).transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1 : 1;  // no reflection
  const Eigen::Matrix3d rotation = svd.matrixV() * d * svd.matrixU().transpose();
  repose::dem::Pose pose;
  pose.orientation = Eigen::Quaterniond(rotation).normalized();
  pose.position = cPlaced - rotation * cTemplate;
  double sum = 0;
  for (std::size_t k = 0; k < n; ++k)
    sum += (pose.orientation * shape.centres[k] + pose.position - placed[k]).squaredNorm();
  rmsError = std::sqrt(sum / static_cast<double>(n));
  return pose;
}

}  // namespace bench
