#pragma once

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <optional>
#include <thread>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "contact/kernel.h"
#include "contact/models.h"
#include "material_table.h"
#include "repose/dem/world.h"

namespace repose::dem {

/// A clump template: sphere offsets in the principal frame, stored once.
struct ClumpType {
  ClumpShape shape;  ///< as given (template frame)
  MaterialId material = 0;
  MassProperties mass;
  Eigen::Quaterniond principal;          ///< principal frame → template frame
  std::vector<Eigen::Vector3d> offsets;  ///< sphere centres relative to the COM, principal frame
};

/// What every body of one clump type shares, in a table of a few entries (it stays in L1) read
/// through Bodies::type: per-body copies would be 49 more bytes per body to stream through the
/// cache in every step, and more lines to fetch for each contact partner.
struct BodyConstants {
  double mass = 0, invMass = 0;
  Eigen::Vector3d invInertia = Eigen::Vector3d::Zero();  ///< 1 / principal moments
  double minInertia = 0;                                 ///< smallest principal moment
  bool isotropic = false;                                ///< all principal moments equal (a single sphere)
};

/// A wall slot: planes (also box faces), z-axis cylinders and orifice plates, with a prescribed
/// velocity. The fields are those of the first two (the restart file stores the slots as they
/// are): an orifice plate is its hole's centre, the plate's normal and the hole's radius.
struct Wall {
  World::WallKind kind = World::WallKind::plane;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< plane point / cylinder base centre / hole centre
  Eigen::Vector3d normal{0, 0, 1};                  ///< plane normal (towards the particles) / plate normal
  double radius = 0, height = 0;                    ///< cylinder; radius: an orifice plate's hole
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  MaterialId material = 0;
};

/// Body state, one array per field (structure of arrays). Hot fields first.
struct Bodies {
  std::vector<Eigen::Vector3d> x, v, L, w, f, t;  ///< COM, velocity, angular momentum, ω, force, torque
  /// |ω| and its reciprocal (0 for ω = 0), set with ω in the drift: the rolling torque of every
  /// contact of the body needs ω̂, and a norm per body is cheaper than one per contact.
  struct SpinRate {
    double rate = 0, invRate = 0;
  };
  std::vector<SpinRate> spin;
  std::vector<Eigen::Quaterniond> q;  ///< principal frame → world; single spheres: see WorldDef::sphereOrientation
  std::vector<Eigen::Matrix3d> rot;   ///< rotation matrix of q; not kept for isotropic bodies
  std::vector<std::uint32_t> type;    ///< clump type: mass and inertia in World::Impl::typeConstants
  std::vector<std::uint32_t> firstSphere, sphereCount;
  std::size_t size() const { return x.size(); }
};

/// Sphere state (structure of arrays); the spheres of one body are contiguous.
struct Spheres {
  std::vector<Eigen::Vector3d> x;       ///< world centre
  std::vector<Eigen::Vector3d> offset;  ///< centre relative to body COM, principal frame
  std::vector<double> r, invR;          ///< radius and its reciprocal
  std::vector<std::uint32_t> body;
  std::vector<MaterialId> material;
  std::vector<Eigen::Vector3d> xRef;  ///< position at the last list build
  std::size_t size() const { return x.size(); }
};

/// Half Verlet list (i < j, rows sorted by j) with per-pair history, and its transpose: the
/// column slots of the pairs in which a sphere is j, where each contact leaves j's share.
struct PairList {
  std::vector<std::uint32_t> rowStart;  ///< per sphere i, into j / history (size spheres + 1)
  std::vector<std::uint32_t> j;
  std::vector<contact::History> history;
  std::vector<Eigen::Vector3d> rollingSpring;  ///< type C rolling spring torque per pair; empty for other models
  /// Reduced radius and mass of a pair, side by side: a touching pair reads both, from one line.
  struct Reduced {
    double rStar, mStar;
  };
  std::vector<Reduced> reduced;
  std::vector<std::uint8_t> touching;  ///< the pair is in contact now
  /// What a contact does to j: the force on sphere j and the torque on its body.
  struct ColumnResult {
    Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
  };
  std::vector<std::uint32_t> colStart;  ///< per sphere j, into the column slots (size spheres + 1)
  std::vector<std::uint32_t> pairCol;   ///< pair → its column slot
  /// Column order; zero where the slot's pair is not touching, so that a body adds its column
  /// slots without a test per slot (a branch that a quarter of the slots take at random).
  std::vector<ColumnResult> colResult;
  /// Per body of one sphere: the running sum, in pair order, of what this step's contacts so far
  /// did to it, unless it takes its column terms from the slots (viaSlots); zero between steps.
  /// A row adds its share at once instead of leaving it in a slot for the body to read back: on
  /// one thread the slots of single spheres are never touched, which saves their 48 bytes a pair,
  /// written and read again, and the slot's index (docs/PERFORMANCE.md, "The 1-thread sphere step").
  std::vector<ColumnResult> columnSum;
  /// Per body: its column terms go through the slots. A clump's always do: its terms come in pair
  /// order, interleaved over its spheres, and are summed in column order. A single sphere's do
  /// when, in the current partition, a row of a lower block or of a feeder (computed out of
  /// turn) writes one of them; the others are written by their own thread in pair order. Both
  /// ways give the same sum, to the bit.
  std::vector<std::uint8_t> viaSlots;
  /// Per body: the lowest and the highest sphere whose row holds a pair with one of its spheres
  /// as j (the sphere count and 0 if none). A body whose column rows all lie in its thread's
  /// block finishes at its turn; one with rows in a lower block, once that block's feeders are
  /// done (forces.cpp).
  std::vector<std::uint32_t> firstColumnRow, lastColumnRow;
  std::size_t size() const { return j.size(); }
};

/// One thread's object in a cache line of its own. Per-thread vectors side by side in one array
/// share a line between their ends, and each append by one thread would send it to the other
/// core: two such lists in the list build and the contact pass cost the 2-thread clump lift about
/// 7 % (docs/PERFORMANCE.md).
template <class T>
struct alignas(64) OwnCacheLine {
  T value;
};

/// Moves each thread's share of a parallel stage half-way towards the share that would have evened
/// out the stage's measured seconds (a thread's rate is its share over its seconds): halving the
/// step damps the host's noise from one measurement to the next, and a thread that stays slower is
/// followed within a few. False, with the shares untouched, unless every thread has a time.
inline bool followRates(std::vector<double>& share, const std::vector<double>& seconds) {
  if (seconds.size() != share.size() || !std::all_of(seconds.begin(), seconds.end(), [](double t) { return t > 0; }))
    return false;
  std::vector<double> rate(share.size());
  double sum = 0;
  for (std::size_t k = 0; k < share.size(); ++k) sum += rate[k] = share[k] / seconds[k];
  for (std::size_t k = 0; k < share.size(); ++k) share[k] = 0.5 * (share[k] + rate[k] / sum);
  return true;
}

/// Tells the core that this is a spin-wait loop (x86 `pause`), which frees the pipeline for the
/// other hardware thread and avoids the memory-order flush when the loop ends.
inline void cpuRelax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

/// How a thread waits for another: spinning only (OMP_WAIT_POLICY=active), a short spin and then
/// yielding its core at each further try (the default), or asleep until woken
/// (OMP_WAIT_POLICY=passive). On the 2-core VM of docs/PERFORMANCE.md the default loses nothing
/// against spinning alone and keeps two 2-thread runs side by side from starving each other.
enum class WaitPolicy { active, yielding, passive };

/// Spins until ready() holds, with `pause`; unless `policy` is active, after a few tries (about
/// 1 µs) it yields the core at each further one, since the thread it waits for may need that core.
template <class Ready>
void spinUntil(Ready&& ready, WaitPolicy policy) {
  constexpr int spins = 64;
  for (int k = 0; !ready(); ++k) {
    if (policy == WaitPolicy::active || k < spins) {
      cpuRelax();
    } else {
      std::this_thread::yield();
    }
  }
}

/// The threads of a parallel region meet here between two steps: a counter and a generation, each
/// in its own cache line, for a wait of about one cache-line round trip between the cores instead
/// of the runtime's fork and join (several microseconds on the VM of docs/PERFORMANCE.md).
struct SpinBarrier {
  alignas(64) std::atomic<int> arrived{0};
  alignas(64) std::atomic<unsigned> generation{0};
  /// The last of the team to arrive runs `last` before it lets the others go: one meeting where a
  /// wait, a serial part and a second wait would take two.
  template <class Last>
  void waitAfter(int team, WaitPolicy policy, Last&& last) {
    const unsigned gen = generation.load(std::memory_order_acquire);
    if (arrived.fetch_add(1, std::memory_order_acq_rel) + 1 == team) {
      arrived.store(0, std::memory_order_relaxed);
      last();
      generation.store(gen + 1, std::memory_order_release);
      if (policy == WaitPolicy::passive) generation.notify_all();
      return;
    }
    if (policy == WaitPolicy::passive) {
      while (generation.load(std::memory_order_acquire) == gen) generation.wait(gen, std::memory_order_acquire);
      return;
    }
    spinUntil([&] { return generation.load(std::memory_order_acquire) != gen; }, policy);
  }
};

struct World::Impl {
  WorldDef def;
  contact::Model model;
  MaterialTable materials;
  std::vector<ClumpType> types;
  std::vector<BodyConstants> typeConstants;  ///< per clump type
  /// addScaledClumpTypes' last base, with its density and integral: a particle factory that adds
  /// its seeds one at a time, during a run, integrates its base once.
  struct ScaledBase {
    ClumpShape shape;
    double density = 0;
    MassProperties unit;
  };
  std::optional<ScaledBase> lastScaledBase;
  std::vector<Wall> walls;
  Bodies bodies;
  Spheres spheres;
  PairList pairs, oldPairs;
  std::vector<contact::History> wallHistory;       ///< spheres × walls, row-major by sphere
  std::vector<Eigen::Vector3d> wallRollingSpring;  ///< same layout, type C only (empty for other models)
  std::vector<std::uint8_t> wallTouching;          ///< same layout: the contact is active
  std::size_t wallStride = 0;                      ///< walls in the wallHistory layout
  /// Per sphere: 1 if a wall may touch it before the sphere leaves its skin or a wall moves half
  /// a skin from wallPointAtNear, else 0 and its wall tests are skipped (a Verlet list for the
  /// walls, as LIGGGHTS keeps for its meshes). Found from xRef; not part of a restart.
  std::vector<std::uint8_t> wallNear;
  std::vector<Eigen::Vector3d> wallPointAtNear;  ///< each wall's point when wallNear was found
  std::vector<std::uint32_t> cellStart, cellSphere, sphereCell, rowCount;  // neighbour search scratch
  /// Per thread: the rows of the list build (only ever grown, the rows in use counted apart).
  std::vector<OwnCacheLine<std::vector<std::uint32_t>>> rowScratch;
  /// Per thread, for the list build's transpose over its rows: per sphere its column count, then
  /// the cursor of its next slot; per body the lowest and highest of the rows that write one.
  struct ColumnScratch {
    std::vector<std::uint32_t> cursor, firstRow, lastRow;
  };
  std::vector<OwnCacheLine<ColumnScratch>> columnScratch;
  /// Per thread of the list build: its share of the spheres whose rows it builds, and the seconds
  /// its search took at the last build. The shares follow the threads' measured rates, as the
  /// contact blocks' do: one thread's search may take 1.2–1.35× as long as the other's for a whole
  /// run, with the same candidates, and with equal halves the other waited for it at the build's
  /// next barrier (docs/PERFORMANCE.md). The list does not depend on the shares.
  std::vector<double> searchShare, searchSeconds;
  // Public numbering (order added) against storage slots, changed by the spatial re-sort.
  std::vector<std::uint32_t> bodyId, bodySlot, sphereId, sphereSlot;  ///< slot → id, id → slot
  std::int64_t rebuildsSinceSort = 0;
  std::vector<std::uint32_t> blocks;  ///< body blocks of the threads: [blocks[k], blocks[k+1])
  /// Per block: its share of the estimated work at the next partition, and the seconds its thread
  /// spent on it since the last one (waits excluded). The cost estimate misses what the other
  /// core's cache adds to a block's boundary bodies; the measured rates correct the shares.
  std::vector<double> blockShare, blockSeconds;
  /// Per block: the bodies finished after the block's others (appended to in every step).
  std::vector<OwnCacheLine<std::vector<std::uint32_t>>> deferredBodies;
  /// Per block: the bodies whose rows write columns of a higher block (forces.cpp), and per body
  /// whether it is one.
  std::vector<std::vector<std::uint32_t>> feeders;
  std::vector<std::uint8_t> feeder;
  /// Per body, for the partition: its estimated work in one step [ns], and 1 + the highest
  /// partner j of its spheres' rows (0: no rows), which tells whether it feeds a higher block.
  std::vector<double> bodyWork;
  std::vector<std::uint32_t> bodyLastPartner;
  double dt = 0, invDt = 0, time = 0;
  std::int64_t steps = 0;
  bool forcesValid = false;  ///< forces of the current state computed (false only before the first step)
  bool listValid = false;
  double skin = 0, maxRadius = 0;
  double worstPairOverlap = 0, worstWallOverlap = 0;  ///< max overlap / radius in the last force pass
  Profile profile;

