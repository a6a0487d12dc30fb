// Time integration: velocity Verlet for translation; for rotation the angular momentum L
// (world frame) takes the same half kicks from the torque, and the orientation is advanced by
// the symmetric splitting of the free rigid-body rotor into rotations about the principal axes
// (Dullweber, Leimkuhler & McLachlan 1997, "Symplectic splitting methods for rigid body
// molecular dynamics"): 1(h/2) 2(h/2) 3(h) 2(h/2) 1(h/2). Each sub-rotation is exact, so the
// scheme is symplectic and time-reversible, keeps |L| and the world L exactly (torque-free) and
// the energy error bounded (O(h²), no drift). See docs/DEM.md.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <omp.h>

#include "small_angle.h"
#include "world_impl.h"

namespace dem {

namespace {

// Rotation about principal axis k by the angle φ = h L_k / I_k: the body turns by +φ, the body
// components of L by −φ. Only the half angle's sine and cosine are evaluated; those of φ follow.
inline void rotateAbout(int k, double h, Eigen::Quaterniond& q, Eigen::Vector3d& lBody, const Eigen::Vector3d& invI) {
  const SinCos half = sinCos(0.5 * h * lBody[k] * invI[k]);
  const double c = half.cos * half.cos - half.sin * half.sin, s = 2 * half.sin * half.cos;
  const int a = (k + 1) % 3, b = (k + 2) % 3;
  const double la = lBody[a], lb = lBody[b];
  lBody[a] = c * la + s * lb;
  lBody[b] = -s * la + c * lb;
  Eigen::Quaterniond r(half.cos, 0, 0, 0);
  r.vec()[k] = half.sin;
  q = q * r;
}

}  // namespace

bool World::Impl::driftAndPlace() {
  const std::size_t nb = bodies.size();
  const double h = dt;
  const double limit = 0.25 * skin * skin;  // (skin / 2)²: a sphere moved that far needs a new list
  const bool renormalise = (steps & 255) == 0;
  const std::size_t parts = parallel() ? static_cast<std::size_t>(threads()) : 1;
  const std::vector<std::uint32_t>& blocks = bodyBlocks(parts);
  std::vector<std::uint8_t> moved(parts, 0);  // per block: a sphere left its skin
  // The threads' body blocks of the force pass (forces.cpp), for the same cache locality.
  auto drift = [&](std::size_t b) -> bool {
    halfKick(b, h);
    const Eigen::Vector3d x = bodies.x[b] + h * bodies.v[b];
    bodies.x[b] = x;
    const Eigen::Vector3d& invI = bodies.invInertia[b];
    Eigen::Quaterniond q = bodies.q[b];
    const std::uint32_t s0 = bodies.firstSphere[b];
    if (bodies.isotropic[b]) {
      // ω = L / I is constant over the drift: one exact rotation by |ω| h about ω̂. A single
      // sphere sits at its centre of mass, so neither its position nor the physics depends on
      // the orientation, and its rotation matrix is not kept (world_impl.h).
      const Eigen::Vector3d w = bodies.L[b] * invI[0];
      const Eigen::Vector3d halfAngle = 0.5 * h * w;
      const CosSinc cs = cosSinc(halfAngle.squaredNorm());
      Eigen::Quaterniond r;
      r.w() = cs.cos;
      r.vec() = cs.sinc * halfAngle;
      q = r * q;
      // r is a unit quaternion to rounding: renormalising every 256 steps keeps |q| − 1 at
      // rounding level and takes a square root and a division out of this path.
      if (renormalise) q.normalize();
      bodies.q[b] = q;
      bodies.w[b] = w;
      updateSpinRate(b);
      spheres.x[s0] = x;
      return (x - spheres.xRef[s0]).squaredNorm() > limit;
    }
    Eigen::Vector3d lBody = bodies.rot[b].transpose() * bodies.L[b];
    rotateAbout(0, 0.5 * h, q, lBody, invI);
    rotateAbout(1, 0.5 * h, q, lBody, invI);
    rotateAbout(2, h, q, lBody, invI);
    rotateAbout(1, 0.5 * h, q, lBody, invI);
    rotateAbout(0, 0.5 * h, q, lBody, invI);
    q.normalize();
    bodies.q[b] = q;
    const Eigen::Matrix3d rot = q.toRotationMatrix();
    bodies.rot[b] = rot;
    bodies.w[b] = rot * lBody.cwiseProduct(invI);
    updateSpinRate(b);
    const std::uint32_t s1 = s0 + bodies.sphereCount[b];
    bool far = false;
    for (std::uint32_t s = s0; s < s1; ++s) {
      const Eigen::Vector3d xs = x + rot * spheres.offset[s];
      spheres.x[s] = xs;
      far = far || (xs - spheres.xRef[s]).squaredNorm() > limit;
    }
    return far;
  };
  if (parts == 1) {
    bool far = false;
    for (std::size_t b = 0; b < nb; ++b) far = drift(b) || far;
    moved[0] = far;
  } else {
#pragma omp parallel num_threads(static_cast <int>(parts))
    {
      const auto stride = static_cast<std::size_t>(omp_get_num_threads());
      for (auto k = static_cast<std::size_t>(omp_get_thread_num()); k < parts; k += stride) {
        bool far = false;  // local: neighbouring flags share a cache line
        for (std::size_t b = blocks[k]; b < blocks[k + 1]; ++b) far = drift(b) || far;
        moved[k] = far;
      }
    }
  }
  for (Wall& w : walls) w.point += h * w.velocity;
  return !listValid || std::find(moved.begin(), moved.end(), 1) != moved.end();
}

void World::Impl::guard(bool bodyFlagged) const {
  long bad = -1;
  if (bodyFlagged)
    for (std::size_t b = 0; b < bodies.size() && bad < 0; ++b)
      if (unstable(b)) bad = static_cast<long>(b);
  // The common case returns before anything is allocated.
  if (bad < 0 && std::max(worstPairOverlap, worstWallOverlap) <= def.maxOverlapFraction) return;
  std::ostringstream why;
  if (bad >= 0) {
    const auto b = static_cast<std::size_t>(bad);
    if (!bodies.x[b].allFinite() || !bodies.v[b].allFinite() || !(bodies.w[b].squaredNorm() < 1e300))
      why << "body " << b << " has a non-finite position or velocity";
    else
      why << "body " << b << " moves at " << bodies.v[b].norm() << " m/s (limit " << def.maxSpeed << " m/s)";
  } else {
    // Largest overlap relative to the smaller radius (tracked by the force loops): find the pair.
    double worst = 0;
    std::size_t wi = 0, wj = 0;
    const std::size_t n = spheres.size();
    for (std::size_t i = 0; i < n; ++i)
      for (std::uint32_t p = pairs.rowStart[i]; p < pairs.rowStart[i + 1]; ++p) {
        if (!pairs.touching[p]) continue;
        const std::uint32_t j = pairs.j[p];
        const double overlap = spheres.r[i] + spheres.r[j] - (spheres.x[j] - spheres.x[i]).norm();
        const double rel = overlap / std::min(spheres.r[i], spheres.r[j]);
        if (rel > worst) worst = rel, wi = i, wj = j;
      }
    if (worstWallOverlap > worst)
      why << "a sphere overlaps a wall by " << worstWallOverlap * 100 << " % of its radius";
    else
      why << "spheres " << wi << " and " << wj << " overlap by " << worst * 100 << " % of the smaller radius";
    why << " (limit " << def.maxOverlapFraction * 100 << " %)";
  }
  std::ostringstream msg;
  msg << "dem::World: the run went unstable at step " << steps << " (t = " << time << " s): " << why.str()
      << "; reduce the time step (now " << dt << " s; WorldDef::timeStep or rayleighFraction)";
  throw std::runtime_error(msg.str());
}

}  // namespace dem
