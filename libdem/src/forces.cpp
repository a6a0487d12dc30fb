// Contact forces: one pass over the bodies. A body's spheres compute their wall contacts and the
// Verlet pairs of their rows, summing what acts on the body itself in registers and leaving the
// partner's share for the partner's body (no atomics): in the partner's column slot, or added to
// the partner's running sum where that gives the same bits (addColumns, docs/DEM.md). The pairs in
// which a sphere is j come from rows of lower spheres, already computed by the time the pass
// reaches it, so the body adds its column terms and takes its second half kick at once, while its
// data is in cache. Only a body with a column pair from a lower thread's block may have to wait
// for that block's feeders, the bodies whose rows write other blocks' columns. A thread computes
// its feeders' contacts first and says so, and within a step the threads never meet at a barrier:
// in a contiguous block of a spatial order the feeders lie at its end, and a higher block would
// otherwise wait for the lower one to finish. Each body sums its terms in the same order whatever
// the threads: the result does not depend on their number.
// Within World::advance a kicked body also drifts on into the next step in the same pass: no
// later contact of this step reads it, and the separate drift pass with its fork and join, and
// the imbalance of its own, is saved. The steps up to the next list rebuild run in one parallel
// region: the threads meet between two steps at a spin barrier, where the last to arrive counts
// the step and moves the walls, instead of a fork and a join of the OpenMP runtime per step.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>

#include <omp.h>
#include <strings.h>

#include "body_drift.h"
#include "world_impl.h"