  /// The contact model keeps a rolling spring per contact (type C): PairList::rollingSpring and
  /// wallRollingSpring are then sized with the pairs and wall slots, else empty.
  bool rollingSprings() const { return model.rolling == contact::Rolling::typeC; }
  const BodyConstants& constantsOf(std::size_t b) const { return typeConstants[bodies.type[b]]; }
  int threads() const;
  /// Loops run on several threads: more than one requested and enough spheres to pay for it.
  bool parallel() const { return threads() > 1 && spheres.size() >= def.parallelThreshold; }
  /// The checks before clump types are added: a known material, and the Rayleigh time step not yet
  /// fixed. `caller` begins the message.
  void requireTypesAddable(MaterialId material, const char* caller) const;
  /// Stores one clump type with its mass properties (found by the caller); returns its id.
  ClumpTypeId storeClumpType(const ClumpShape& shape, MaterialId material, const MassProperties& mass);
  void freezeTimeStep();
  void ensureReady();    // time step, list and initial forces
  bool driftAndPlace();  // first half kick, drift, rotation, sphere positions; true: list is stale
  /// What the drift of one step needs: Δt, the squared skin test distance, and whether single
  /// spheres renormalise their quaternion in this step.
  struct DriftStep {
    double h, limit;
    bool renormalise;
  };
  DriftStep driftStep(std::int64_t stepIndex) const;  // body_drift.h
  /// One body's drift for the step `d` (body_drift.h); true: one of its spheres left its skin.
  /// `k` is constantsOf(b), looked up once by the caller for the kick and the drift; force and
  /// torque are the body's current ones (bodies.f and bodies.t, or still in registers).
  [[gnu::always_inline]] inline bool driftBody(std::size_t b, const DriftStep& d, const BodyConstants& k,
                                               const Eigen::Vector3d& force, const Eigen::Vector3d& torque);
  /// driftBody's branch for a single sphere, from its v and L after the half kick: everything else
  /// it moves is stored once (body_drift.h).
  [[gnu::always_inline]] inline bool driftSphere(std::size_t b, const DriftStep& d, double invI,
                                                 const Eigen::Vector3d& v, const Eigen::Vector3d& L);
  /// For a single sphere (k.isotropic) within World::advance: the step's second half kick, the
  /// unstable test, and driftBody into the step `d`, in one (body_drift.h). True: the sphere left
  /// its skin; `unstableBody`: unstable(b) after the kick.
  [[gnu::always_inline]] inline bool kickAndDriftSphere(std::size_t b, const DriftStep& d, const BodyConstants& k,
                                                        const Eigen::Vector3d& force, const Eigen::Vector3d& torque,
                                                        bool& unstableBody);
  void moveWalls() {
    for (Wall& w : walls) w.point += dt * w.velocity;
    if (wallsMovedOn()) findWallNear();
  }
  void findWallNear();                  // neighbour_list.cpp
  void noteWallPoints();                // wallPointAtNear: where each wall is now
  bool nearAWall(std::size_t s) const;  // sphere s's entry of wallNear
  bool wallsMovedOn() const;            // a wall is more than half the skin from wallPointAtNear, or new
  void buildList();                     // cell grid and Verlet list, history carried over
  /// The list build's grid over the spheres' bounding box: its low corner, the cell edge and the
  /// cells along each axis, cell (x, y, z) numbered (z · dims[1] + y) · dims[0] + x.
  struct CellGrid {
    Eigen::Vector3d lo;
    double cell = 0, invCell = 0;
    std::array<long, 3> dims{1, 1, 1};
    long cells() const { return dims[0] * dims[1] * dims[2]; }
    long coord(const Eigen::Vector3d& x, int a) const {
      return std::min(dims[a] - 1, static_cast<long>((x[a] - lo[a]) * invCell));
    }
    long cellOf(const Eigen::Vector3d& x) const {
      return (coord(x, 2) * dims[1] + coord(x, 1)) * dims[0] + coord(x, 0);
    }
  };
  CellGrid listGrid() const;
  /// sphereCell, and cellStart and cellSphere: the spheres by cell (a counting sort).
  void binSpheres(const CellGrid& grid);
  /// Writes the partners j > i of sphere i (other bodies, within the cut-off) into `row` from
  /// `used` on, in cell order, and returns the new end.
  [[gnu::always_inline]] inline std::size_t appendPartners(const CellGrid& grid, std::size_t i,
                                                           std::vector<std::uint32_t>& row, std::size_t used) const;
  /// The rows of spheres [lo, hi), each sorted by j, into `buffer` from 0 on, their lengths into
  /// pairs.rowStart[i + 1]; returns the entries used.
  std::size_t searchRows(const CellGrid& grid, std::size_t lo, std::size_t hi, std::vector<std::uint32_t>& buffer);
  /// Once the rows' lengths are in: the row offsets, and the list's arrays and the per-sphere and
  /// per-body tables sized for it.
  void sizeList();
  /// Each pair of the rows [lo, hi): its reduced radius and mass, and the history of the same
  /// pair in oldPairs if it touched there, else none.
  void carryHistory(std::size_t lo, std::size_t hi);
  /// From the columns the `team` threads counted in columnScratch: colStart, each thread's first
  /// slot per sphere (in the cursors), and per body the first and last row writing a column.
  void placeColumns(std::size_t team);
  void findColumnRows();  // PairList::firstColumnRow and lastColumnRow from the rows
  /// Per body, the lowest and highest of the rows [lo, hi) that write one of its column slots,
  /// folded into `first` and `last` (which start at the sphere count and 0).
  void foldColumnRows(std::size_t lo, std::size_t hi, std::vector<std::uint32_t>& first,
                      std::vector<std::uint32_t>& last) const;
  /// Puts bodies and spheres in the order of their cells (cell_order.h) on a grid of half the
  /// list's cells (lo, cell, dims: the list's grid) and renumbers the old list in oldPairs; false
  /// if the order was already right.
  bool reorderBodies(const Eigen::Vector3d& lo, double cell, const std::array<long, 3>& dims);
  /// reorderBodies' new order: new slot → old slot.
  std::vector<std::uint32_t> bodiesInCellOrder(const Eigen::Vector3d& lo, double cell,
                                               const std::array<long, 3>& dims) const;
  /// reorderBodies' three moves, independent of each other: the bodies' and spheres' state and
  /// numbering; the wall history rows with their spheres; the old list (oldPairs), renumbered so
  /// that its history carries over.
  void moveBodiesAndSpheres(const std::vector<std::uint32_t>& bodyFrom, const std::vector<std::uint32_t>& bodyTo,
                            const std::vector<std::uint32_t>& sphereFrom);
  void moveWallRows(const std::vector<std::uint32_t>& sphereFrom);
  void renumberOldList(const std::vector<std::uint32_t>& sphereTo);
  std::size_t slotOfBody(std::size_t body) const;      // throws std::out_of_range
  std::size_t slotOfSphere(std::size_t sphere) const;  // throws std::out_of_range
  /// What a run of contact passes did: the steps taken, the lowest body that went non-finite or
  /// too fast in the last one's kick (−1 if none), and whether the list must be rebuilt before the
  /// next step.
  struct Steps {
    std::int64_t steps = 0;
    std::int64_t unstableBody = -1;
    bool stale = false;
  };
  /// Up to maxSteps steps, each one contact pass: forces summed per body, the second half kick,
  /// and, for every step but the last, the next step's drift of each body as soon as it is kicked
  /// and the walls moved on. All in one parallel region, the threads meeting between the steps;
  /// it ends early after a step that leaves the list stale or a body unstable. Without kick, one
  /// pass that computes the forces of the current state only.
  Steps contactSteps(std::int64_t maxSteps, bool kick = true);
  // Contacts of one sphere with the walls / with the partners of its list row: each adds what
  // acts on the sphere's body to force and torque, counts the contacts it computed into
  // `touching` and returns the largest overlap / radius it saw. Inlined into the contact pass.
  [[gnu::always_inline]] inline double wallContacts(std::size_t sphere, std::int64_t& touching, Eigen::Vector3d& force,
                                                    Eigen::Vector3d& torque);
  [[gnu::always_inline]] inline double pairContacts(std::size_t sphere, std::int64_t& touching, Eigen::Vector3d& force,
                                                    Eigen::Vector3d& torque);
  /// Adds body b's column terms (its spheres' share of lower spheres' row contacts), from the
  /// slots or from columnSum, which it resets. Inlined into the contact pass: as a call, the
  /// body's force and torque went through memory on their way to the kick (about 2 % of the
  /// sphere lift, docs/PERFORMANCE.md).
  [[gnu::always_inline]] inline void addColumns(std::size_t body, Eigen::Vector3d& force, Eigen::Vector3d& torque);
  /// The list build's blocks of rows for `team` threads, cut by searchShare; followSearchRates
  /// moves the shares towards the threads' rates after a build.
  std::vector<std::size_t> searchBlocks(std::size_t team);
  void followSearchRates(std::size_t team);
  /// Body blocks for `parts` threads (recomputed when the bodies or the thread count changed).
  const std::vector<std::uint32_t>& bodyBlocks(std::size_t parts);
  /// Body blocks of about equal estimated work, their feeders, and which bodies take their column
  /// terms from the slots. `workEstimated`: bodyWork and bodyLastPartner are already found for
  /// the current list (the list build finds them on its threads).
  void partitionBodies(std::size_t parts, bool workEstimated = false);
  /// bodyWork and bodyLastPartner of the bodies [begin, end); without `rows` (no valid list) only
  /// the bodies' and spheres' own work counts.
  void estimateBodyWork(std::size_t begin, std::size_t end, bool rows);
  /// First sphere of body b; the sphere count for b = bodies.size().
  std::size_t sphereBegin(std::size_t b) const { return b < bodies.size() ? bodies.firstSphere[b] : spheres.size(); }
  void guard(std::int64_t unstableBody) const;  // instability check; throws with the reason
  void resizeWallHistory();
  void halfKick(std::size_t b, double h, const BodyConstants& k, const Eigen::Vector3d& force,
                const Eigen::Vector3d& torque) {
    bodies.v[b] += (0.5 * h * k.invMass) * force;
    bodies.L[b] += (0.5 * h) * torque;
  }
  /// Body b moves faster than maxSpeed or its state is not finite: a finite, bounded v keeps x
  /// finite, and a NaN or overflowing ω fails the second test. The kick flags the body with it.
  bool unstable(std::size_t b) const { return unstable(bodies.v[b], bodies.w[b]); }
  bool unstable(const Eigen::Vector3d& v, const Eigen::Vector3d& w) const {
    return !(v.squaredNorm() <= def.maxSpeed * def.maxSpeed) || !(w.squaredNorm() < 1e300);
  }
  /// ω from L and the orientation (an isotropic body needs no rotation matrix).
  void updateSpin(std::size_t b, const BodyConstants& k) {
    const Eigen::Vector3d& invI = k.invInertia;
    if (k.isotropic) {
      bodies.w[b] = bodies.L[b] * invI[0];
      return;
    }
    const Eigen::Matrix3d& rot = bodies.rot[b];
    bodies.w[b] = rot * (rot.transpose() * bodies.L[b]).cwiseProduct(invI);
  }
  static Bodies::SpinRate spinRate(const Eigen::Vector3d& w) {
    const double rate = w.norm();
    return {rate, rate > 0 ? 1 / rate : 0};
  }
  void updateSpinRate(std::size_t b) { bodies.spin[b] = spinRate(bodies.w[b]); }
  Eigen::Vector3d sphereVelocity(std::size_t s) const {
    const std::uint32_t b = spheres.body[s];
    return bodies.v[b] + bodies.w[b].cross(spheres.x[s] - bodies.x[b]);
  }
};

}  // namespace repose::dem
