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

#include "body_drift.h"
#include "world_impl.h"

namespace repose::dem {

bool World::Impl::driftAndPlace() {
  const std::size_t nb = bodies.size();
  const DriftStep step = driftStep(steps);
  const std::size_t parts = parallel() ? static_cast<std::size_t>(threads()) : 1;
  const std::vector<std::uint32_t>& blocks = bodyBlocks(parts);
  std::vector<std::uint8_t> moved(parts, 0);  // per block: a sphere left its skin
  // The threads' body blocks of the force pass (forces.cpp), for the same cache locality.
  auto drift = [&](std::size_t b) { return driftBody(b, step, constantsOf(b), bodies.f[b], bodies.t[b]); };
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
  moveWalls();
  return !listValid || std::find(moved.begin(), moved.end(), 1) != moved.end();
}

void World::Impl::guard(std::int64_t unstableBody) const {
  // The common case returns before anything is allocated.
  if (unstableBody < 0 && std::max(worstPairOverlap, worstWallOverlap) <= def.maxOverlapFraction) return;
  std::ostringstream why;
  if (unstableBody >= 0) {
    // The message gives the public body number; the state may be the next step's drift of it.
    const auto b = static_cast<std::size_t>(unstableBody);
    if (!bodies.x[b].allFinite() || !bodies.v[b].allFinite() || !(bodies.w[b].squaredNorm() < 1e300))
      why << "body " << bodyId[b] << " has a non-finite position or velocity";
    else
      why << "body " << bodyId[b] << " moves at " << bodies.v[b].norm() << " m/s (limit " << def.maxSpeed << " m/s)";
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
      why << "spheres " << sphereId[wi] << " and " << sphereId[wj] << " overlap by " << worst * 100
          << " % of the smaller radius";
    why << " (limit " << def.maxOverlapFraction * 100 << " %)";
  }
  std::ostringstream msg;
  msg << "dem::World: the run went unstable at step " << steps << " (t = " << time << " s): " << why.str()
      << "; reduce the time step (now " << dt << " s; WorldDef::timeStep or rayleighFraction)";
  throw UnstableRunError(msg.str(), why.str(), steps, time, dt);
}

}  // namespace repose::dem
