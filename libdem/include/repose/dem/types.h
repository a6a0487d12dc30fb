#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

// Definition structs of the DEM world: plain aggregates with defaults, SI units throughout.
namespace repose::dem {

using MaterialId = std::uint32_t;
using ClumpTypeId = std::uint32_t;
using WallId = std::uint32_t;

/// An elastic solid. E = 2G(1 + ν) is derived, the paper gives G.
struct MaterialDef {
  double shearModulus = 8.4e6;  ///< Shear modulus G [Pa], > 0.
  double poisson = 0.35;        ///< Poisson ratio ν, in (-1, 0.5).
  double density = 461.5;       ///< Density ρ [kg/m³], > 0.
};

/// Interaction properties of one pair of materials (symmetric).
struct PairDef {
  double restitution = 0.5;      ///< Coefficient of restitution e, in (0, 1].
  double staticFriction = 0.5;   ///< Coulomb (static) friction coefficient μs, ≥ 0.
  double rollingFriction = 0.0;  ///< Rolling friction coefficient μr, ≥ 0 (dimensionless, EDEM convention).
};

/// Contact sub-models, chosen by the names users type (see DEM.md). An unknown name throws
/// std::invalid_argument listing the valid ones.
struct ContactModelDef {
  std::string normal = "hertz";         ///< "hertz"
  std::string damping = "restitution";  ///< "restitution" (DESIGN.md) or "none"
  /// "mindlin" (no-slip, with history, Coulomb limit; the spring turned with the contact frame at
  /// its length), "mindlin_projected" (the same, the spring's normal part dropped as in LIGGGHTS)
  /// or "none".
  std::string tangential = "mindlin";
  std::string rolling = "type_a";    ///< "none", "type_a" (EDEM constant torque), "type_c" (Ai et al. 2011)
  double rollingDampingRatio = 0.3;  ///< Type C only: rolling viscous damping ratio η_r, in [0, 1].
};

/// The world: gravity, time step, contact model, numerical safeguards.
struct WorldDef {
  Eigen::Vector3d gravity{0, 0, -9.81};  ///< Gravitational acceleration [m/s²].
  double timeStep = 0;            ///< Time step [s]; 0: rayleighFraction × Rayleigh step of the smallest sphere.
  double rayleighFraction = 0.2;  ///< Fraction of the Rayleigh step used when timeStep is 0, in (0, 1].
  ContactModelDef contact;        ///< Contact sub-models.
  double skinFraction = 0.25;     ///< Verlet skin as a fraction of the largest sphere radius, > 0.
  int threads = 0;                ///< OpenMP threads; 0: the OpenMP default.
  std::size_t parallelThreshold = 1024;  ///< Worlds with fewer spheres run on one thread (same results).
  int reorderEvery = 8;  ///< Spatial re-sort of the bodies in memory every N list rebuilds (0: never), > = 0.
  double maxOverlapFraction = 0.25;  ///< Guard: overlap / smaller radius beyond this stops the run.
  double maxSpeed = 100;             ///< Guard: a body faster than this [m/s] stops the run.
  /// Integrate the orientation of single-sphere bodies. No force or position depends on it, so it
  /// is off by default, as in LIGGGHTS' atom_style sphere: a single sphere then keeps the
  /// orientation it was created with (bodyPose), while its spin ω is integrated as always.
  bool sphereOrientation = false;
};

/// Position and orientation of a clump's own (template) frame in the world.
struct Pose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               ///< Template origin in the world [m].
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< Template frame → world rotation.
};

/// Initial state of one clump instance.
struct ClumpInit {
  Pose pose;                                                  ///< Where the template frame is.
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();         ///< Centre-of-mass velocity [m/s].
  Eigen::Vector3d angularVelocity = Eigen::Vector3d::Zero();  ///< Angular velocity, world frame [rad/s].
};

/// An infinite plane; particles live on the side the normal points to.
struct PlaneDef {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();     ///< A point on the plane [m].
  Eigen::Vector3d normal{0, 0, 1};                     ///< Normal towards the particles (normalised on add).
  MaterialId material = 0;                             ///< Wall material.
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< Prescribed translation velocity [m/s].
};

/// An axis-aligned box holding the particles: its six inner faces act as walls.
struct BoxDef {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();  ///< Lower corner [m].
  Eigen::Vector3d max{1, 1, 1};                   ///< Upper corner [m], > min in every axis.
  MaterialId material = 0;                        ///< Wall material.
};

/// A finite open cylinder with its axis along z; particles touch its inner face.
struct CylinderDef {
  Eigen::Vector3d base = Eigen::Vector3d::Zero();      ///< Centre of the bottom rim [m].
  double radius = 0.035;                               ///< Inner radius [m], > 0.
  double height = 0.21;                                ///< Height [m], > 0 (the face spans base.z … base.z + height).
  MaterialId material = 0;                             ///< Wall material.
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< Prescribed translation velocity [m/s]; changeable.
};

/// A thin flat plate with a circular hole (an orifice) in it, unbounded outside the hole: the
/// floor of a discharge container. Particles touch it from either side, and the hole's rim
/// where they pass through.
struct OrificePlateDef {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();    ///< Centre of the hole, on the plate [m].
  Eigen::Vector3d normal{0, 0, 1};                     ///< Plate normal (normalised on add).
  double holeRadius = 0.05;                            ///< [m], > 0.
  MaterialId material = 0;                             ///< Wall material.
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< Prescribed translation velocity [m/s].
};

/// Why a run stopped.
enum class StopReason { criterion, timeLimit };

/// Outcome of World::runUntil.
struct RunResult {
  StopReason reason = StopReason::timeLimit;  ///< Which condition ended the run.
  std::int64_t steps = 0;                     ///< Steps taken by this call.
  double simulatedTime = 0;                   ///< Simulated time of this call [s].
};

/// Wall-clock time spent per stage of World::step, accumulated [s].
struct Profile {
  /// First half kick, drift, rotation, sphere placement, skin test: the drift pass, which runs
  /// for the first step of each World::advance only (the others drift in the contact pass).
  double integrate = 0;
  double neighbours = 0;  ///< Cell grid, counting sort, Verlet list rebuild, history carry-over.
  /// Sphere–sphere and sphere–wall contact forces, with the sum per body and its second half
  /// kick, and within World::advance its drift into the next step: the first thread's block.
  double contacts = 0;
  /// After the first thread's block: waiting for the other threads' blocks (the end of the
  /// parallel pass), and the guard.
  double gather = 0;
  std::int64_t steps = 0;         ///< Steps profiled.
  std::int64_t listRebuilds = 0;  ///< Verlet list rebuilds.
  std::int64_t pairsListed = 0;   ///< Verlet-list pairs tested, summed over the steps.
  std::int64_t pairContacts = 0;  ///< Sphere–sphere contacts computed, summed over the steps.
  std::int64_t wallContacts = 0;  ///< Sphere–wall contacts computed, summed over the steps.
  double total() const { return integrate + neighbours + contacts + gather; }
};

}  // namespace repose::dem