namespace repose::dem {

double World::Impl::pairContacts(std::size_t i, std::int64_t& touching, Eigen::Vector3d& force,
                                 Eigen::Vector3d& torque) {
  double worst = 0;
  const contact::Model& m = model;
  const double step = dt;
  const Eigen::Vector3d xi = spheres.x[i];
  const double ri = spheres.r[i], invRi = spheres.invR[i];
  const std::uint32_t bi = spheres.body[i];
  const MaterialId mi = spheres.material[i];
  // i's body constants in locals: the loop's stores could otherwise alias them.
  const BodyConstants ki = constantsOf(bi);
  for (std::uint32_t p = pairs.rowStart[i]; p < pairs.rowStart[i + 1]; ++p) {
    const std::uint32_t j = pairs.j[p];
    const Eigen::Vector3d d = spheres.x[j] - xi;
    const double rj = spheres.r[j];
    const double dist2 = d.squaredNorm();
    const double sum = ri + rj;
    if (dist2 >= sum * sum) {
      if (pairs.touching[p]) {
        pairs.touching[p] = 0;
        pairs.colResult[pairs.pairCol[p]] = {};  // j's body adds every column slot
        pairs.history[p] = {};
        if (rollingSprings()) pairs.rollingSpring[p].setZero();
      }
      continue;
    }
    // Divisions are the slow operations here: one reciprocal, and the pair's R* and m* come
    // precomputed with the list.
    const double dist = std::sqrt(dist2), invDist = 1 / dist;
    const std::uint32_t bj = spheres.body[j];
    contact::Contact c{};
    c.n = d * invDist;
    c.overlap = sum - dist;
    worst = std::max(worst, c.overlap * std::max(invRi, spheres.invR[j]));
    // Contact point cp = x_i + (R_i − δ/2) n. Two single spheres (centre = centre of mass) have
    // their arms along n, cp − x_i = a_i n and cp − x_j = −a_j n, which saves two cross
    // products and the body positions; clumps need the arms themselves.
    const BodyConstants& kj = constantsOf(bj);
    const bool spheresOnly = ki.isotropic && kj.isotropic;
    const double ai = ri - 0.5 * c.overlap, aj = rj - 0.5 * c.overlap;
    Eigen::Vector3d armI = Eigen::Vector3d::Zero(), armJ = Eigen::Vector3d::Zero();
    if (spheresOnly) {
      c.vRel = bodies.v[bi] - bodies.v[bj] + (ai * bodies.w[bi] + aj * bodies.w[bj]).cross(c.n);
    } else {
      const Eigen::Vector3d cp = xi + ai * c.n;
      armI = cp - bodies.x[bi];
      armJ = cp - bodies.x[bj];
      c.vRel = (bodies.v[bi] + bodies.w[bi].cross(armI)) - (bodies.v[bj] + bodies.w[bj].cross(armJ));
    }
    c.rStar = pairs.reduced[p].rStar;
    c.mStar = pairs.reduced[p].mStar;
    c.omegaI = bodies.w[bi];
    c.omegaJ = bodies.w[bj];
    c.wall = false;
    if (m.rolling == contact::Rolling::typeA) {
      c.leverI = ki.isotropic ? ai : armI.norm();
      c.leverJ = kj.isotropic ? aj : armJ.norm();
      c.inertiaOverDtI = ki.minInertia * invDt;
      c.inertiaOverDtJ = kj.minInertia * invDt;
      c.rateI = bodies.spin[bi].rate, c.invRateI = bodies.spin[bi].invRate;
      c.rateJ = bodies.spin[bj].rate, c.invRateJ = bodies.spin[bj].invRate;
    } else if (m.rolling == contact::Rolling::typeC) {
      const double li = spheresOnly ? ai * ai : armI.squaredNorm(), lj = spheresOnly ? aj * aj : armJ.squaredNorm();
      c.rollingInertia = 1 / (1 / (ki.minInertia + ki.mass * li) + 1 / (kj.minInertia + kj.mass * lj));
    }
    const contact::Result r = contact::contactForce(m, materials.pair(mi, spheres.material[j]), c, pairs.history[p],
                                                    rollingSprings() ? &pairs.rollingSpring[p] : nullptr, step);
    if (!pairs.touching[p]) pairs.touching[p] = 1;
    ++touching;
    force += r.force;
    Eigen::Vector3d torqueJ;
    if (spheresOnly) {
      const Eigen::Vector3d nf = c.n.cross(r.force);
      torque += ai * nf + r.rollingI;
      torqueJ = aj * nf + r.rollingJ;
    } else {
      torque += armI.cross(r.force) + r.rollingI;
      torqueJ = armJ.cross(-r.force) + r.rollingJ;
    }
    // j's share: into its slot, or added at once to its sum; x − F and x + (−F) are the same bits.
    if (pairs.viaSlots[bj]) {
      PairList::ColumnResult& out = pairs.colResult[pairs.pairCol[p]];
      out.force = -r.force;
      out.torque = torqueJ;
    } else {
      PairList::ColumnResult& sum = pairs.columnSum[bj];
      sum.force -= r.force;
      sum.torque += torqueJ;
    }
  }
  return worst;
}

double World::Impl::wallContacts(std::size_t s, std::int64_t& touching, Eigen::Vector3d& force,
                                 Eigen::Vector3d& torque) {
  double worst = 0;
  const std::size_t nw = walls.size();
  const Eigen::Vector3d xs = spheres.x[s];
  const double rs = spheres.r[s];
  for (std::size_t k = 0; k < nw; ++k) {
    const Wall& wall = walls[k];
    // Normal from the sphere to the wall and the overlap; most spheres touch no wall, so the
    // test avoids the square root and the history is written only when a contact ends.
    Eigen::Vector3d n = Eigen::Vector3d::Zero();  // set wherever overlap > 0; zeroed for the compiler
    double overlap = -1;
    if (wall.kind == WallKind::plane) {
      const double gap = (xs - wall.point).dot(wall.normal);
      overlap = rs - gap;
      n = -wall.normal;
    } else if (wall.kind == WallKind::orificePlate) {
      // A thin plate touched from either side: over the plate the nearest point is the foot of
      // the normal, over the hole it is on the hole's rim (continuous at the rim).
      const Eigen::Vector3d d = xs - wall.point;
      const double h = d.dot(wall.normal);
      if (std::abs(h) < rs) {
        const Eigen::Vector3d inPlane = d - h * wall.normal;
        const double rho2 = inPlane.squaredNorm();
        if (rho2 >= wall.radius * wall.radius) {
          overlap = rs - std::abs(h);
          n = h >= 0 ? Eigen::Vector3d(-wall.normal) : wall.normal;
        } else if (const double rho = std::sqrt(rho2); rho > 0) {
          const Eigen::Vector3d toRim = wall.point + inPlane * (wall.radius / rho) - xs;
          const double distance = toRim.norm();
          if (distance < rs && distance > 0) {
            overlap = rs - distance;
            n = toRim / distance;
          }
        }
      }
    } else {
      // Only the inner face between the rims, touched from inside (centre within the radius).
      const double z = xs.z() - wall.point.z();
      const double dx = xs.x() - wall.point.x(), dy = xs.y() - wall.point.y();
      const double rho2 = dx * dx + dy * dy, inner = wall.radius - rs;
      if (z >= 0 && z <= wall.height && rho2 < wall.radius * wall.radius && (inner < 0 || rho2 > inner * inner)) {
        const double rho = std::sqrt(rho2);
        if (rho > 0) {
          overlap = rho + rs - wall.radius;
          n = Eigen::Vector3d(dx, dy, 0) * (1 / rho);
        }
      }
    }
    const std::size_t slot = s * nw + k;
    if (overlap <= 0) {
      if (wallTouching[slot]) {
        wallTouching[slot] = 0;
        wallHistory[slot] = {};
        if (rollingSprings()) wallRollingSpring[slot].setZero();
      }
      continue;
    }
    const std::uint32_t b = spheres.body[s];
    worst = std::max(worst, overlap * spheres.invR[s]);
    contact::Contact c{};
    c.n = n;
    c.overlap = overlap;
    const Eigen::Vector3d cp = xs + (rs - 0.5 * overlap) * n;
    const Eigen::Vector3d arm = cp - bodies.x[b];
    c.vRel = bodies.v[b] + bodies.w[b].cross(arm) - wall.velocity;
    c.rStar = rs;
    const BodyConstants& body = constantsOf(b);
    c.mStar = body.mass;
    c.omegaI = bodies.w[b];
    c.omegaJ.setZero();
    c.wall = true;
    if (model.rolling == contact::Rolling::typeA) {
      c.leverI = body.isotropic ? rs - 0.5 * overlap : arm.norm();
      c.inertiaOverDtI = body.minInertia * invDt;
      c.rateI = bodies.spin[b].rate, c.invRateI = bodies.spin[b].invRate;
    } else if (model.rolling == contact::Rolling::typeC) {
      c.rollingInertia = body.minInertia + body.mass * arm.squaredNorm();
    }
    const contact::Result r =
        contact::contactForce(model, materials.pair(spheres.material[s], wall.material), c, wallHistory[slot],
                              rollingSprings() ? &wallRollingSpring[slot] : nullptr, dt);
    wallTouching[slot] = 1;
    ++touching;
    force += r.force;
    torque += arm.cross(r.force) + r.rollingI;
  }
  return worst;
}

void World::Impl::addColumns(std::size_t b, Eigen::Vector3d& force, Eigen::Vector3d& torque) {
  // The same sum whichever way the terms came: the body's column terms in column order (its
  // spheres in turn, each in pair order), from zero, then added to the body's own terms. A
  // single sphere's column order is the pair order in which its running sum grows.
  Eigen::Vector3d columnForce = Eigen::Vector3d::Zero(), columnTorque = Eigen::Vector3d::Zero();
  const std::uint32_t s0 = bodies.firstSphere[b];
  if (pairs.viaSlots[b]) {
    for (std::uint32_t k = pairs.colStart[s0]; k < pairs.colStart[s0 + bodies.sphereCount[b]]; ++k) {
      columnForce += pairs.colResult[k].force;
      columnTorque += pairs.colResult[k].torque;
    }
  } else {
    PairList::ColumnResult& sum = pairs.columnSum[b];
    columnForce = sum.force;
    columnTorque = sum.torque;
    sum = {};
  }
  force += columnForce;
  torque += columnTorque;
}

// OMP_WAIT_POLICY, as the OpenMP runtime reads it, applied to the threads' own waits.
static WaitPolicy waitPolicy() {
  static const WaitPolicy policy = [] {
    const char* value = std::getenv("OMP_WAIT_POLICY");
    if (value != nullptr && strcasecmp(value, "active") == 0) return WaitPolicy::active;
    if (value != nullptr && strcasecmp(value, "passive") == 0) return WaitPolicy::passive;
    return WaitPolicy::yielding;
  }();
  return policy;
}

namespace {

constexpr std::int64_t noBody = -1;

// What one block of one step found: the largest overlap / radius (pair, wall), the contacts, the
// lowest body too fast or not finite, whether a sphere left its skin in the drift into the next
// step. One cache line each: blocks of different threads must not share one (false sharing).
struct alignas(64) Tally {
  double worstPair = 0, worstWall = 0;
  std::int64_t pairs = 0, walls = 0;
  std::int64_t unstable = noBody;
  bool moved = false;
  double seconds = 0;  // the thread's time on the block, waits excluded
};

// The step's tallies in block order: the first unstable body is then the lowest.
Tally sumTallies(const std::vector<Tally>& tally) {
  Tally sum;
  for (const Tally& t : tally) {
    sum.worstPair = std::max(sum.worstPair, t.worstPair);
    sum.worstWall = std::max(sum.worstWall, t.worstWall);
    sum.pairs += t.pairs;
    sum.walls += t.walls;
    if (sum.unstable == noBody) sum.unstable = t.unstable;
    sum.moved = sum.moved || t.moved;
  }
  return sum;
}

// A block's feeders (bodies whose rows write columns of higher blocks) compute their contacts
// first and then publish it, stamped with the step: a higher block's body that needs these
// columns finishes at its turn if they are done, else after its own block, and waits only if
// they are still not done then.
struct alignas(64) Progress {
  std::atomic<std::int64_t> feedersStep{-1};
};

}  // namespace

World::Impl::Steps World::Impl::contactSteps(std::int64_t maxSteps, bool kick) {
  using clock = std::chrono::steady_clock;
  auto sec = [](clock::time_point a, clock::time_point b) { return std::chrono::duration<double>(b - a).count(); };
  const std::size_t parts = parallel() ? static_cast<std::size_t>(threads()) : 1;
  const std::vector<std::uint32_t>& blocks = bodyBlocks(parts);
  std::vector<Tally> tally(parts);
  std::vector<Progress> progress(parts);
  if (deferredBodies.size() < parts) deferredBodies.resize(parts);
  if (pairs.columnSum.size() != bodies.size()) pairs.columnSum.assign(bodies.size(), {});
  SpinBarrier barrier;
  const WaitPolicy policy = waitPolicy();
  Steps done;
  bool stop = false;  // written by the master between the two barriers of a step
  DriftStep next{};
  bool driftNext = false;

  auto columnsReady = [&](std::uint32_t b, std::size_t k, std::int64_t step) {
    const std::uint32_t first = pairs.firstColumnRow[b], last = pairs.lastColumnRow[b];
    for (std::size_t m = 0; m < k; ++m) {
      const auto mStart = static_cast<std::uint32_t>(sphereBegin(blocks[m]));
      const auto mEnd = static_cast<std::uint32_t>(sphereBegin(blocks[m + 1]));
      if (first >= mEnd || last < mStart) continue;  // no row of block m writes b's columns
      if (progress[m].feedersStep.load(std::memory_order_acquire) != step) return false;
    }
    return true;
  };
  // Out of line and cold: the contact pass rarely waits, and the spin loop with its yield call
  // would otherwise crowd the registers of the loop around it.
  auto waitForColumns = [&](std::uint32_t b, std::size_t k, std::int64_t step) __attribute__((noinline, cold)) {
    const clock::time_point waitBegin = clock::now();
    spinUntil([&] { return columnsReady(b, k, step); }, policy);
    return clock::now() - waitBegin;
  };
  // Every contact of body b is computed by now, and no later one reads it: b takes its second
  // half kick and, within World::advance, goes on at once into the next step's drift. Both kicks
  // take the force and torque from registers; they are stored (48 bytes per body) only where the
  // batch returns, for the next call's first drift and for World::bodyForce. After a step that
  // stops the batch on an unstable body, the guard throws with the forces of the step before.
  auto finish = [&](std::size_t b, const Eigen::Vector3d& force, const Eigen::Vector3d& torque, Tally& t)
      __attribute__((always_inline)) {
    if (!kick || !driftNext) {
      bodies.f[b] = force;
      bodies.t[b] = torque;
    }
    if (!kick) return;
    const BodyConstants k = constantsOf(b);  // a copy: the kick's stores could alias a reference
    bool unstableBody = false;
    if (driftNext && k.isotropic) {
      t.moved = kickAndDriftSphere(b, next, k, force, torque, unstableBody) || t.moved;
    } else {
      halfKick(b, dt, k, force, torque);
      updateSpin(b, k);
      unstableBody = unstable(b);
      if (driftNext) t.moved = driftBody(b, next, k, force, torque) || t.moved;
    }
    if (unstableBody && (t.unstable == noBody || static_cast<std::int64_t>(b) < t.unstable))
      t.unstable = static_cast<std::int64_t>(b);
  };
  // Every term on body b in a fixed order: gravity, each sphere's walls and row pairs (the column
  // slots come when it finishes).
  auto bodyContacts = [&](std::uint32_t b, Tally& t, Eigen::Vector3d& force, Eigen::Vector3d& torque) {
    force = constantsOf(b).mass * def.gravity;
    torque.setZero();
    const std::uint32_t s0 = bodies.firstSphere[b], s1 = s0 + bodies.sphereCount[b];
    for (std::uint32_t s = s0; s < s1; ++s) {
      if (wallNear[s]) t.worstWall = std::max(t.worstWall, wallContacts(s, t.walls, force, torque));
      t.worstPair = std::max(t.worstPair, pairContacts(s, t.pairs, force, torque));
    }
  };
  // One block of one step. Each thread keeps to its own blocks of bodies (and their spheres), as
  // in the drift: what one thread writes, the same thread reads next, so the state does not travel
  // between the cores' caches every step.
  auto block = [&](std::size_t k, std::int64_t step) {
    const clock::time_point blockBegin = clock::now();
    clock::duration waited{};
    Tally t;  // accumulated locally, stored once
    std::vector<std::uint32_t>& deferred = deferredBodies[k].value;
    deferred.clear();
    // Feeders first, finished last: their columns may come from any row of the block.
    for (const std::uint32_t b : feeders[k]) {
      Eigen::Vector3d force, torque;  // per body: kept in registers
      bodyContacts(b, t, force, torque);
      bodies.f[b] = force;
      bodies.t[b] = torque;
      deferred.push_back(b);
    }
    if (parts > 1) progress[k].feedersStep.store(step, std::memory_order_release);
    const std::uint32_t blockStart = static_cast<std::uint32_t>(sphereBegin(blocks[k]));
    for (std::uint32_t b = blocks[k]; b < blocks[k + 1]; ++b) {
      if (feeder[b]) continue;
      Eigen::Vector3d force, torque;  // per body: kept in registers
      bodyContacts(b, t, force, torque);
      // The block's lower rows are done (feeders or earlier in this loop); a lower block's may not be.
      if (pairs.firstColumnRow[b] < blockStart && !columnsReady(b, k, step)) {
        bodies.f[b] = force;
        bodies.t[b] = torque;
        deferred.push_back(b);
        continue;
      }
      addColumns(b, force, torque);
      finish(b, force, torque, t);
    }
    for (const std::uint32_t b : deferred) {
      if (!columnsReady(b, k, step)) waited += waitForColumns(b, k, step);
      Eigen::Vector3d force = bodies.f[b], torque = bodies.t[b];
      addColumns(b, force, torque);
      finish(b, force, torque, t);
    }
    if (parts > 1) t.seconds = std::chrono::duration<double>(clock::now() - blockBegin - waited).count();
    tally[k] = t;
  };
  // The serial part between the steps: the blocks' tallies summed, the step counted and the walls
  // moved on; it says whether the batch ends here: at its last step, before a list rebuild, or at
  // an unstable body.
  auto closeStep = [&](std::int64_t s) {
    if (blockSeconds.size() == parts)
      for (std::size_t k = 0; k < parts; ++k) blockSeconds[k] += tally[k].seconds;
    const Tally sum = sumTallies(tally);
    worstPairOverlap = sum.worstPair;
    worstWallOverlap = sum.worstWall;
    profile.pairContacts += sum.pairs;
    profile.wallContacts += sum.walls;
    profile.pairsListed += static_cast<std::int64_t>(pairs.size());
    done.steps = s + 1;
    done.unstableBody = sum.unstable;
    if (!kick) return true;
    time += dt;
    ++steps;
    ++profile.steps;
    if (sum.unstable != noBody || s + 1 == maxSteps) return true;
    moveWalls();  // the rest of the next step's drift
    done.stale = sum.moved || !listValid;
    return done.stale;
  };
  auto prepareStep = [&](std::int64_t s) {
    driftNext = kick && s + 1 < maxSteps;
    next = driftStep(steps + 1);
  };
  auto run = [&](std::size_t part, std::size_t stride, bool master) {
    for (std::int64_t s = 0; s < maxSteps; ++s) {
      const clock::time_point stepBegin = clock::now();
      for (std::size_t k = part; k < parts; k += stride) block(k, s);
      if (stride == 1) {
        const clock::time_point contactsDone = clock::now();
        const bool last = closeStep(s);
        profile.contacts += sec(stepBegin, contactsDone);
        profile.gather += sec(contactsDone, clock::now());
        if (last) return;
        prepareStep(s + 1);
        continue;
      }
      // Every block of the step is done: the last thread to finish closes it while the others
      // wait, then all go on or all stop. The closing thread reads the others' tallies and
      // writes what all read next (walls, drift step, stop) before the barrier releases them.
      const clock::time_point contactsDone = clock::now();
      barrier.waitAfter(static_cast<int>(stride), policy, [&] {
        stop = closeStep(s);
        if (!stop) prepareStep(s + 1);
      });
      if (master) {
        profile.contacts += sec(stepBegin, contactsDone);
        profile.gather += sec(contactsDone, clock::now());
      }
      if (stop) return;
    }
  };
  prepareStep(0);
  if (parts == 1) {
    run(0, 1, true);
  } else {
#pragma omp parallel num_threads(static_cast <int>(parts))
    run(static_cast<std::size_t>(omp_get_thread_num()), static_cast<std::size_t>(omp_get_num_threads()),
        omp_get_thread_num() == 0);
  }
  return done;
}

const std::vector<std::uint32_t>& World::Impl::bodyBlocks(std::size_t parts) {
  if (blocks.size() != parts + 1 || blocks.back() != bodies.size()) partitionBodies(parts);
  return blocks;
}

void World::Impl::estimateBodyWork(std::size_t begin, std::size_t end, bool rows) {
  // Rough costs in ns on the 2-core VM of docs/PERFORMANCE.md: a body's drift and gather, a
  // sphere's placement and wall tests, a listed pair's distance test and a touching contact's force.
  constexpr double perBody = 100, perSphere = 15, perPair = 4, perContact = 80;
  for (std::size_t b = begin; b < end; ++b) {
    const std::uint32_t s0 = bodies.firstSphere[b], s1 = s0 + bodies.sphereCount[b];
    double w = perBody + perSphere * (s1 - s0);
    std::uint32_t lastPartner = 0;
    if (rows) {
      for (std::uint32_t p = pairs.rowStart[s0]; p < pairs.rowStart[s1]; ++p)
        w += perPair + perContact * pairs.touching[p];
      for (std::size_t k = s0 * wallStride; k < s1 * wallStride; ++k) w += perContact * wallTouching[k];
      // Rows are sorted by j: a row's last partner is its highest.
      for (std::uint32_t s = s0; s < s1; ++s)
        if (pairs.rowStart[s + 1] > pairs.rowStart[s])
          lastPartner = std::max(lastPartner, pairs.j[pairs.rowStart[s + 1] - 1] + 1);
    }
    bodyWork[b] = w;
    bodyLastPartner[b] = lastPartner;
  }
}

void World::Impl::partitionBodies(std::size_t parts, bool workEstimated) {
  // Contiguous blocks of bodies of about equal work (estimateBodyWork). After the spatial re-sort
  // a block is also a compact region of space.
  const std::size_t nb = bodies.size();
  const bool rows = listValid && pairs.rowStart.size() == spheres.size() + 1;
  // A clump's column terms come in pair order, interleaved over its spheres, not in column order.
  pairs.viaSlots.resize(nb);
  for (std::size_t b = 0; b < nb; ++b) pairs.viaSlots[b] = bodies.sphereCount[b] > 1;
  feeders.resize(parts);
  for (std::vector<std::uint32_t>& f : feeders) f.clear();
  feeder.assign(nb, 0);
  if (parts == 1) {
    blocks.assign({0, static_cast<std::uint32_t>(nb)});
    blockShare.assign(1, 1.0);
    blockSeconds.assign(1, 0);
    return;
  }
  if (!workEstimated) {
    bodyWork.resize(nb);
    bodyLastPartner.resize(nb);
    estimateBodyWork(0, nb, rows);
  }
  // Shares: equal at first; then each block's measured rate (estimated work per second) since the
  // last partition sets its next share, half-way from the old one, to damp the host's noise. The
  // partition never changes the results, only who computes what.
  const bool sameParts = blocks.size() == parts + 1 && blockShare.size() == parts;
  if (!sameParts) {
    blockShare.assign(parts, 1.0 / static_cast<double>(parts));
  } else {
    followRates(blockShare, blockSeconds);
  }
  blockSeconds.assign(parts, 0);
  std::vector<double> prefix(nb + 1, 0);
  for (std::size_t b = 0; b < nb; ++b) prefix[b + 1] = prefix[b] + bodyWork[b];
  blocks.assign(parts + 1, static_cast<std::uint32_t>(nb));
  blocks[0] = 0;
  double cumulative = 0;
  for (std::size_t k = 1; k < parts; ++k) {
    cumulative += blockShare[k - 1];
    const double target = prefix[nb] * cumulative;
    blocks[k] = static_cast<std::uint32_t>(std::lower_bound(prefix.begin(), prefix.end(), target) - prefix.begin());
    blocks[k] = std::max(blocks[k], blocks[k - 1]);
  }
  // Feeders: a body with a row pair whose j lies beyond its block.
  if (!rows) return;
  for (std::size_t k = 0; k + 1 < parts; ++k) {
    const std::size_t end = sphereBegin(blocks[k + 1]);
    for (std::uint32_t b = blocks[k]; b < blocks[k + 1]; ++b) {
      feeder[b] = bodyLastPartner[b] > end;
      if (feeder[b]) feeders[k].push_back(b);
    }
  }
  // A feeder's rows run before the block's others, and a higher block's partner may be finished
  // by another thread: the partners of these rows take their column terms from the slots.
  for (std::size_t k = 0; k + 1 < parts; ++k)
    for (const std::uint32_t b : feeders[k]) {
      const std::uint32_t s0 = bodies.firstSphere[b], s1 = s0 + bodies.sphereCount[b];
      for (std::uint32_t p = pairs.rowStart[s0]; p < pairs.rowStart[s1]; ++p)
        pairs.viaSlots[spheres.body[pairs.j[p]]] = 1;
    }
}

}  // namespace repose::dem
