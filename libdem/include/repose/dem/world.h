#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "repose/dem/clump_shape.h"
#include "repose/dem/mass_properties.h"
#include "repose/dem/types.h"

namespace repose::dem {

/// A restart file written by a build whose restart format differs from this one's: nothing is
/// wrong with the file, but this build cannot resume from it.
struct RestartFormatError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The run went unstable (a non-finite state, a body faster than WorldDef::maxSpeed, an overlap
/// beyond WorldDef::maxOverlapFraction): the time step is too large for the materials. what()
/// names the WorldDef fields that set the step; the fields let a caller name its own settings.
struct UnstableRunError : std::runtime_error {
  UnstableRunError(const std::string& message, std::string why, std::int64_t atStep, double atTime, double stepSize)
      : std::runtime_error(message), cause(std::move(why)), step(atStep), time(atTime), timeStep(stepSize) {}
  /// What went wrong, e.g. "spheres 3 and 9 overlap by 31 % of the smaller radius (limit 25 %)".
  std::string cause;
  std::int64_t step = 0;  ///< the step that went unstable
  double time = 0;        ///< [s]
  double timeStep = 0;    ///< the step size [s]
};

/// A multi-sphere DEM world: materials, clump templates, clump instances (bodies), walls.
/// Build it with the add* calls, then step(). Bodies are numbered in the order they were added,
/// spheres body by body (the spheres of one body are contiguous). Not copyable (large state);
/// movable. See docs/DEM.md for the physics and the numerics.
class World {
 public:
  explicit World(const WorldDef& def = {});
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // --- building ---------------------------------------------------------------------------
  /// Adds a material; pair properties default to PairDef{} until setPairProperties.
  MaterialId addMaterial(const MaterialDef& material);
  /// Sets the interaction of materials a and b (symmetric; a == b allowed).
  void setPairProperties(MaterialId a, MaterialId b, const PairDef& pair);
  /// Stores a clump template once; its mass properties come from the union of its spheres.
  /// With the Rayleigh time step (WorldDef::timeStep 0) all types must be added before stepping.
  ClumpTypeId addClumpType(const ClumpShape& shape, MaterialId material);
  /// Stores several templates, as addClumpType would one after the other: the ids in order, and
  /// mass properties the same to the bit. The properties are integrated on the world's threads,
  /// one template per thread at a time. If a template is invalid, no type is added and the error
  /// names the first one.
  std::vector<ClumpTypeId> addClumpTypes(const std::vector<ClumpShape>& shapes, MaterialId material);
  /// Stores one template per factor, each `base` enlarged by it (scaledClumpShape), in order.
  /// The base's mass properties are integrated once and scaled (scaledMassProperties): a seed
  /// population of one shape in many sizes costs one integral, not one per seed, also when its
  /// seeds come one call at a time (the last base's integral is kept). Each factor must be finite
  /// and > 0; if one is not, or the base is invalid, no type is added.
  std::vector<ClumpTypeId> addScaledClumpTypes(const ClumpShape& base, const std::vector<double>& factors,
                                               MaterialId material);
  /// Adds one instance (also during a run, e.g. a particle factory); returns its body index.
  std::size_t addClump(ClumpTypeId type, const ClumpInit& init);
  std::size_t addClump(ClumpTypeId type, const Pose& pose) { return addClump(type, ClumpInit{pose}); }
  /// Adds many instances at rest; returns the index of the first.
  std::size_t addClumps(ClumpTypeId type, const std::vector<Pose>& poses);
  WallId addPlane(const PlaneDef& plane);
  /// A box is six walls (faces -x, +x, -y, +y, -z, +z); returns the id of the first.
  WallId addBox(const BoxDef& box);
  WallId addCylinder(const CylinderDef& cylinder);
  /// Throws std::invalid_argument for an unknown material, a hole radius that is not > 0 or a
  /// zero normal.
  WallId addOrificePlate(const OrificePlateDef& plate);
  /// Changes a wall's prescribed velocity [m/s] (e.g. to lift the cylinder); for a box face
  /// it moves that face only.
  void setWallVelocity(WallId wall, const Eigen::Vector3d& velocity);
  /// Sets a body's centre-of-mass velocity [m/s] and angular velocity (world frame) [rad/s].
  void setBodyVelocity(std::size_t body, const Eigen::Vector3d& velocity, const Eigen::Vector3d& angularVelocity);

  // --- running ----------------------------------------------------------------------------
  /// One time step (velocity Verlet + symmetric free-rotor splitting, docs/DEM.md). Throws
  /// UnstableRunError when the run goes unstable (NaN, excessive overlap or speed).
  void step();
  /// `steps` time steps, bit for bit the same as as many calls of step() but faster: between
  /// the calls of one advance a body goes on into the next step's drift as soon as its forces
  /// are complete, in the same pass. The state is the synchronised one again when it returns;
  /// if it throws, the unstable step's bodies may be drifted into the next one.
  void advance(std::int64_t steps);
  /// Steps until `stop(world)` returns true (checked every `checkEvery` steps) or `maxTime` [s]
  /// of simulated time has passed in this call.
  RunResult runUntil(const std::function<bool(const World&)>& stop, double maxTime, int checkEvery = 100);
  /// Steps until the kinetic energy per body is below `energyPerBody` [J] or `maxTime` [s] passed.
  RunResult runUntilAtRest(double energyPerBody, double maxTime, int checkEvery = 100);
  /// Sets the number of OpenMP threads (0: the OpenMP default). Results do not depend on it.
  void setThreads(int threads);

  // --- state ------------------------------------------------------------------------------
  double time() const;             ///< Simulated time [s].
  std::int64_t stepCount() const;  ///< Steps taken since construction.
  double timeStep() const;         ///< The time step [s] (fixed on first use).
  std::size_t bodyCount() const;
  std::size_t sphereCount() const;
  std::size_t materialCount() const;
  std::size_t clumpTypeCount() const;
  std::size_t wallCount() const;
  const WorldDef& definition() const;
  const MassProperties& clumpTypeMassProperties(ClumpTypeId type) const;

  ClumpTypeId bodyType(std::size_t body) const;
  Eigen::Vector3d bodyCentreOfMass(std::size_t body) const;     ///< [m]
  Pose bodyPose(std::size_t body) const;                        ///< Template frame in the world.
  Eigen::Vector3d bodyVelocity(std::size_t body) const;         ///< [m/s]
  Eigen::Vector3d bodyAngularVelocity(std::size_t body) const;  ///< World frame [rad/s].
  Eigen::Vector3d bodyAngularMomentum(std::size_t body) const;  ///< About its centre of mass [kg m²/s].
  Eigen::Vector3d bodyForce(std::size_t body) const;            ///< Last total force incl. gravity [N].
  double bodyMass(std::size_t body) const;                      ///< [kg]

  Eigen::Vector3d spherePosition(std::size_t sphere) const;  ///< Centre [m].
  double sphereRadius(std::size_t sphere) const;             ///< [m]
  std::size_t sphereBody(std::size_t sphere) const;          ///< Owning body (clump id).
  Eigen::Vector3d sphereVelocity(std::size_t sphere) const;  ///< Velocity of the centre [m/s].

  /// Current wall geometry (position updated by its velocity).
  enum class WallKind { plane, cylinder, orificePlate };
  WallKind wallKind(WallId wall) const;
  PlaneDef wallPlane(WallId wall) const;                ///< Throws unless the wall is a plane (box faces are planes).
  CylinderDef wallCylinder(WallId wall) const;          ///< Throws unless the wall is a cylinder.
  OrificePlateDef wallOrificePlate(WallId wall) const;  ///< Throws unless the wall is an orifice plate.

  double kineticEnergy() const;             ///< Translational + rotational [J].
  Eigen::Vector3d linearMomentum() const;   ///< [kg m/s]
  Eigen::Vector3d angularMomentum() const;  ///< About the world origin [kg m²/s].
  /// Sphere pairs (i < j) in contact now (overlap > 0), sorted.
  std::vector<std::pair<std::size_t, std::size_t>> contactPairs() const;
  std::size_t contactCount() const;  ///< Sphere–sphere contacts in the last step.
  /// 64-bit FNV-1a hash of the dynamic state (positions, velocities, orientations, angular
  /// momenta, contact history) for reproducibility checks.
  std::uint64_t stateHash() const;
  const Profile& profile() const;
  void resetProfile();

  // --- restart ----------------------------------------------------------------------------
  /// Writes a binary restart file (atomically) from which loadRestart resumes bit-exactly.
  void saveRestart(const std::string& path) const;
  /// Reads a restart file; throws std::runtime_error naming the file on any mismatch, and
  /// RestartFormatError when another format version wrote it.
  static World loadRestart(const std::string& path);

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace repose::dem
