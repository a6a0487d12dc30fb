#include "repose/dem/world.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <string>

#include <omp.h>

#include "repose/dem/timestep.h"
#include "world_impl.h"

namespace repose::dem {

namespace {

void requireFinite(const Eigen::Vector3d& v, const char* what) {
  if (!v.allFinite()) throw std::invalid_argument(std::string(what) + " must be finite");
}

}  // namespace

World::World(const WorldDef& def) : impl_(std::make_unique<Impl>()) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("WorldDef: " + what); };
  if (!(def.timeStep >= 0)) fail("timeStep must be >= 0 s (0: Rayleigh fraction), got " + std::to_string(def.timeStep));
  if (!(def.rayleighFraction > 0 && def.rayleighFraction <= 1))
    fail("rayleighFraction must be in (0, 1], got " + std::to_string(def.rayleighFraction));
  if (!(def.skinFraction > 0)) fail("skinFraction must be > 0, got " + std::to_string(def.skinFraction));
  if (!(def.maxOverlapFraction > 0)) fail("maxOverlapFraction must be > 0");
  if (!(def.maxSpeed > 0)) fail("maxSpeed must be > 0 m/s");
  if (def.threads < 0) fail("threads must be >= 0");
  if (def.reorderEvery < 0) fail("reorderEvery must be >= 0, got " + std::to_string(def.reorderEvery));
  requireFinite(def.gravity, "WorldDef: gravity");
  impl_->def = def;
  impl_->model = contact::parseModel(def.contact);
}

World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

MaterialId World::addMaterial(const MaterialDef& material) {
  if (impl_->dt > 0 && impl_->def.timeStep == 0 && !impl_->types.empty())
    throw std::logic_error("addMaterial: the time step is already fixed; add materials before stepping");
  return impl_->materials.add(material);
}

void World::setPairProperties(MaterialId a, MaterialId b, const PairDef& pair) {
  impl_->materials.setPair(a, b, pair);
}

namespace {

// A single sphere's exact values; a clump's are integrated (computeMassProperties).
MassProperties exactOrIntegrated(const ClumpShape& shape, double density) {
  if (shape.radii.size() != 1 || shape.centres.size() != 1) return computeMassProperties(shape, density);
  const double r = shape.radii[0];
  if (!(r > 0)) throw std::invalid_argument("sphere 0 has radius " + std::to_string(r) + ", must be > 0");
  MassProperties m;
  m.volume = 4.0 / 3.0 * M_PI * r * r * r;
  m.mass = density * m.volume;
  m.centreOfMass = shape.centres[0];
  m.principalMoments.setConstant(0.4 * m.mass * r * r);
  m.inertia = m.principalMoments.asDiagonal();
  return m;
}

// exactOrIntegrated, with `context` (the call, and which shape of it) before a bad shape's message.
MassProperties massPropertiesOf(const ClumpShape& shape, double density, const std::string& context) {
  try {
    return exactOrIntegrated(shape, density);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(context + ": " + e.what());
  }
}

}  // namespace

void World::Impl::requireTypesAddable(MaterialId material, const char* caller) const {
  if (material >= materials.size())
    throw std::invalid_argument(std::string(caller) + ": unknown material id " + std::to_string(material));
  if (dt > 0 && def.timeStep == 0)
    throw std::logic_error(std::string(caller) +
                           ": the Rayleigh time step was fixed by the first step; add clump types before stepping or "
                           "set WorldDef::timeStep");
}

ClumpTypeId World::Impl::storeClumpType(const ClumpShape& shape, MaterialId material, const MassProperties& mass) {
  ClumpType t;
  t.shape = shape;
  t.material = material;
  t.mass = mass;
  const bool isotropic = shape.radii.size() == 1 && shape.centres.size() == 1;
  t.principal = Eigen::Quaterniond(t.mass.principalAxes).normalized();
  const Eigen::Matrix3d toPrincipal = t.mass.principalAxes.transpose();
  for (const Eigen::Vector3d& c : shape.centres) t.offsets.push_back(toPrincipal * (c - t.mass.centreOfMass));
  BodyConstants k;
  k.mass = t.mass.mass;
  k.invMass = 1 / t.mass.mass;
  k.invInertia = t.mass.principalMoments.cwiseInverse();
  k.minInertia = t.mass.principalMoments.minCoeff();
  k.isotropic = isotropic;
  typeConstants.push_back(k);
  types.push_back(std::move(t));
  return static_cast<ClumpTypeId>(types.size() - 1);
}

ClumpTypeId World::addClumpType(const ClumpShape& shape, MaterialId material) {
  Impl& w = *impl_;
  w.requireTypesAddable(material, "addClumpType");
  return w.storeClumpType(shape, material,
                          massPropertiesOf(shape, w.materials.material(material).density, "addClumpType"));
}

std::vector<ClumpTypeId> World::addClumpTypes(const std::vector<ClumpShape>& shapes, MaterialId material) {
  Impl& w = *impl_;
  w.requireTypesAddable(material, "addClumpTypes");
  const double density = w.materials.material(material).density;
  const auto count = static_cast<std::ptrdiff_t>(shapes.size());
  std::vector<MassProperties> mass(shapes.size());
  // An exception must not leave the parallel region: each template keeps its own, and the first
  // is rethrown after it.
  std::vector<std::exception_ptr> failed(shapes.size());
#pragma omp parallel for schedule(dynamic) num_threads(w.threads()) if (count > 1)
  for (std::ptrdiff_t i = 0; i < count; ++i) {
    try {
      mass[static_cast<std::size_t>(i)] = massPropertiesOf(shapes[static_cast<std::size_t>(i)], density,
                                                           "addClumpTypes: template " + std::to_string(i));
    } catch (...) {
      failed[static_cast<std::size_t>(i)] = std::current_exception();
    }
  }
  for (const std::exception_ptr& f : failed)
    if (f) std::rethrow_exception(f);
  std::vector<ClumpTypeId> ids;
  ids.reserve(shapes.size());
  for (std::size_t i = 0; i < shapes.size(); ++i) ids.push_back(w.storeClumpType(shapes[i], material, mass[i]));
  return ids;
}

std::vector<ClumpTypeId> World::addScaledClumpTypes(const ClumpShape& base, const std::vector<double>& factors,
                                                    MaterialId material) {
  Impl& w = *impl_;
  w.requireTypesAddable(material, "addScaledClumpTypes");
  for (std::size_t i = 0; i < factors.size(); ++i)
    if (!(factors[i] > 0) || !std::isfinite(factors[i]))
      throw std::invalid_argument("addScaledClumpTypes: factor " + std::to_string(i) + " is " +
                                  std::to_string(factors[i]) + ", must be finite and > 0");
  std::vector<ClumpTypeId> ids;
  if (factors.empty()) return ids;
  const double density = w.materials.material(material).density;
  const std::optional<Impl::ScaledBase>& last = w.lastScaledBase;
  if (!last || last->density != density || last->shape.radii != base.radii || last->shape.centres != base.centres)
    w.lastScaledBase = Impl::ScaledBase{base, density, massPropertiesOf(base, density, "addScaledClumpTypes: base")};
  const MassProperties& unit = w.lastScaledBase->unit;
  ids.reserve(factors.size());
  for (const double k : factors)
    ids.push_back(w.storeClumpType(scaledClumpShape(base, k), material, scaledMassProperties(unit, k)));
  return ids;
}

std::size_t World::addClump(ClumpTypeId type, const ClumpInit& init) {
  Impl& w = *impl_;
  if (type >= w.types.size()) throw std::invalid_argument("addClump: unknown clump type " + std::to_string(type));
  requireFinite(init.pose.position, "addClump: position");
  requireFinite(init.velocity, "addClump: velocity");
  requireFinite(init.angularVelocity, "addClump: angular velocity");
  const ClumpType& t = w.types[type];
  Bodies& b = w.bodies;
  const Eigen::Quaterniond qt = init.pose.orientation.normalized();
  const Eigen::Quaterniond q = (qt * t.principal).normalized();
  const Eigen::Matrix3d rot = q.toRotationMatrix();
  b.x.push_back(init.pose.position + qt * t.mass.centreOfMass);
  b.v.push_back(init.velocity);
  b.q.push_back(q);
  b.rot.push_back(rot);
  const Eigen::Vector3d moments = t.mass.principalMoments;
  b.L.push_back(rot * moments.cwiseProduct(rot.transpose() * init.angularVelocity));
  b.w.push_back(init.angularVelocity);
  b.spin.emplace_back();                       // set from ω before any contact pass
  b.f.push_back(t.mass.mass * w.def.gravity);  // until its first contact forces: gravity only
  b.t.push_back(Eigen::Vector3d::Zero());
  b.type.push_back(type);
  b.firstSphere.push_back(static_cast<std::uint32_t>(w.spheres.size()));
  b.sphereCount.push_back(static_cast<std::uint32_t>(t.offsets.size()));
  w.bodyId.push_back(static_cast<std::uint32_t>(b.size() - 1));  // appended: id and slot agree
  w.bodySlot.push_back(static_cast<std::uint32_t>(b.size() - 1));
  Spheres& s = w.spheres;
  for (std::size_t k = 0; k < t.offsets.size(); ++k) {
    s.offset.push_back(t.offsets[k]);
    s.x.push_back(b.x.back() + rot * t.offsets[k]);
    s.r.push_back(t.shape.radii[k]);
    s.invR.push_back(1 / t.shape.radii[k]);
    s.body.push_back(static_cast<std::uint32_t>(b.size() - 1));
    s.material.push_back(t.material);
    s.xRef.push_back(s.x.back());
    w.sphereId.push_back(static_cast<std::uint32_t>(s.size() - 1));
    w.sphereSlot.push_back(static_cast<std::uint32_t>(s.size() - 1));
    w.maxRadius = std::max(w.maxRadius, t.shape.radii[k]);
  }
  w.resizeWallHistory();
  w.listValid = false;
  return b.size() - 1;
}

std::size_t World::addClumps(ClumpTypeId type, const std::vector<Pose>& poses) {
  const std::size_t first = bodyCount();
  for (const Pose& p : poses) addClump(type, ClumpInit{p});
  return first;
}

WallId World::addPlane(const PlaneDef& plane) {
  Impl& w = *impl_;
  if (plane.material >= w.materials.size())
    throw std::invalid_argument("addPlane: unknown material id " + std::to_string(plane.material));
  if (!(plane.normal.norm() > 0)) throw std::invalid_argument("addPlane: the normal must be non-zero");
  requireFinite(plane.point, "addPlane: point");
  Wall wall;
  wall.point = plane.point;
  wall.normal = plane.normal.normalized();
  wall.material = plane.material;
  wall.velocity = plane.velocity;
  w.walls.push_back(wall);
  w.resizeWallHistory();
  return static_cast<WallId>(w.walls.size() - 1);
}

WallId World::addBox(const BoxDef& box) {
  if (!((box.max - box.min).minCoeff() > 0)) throw std::invalid_argument("addBox: max must exceed min in every axis");
  const WallId first = static_cast<WallId>(wallCount());
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    n[axis] = 1;
    addPlane({box.min, n, box.material, Eigen::Vector3d::Zero()});
    addPlane({box.max, -n, box.material, Eigen::Vector3d::Zero()});
  }
  return first;
}

WallId World::addCylinder(const CylinderDef& c) {
  Impl& w = *impl_;
  if (c.material >= w.materials.size())
    throw std::invalid_argument("addCylinder: unknown material id " + std::to_string(c.material));
  if (!(c.radius > 0))
    throw std::invalid_argument("addCylinder: radius must be > 0 m, got " + std::to_string(c.radius));
  if (!(c.height > 0))
    throw std::invalid_argument("addCylinder: height must be > 0 m, got " + std::to_string(c.height));
  Wall wall;
  wall.kind = WallKind::cylinder;
  wall.point = c.base;
  wall.radius = c.radius;
  wall.height = c.height;
  wall.material = c.material;
  wall.velocity = c.velocity;
  w.walls.push_back(wall);
  w.resizeWallHistory();
  return static_cast<WallId>(w.walls.size() - 1);
}

WallId World::addOrificePlate(const OrificePlateDef& plate) {
  Impl& w = *impl_;
  if (plate.material >= w.materials.size())
    throw std::invalid_argument("addOrificePlate: unknown material id " + std::to_string(plate.material));
  if (!(plate.holeRadius > 0))
    throw std::invalid_argument("addOrificePlate: hole radius must be > 0 m, got " + std::to_string(plate.holeRadius));
  if (!(plate.normal.norm() > 0)) throw std::invalid_argument("addOrificePlate: normal must be non-zero");
  requireFinite(plate.centre, "addOrificePlate: centre");
  requireFinite(plate.velocity, "addOrificePlate: velocity");
  Wall wall;
  wall.kind = WallKind::orificePlate;
  wall.point = plate.centre;
  wall.normal = plate.normal.normalized();
  wall.radius = plate.holeRadius;
  wall.material = plate.material;
  wall.velocity = plate.velocity;
  w.walls.push_back(wall);
  w.resizeWallHistory();
  return static_cast<WallId>(w.walls.size() - 1);
}

void World::setWallVelocity(WallId wall, const Eigen::Vector3d& velocity) {
  if (wall >= wallCount()) throw std::invalid_argument("setWallVelocity: unknown wall " + std::to_string(wall));
  requireFinite(velocity, "setWallVelocity: velocity");
  impl_->walls[wall].velocity = velocity;  // acts from the next force evaluation
}

void World::setBodyVelocity(std::size_t body, const Eigen::Vector3d& velocity, const Eigen::Vector3d& angularVelocity) {
  Impl& w = *impl_;
  if (body >= bodyCount()) throw std::invalid_argument("setBodyVelocity: unknown body " + std::to_string(body));
  body = w.slotOfBody(body);
  requireFinite(velocity, "setBodyVelocity: velocity");
  requireFinite(angularVelocity, "setBodyVelocity: angular velocity");
  Bodies& b = w.bodies;
  b.v[body] = velocity;
  b.w[body] = angularVelocity;
  const BodyConstants& k = w.constantsOf(body);
  b.L[body] =
      k.isotropic
          ? Eigen::Vector3d(angularVelocity / k.invInertia[0])
          : Eigen::Vector3d(b.rot[body] * (b.rot[body].transpose() * angularVelocity).cwiseQuotient(k.invInertia));
}

void World::setThreads(int threads) {
  if (threads < 0) throw std::invalid_argument("setThreads: threads must be >= 0");
  impl_->def.threads = threads;
}

// --- running ----------------------------------------------------------------------------

void World::step() {
  advance(1);
}

void World::advance(std::int64_t steps) {
  if (steps < 0) throw std::invalid_argument("advance: steps must be >= 0, got " + std::to_string(steps));
  if (steps == 0) return;
  Impl& w = *impl_;
  w.ensureReady();
  using clock = std::chrono::steady_clock;
  auto sec = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
  const auto t0 = clock::now();
  bool stale = w.driftAndPlace();  // the first step's drift; the others' run in the contact pass
  w.profile.integrate += sec(t0, clock::now());
  for (std::int64_t done = 0; done < steps;) {
    const auto t1 = clock::now();
    if (stale) w.buildList();
    w.profile.neighbours += sec(t1, clock::now());
    const Impl::Steps run = w.contactSteps(steps - done);
    done += run.steps;
    w.guard(run.unstableBody);
    stale = run.stale;
  }
}

RunResult World::runUntil(const std::function<bool(const World&)>& stop, double maxTime, int checkEvery) {
  if (!(maxTime >= 0)) throw std::invalid_argument("runUntil: maxTime must be >= 0 s");
  if (checkEvery < 1) throw std::invalid_argument("runUntil: checkEvery must be >= 1");
  impl_->ensureReady();
  RunResult r;
  const double start = time();
  const std::int64_t maxSteps = static_cast<std::int64_t>(std::ceil(maxTime / impl_->dt - 1e-9));
  while (r.steps < maxSteps) {
    const std::int64_t chunk = std::min<std::int64_t>(checkEvery, maxSteps - r.steps);
    advance(chunk);
    r.steps += chunk;
    if (r.steps % checkEvery == 0 && stop(*this)) {
      r.reason = StopReason::criterion;
      break;
    }
  }
  r.simulatedTime = time() - start;
  return r;
}

RunResult World::runUntilAtRest(double energyPerBody, double maxTime, int checkEvery) {
  return runUntil(
      [energyPerBody](const World& w) {
        return w.kineticEnergy() < energyPerBody * static_cast<double>(w.bodyCount());
      },
      maxTime, checkEvery);
}

// --- state ------------------------------------------------------------------------------

double World::time() const {
  return impl_->time;
}
std::int64_t World::stepCount() const {
  return impl_->steps;
}
double World::timeStep() const {
  impl_->freezeTimeStep();
  return impl_->dt;
}
std::size_t World::bodyCount() const {
  return impl_->bodies.size();
}
std::size_t World::sphereCount() const {
  return impl_->spheres.size();
}
std::size_t World::materialCount() const {
  return impl_->materials.size();
}
std::size_t World::clumpTypeCount() const {
  return impl_->types.size();
}
std::size_t World::wallCount() const {
  return impl_->walls.size();
}
const WorldDef& World::definition() const {
  return impl_->def;
}
const MassProperties& World::clumpTypeMassProperties(ClumpTypeId type) const {
  return impl_->types.at(type).mass;
}

ClumpTypeId World::bodyType(std::size_t body) const {
  return impl_->bodies.type[impl_->slotOfBody(body)];
}
Eigen::Vector3d World::bodyCentreOfMass(std::size_t body) const {
  return impl_->bodies.x[impl_->slotOfBody(body)];
}
Pose World::bodyPose(std::size_t body) const {
  const Impl& w = *impl_;
  body = w.slotOfBody(body);
  const ClumpType& t = w.types[w.bodies.type[body]];
  Pose p;
  p.orientation = (w.bodies.q[body] * t.principal.conjugate()).normalized();
  p.position = w.bodies.x[body] - p.orientation * t.mass.centreOfMass;
  return p;
}
Eigen::Vector3d World::bodyVelocity(std::size_t body) const {
  return impl_->bodies.v[impl_->slotOfBody(body)];
}
Eigen::Vector3d World::bodyAngularVelocity(std::size_t body) const {
  return impl_->bodies.w[impl_->slotOfBody(body)];
}
Eigen::Vector3d World::bodyAngularMomentum(std::size_t body) const {
  return impl_->bodies.L[impl_->slotOfBody(body)];
}
Eigen::Vector3d World::bodyForce(std::size_t body) const {
  return impl_->bodies.f[impl_->slotOfBody(body)];
}
double World::bodyMass(std::size_t body) const {
  return impl_->constantsOf(impl_->slotOfBody(body)).mass;
}
Eigen::Vector3d World::spherePosition(std::size_t sphere) const {
  return impl_->spheres.x[impl_->slotOfSphere(sphere)];
}
double World::sphereRadius(std::size_t sphere) const {
  return impl_->spheres.r[impl_->slotOfSphere(sphere)];
}
std::size_t World::sphereBody(std::size_t sphere) const {
  return impl_->bodyId[impl_->spheres.body[impl_->slotOfSphere(sphere)]];
}
Eigen::Vector3d World::sphereVelocity(std::size_t sphere) const {
  return impl_->sphereVelocity(impl_->slotOfSphere(sphere));
}

World::WallKind World::wallKind(WallId wall) const {
  return impl_->walls.at(wall).kind;
}
PlaneDef World::wallPlane(WallId wall) const {
  const Wall& w = impl_->walls.at(wall);
  if (w.kind != WallKind::plane)
    throw std::invalid_argument("wallPlane: wall " + std::to_string(wall) + " is not a plane");
  return {w.point, w.normal, w.material, w.velocity};
}
CylinderDef World::wallCylinder(WallId wall) const {
  const Wall& w = impl_->walls.at(wall);
  if (w.kind != WallKind::cylinder)
    throw std::invalid_argument("wallCylinder: wall " + std::to_string(wall) + " is not a cylinder");
  return {w.point, w.radius, w.height, w.material, w.velocity};
}
OrificePlateDef World::wallOrificePlate(WallId wall) const {
  const Wall& w = impl_->walls.at(wall);
  if (w.kind != WallKind::orificePlate)
    throw std::invalid_argument("wallOrificePlate: wall " + std::to_string(wall) + " is not an orifice plate");
  return {w.point, w.normal, w.radius, w.material, w.velocity};
}

double World::kineticEnergy() const {
  const Bodies& b = impl_->bodies;
  double e = 0;
  for (std::size_t i = 0; i < b.size(); ++i)
    e += 0.5 * impl_->constantsOf(i).mass * b.v[i].squaredNorm() + 0.5 * b.L[i].dot(b.w[i]);
  return e;
}

Eigen::Vector3d World::linearMomentum() const {
  const Bodies& b = impl_->bodies;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < b.size(); ++i) p += impl_->constantsOf(i).mass * b.v[i];
  return p;
}

Eigen::Vector3d World::angularMomentum() const {
  const Bodies& b = impl_->bodies;
  Eigen::Vector3d l = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < b.size(); ++i) l += b.L[i] + impl_->constantsOf(i).mass * b.x[i].cross(b.v[i]);
  return l;
}

std::vector<std::pair<std::size_t, std::size_t>> World::contactPairs() const {
  const Impl& w = *impl_;
  std::vector<std::pair<std::size_t, std::size_t>> out;
  if (!w.listValid) return out;
  for (std::size_t i = 0; i + 1 < w.pairs.rowStart.size(); ++i)
    for (std::uint32_t p = w.pairs.rowStart[i]; p < w.pairs.rowStart[i + 1]; ++p) {
      const std::size_t j = w.pairs.j[p];
      const double d = (w.spheres.x[j] - w.spheres.x[i]).norm();
      if (d < w.spheres.r[i] + w.spheres.r[j]) out.emplace_back(std::minmax<std::size_t>(w.sphereId[i], w.sphereId[j]));
    }
  std::sort(out.begin(), out.end());
  return out;
}

std::size_t World::contactCount() const {
  std::size_t n = 0;
  for (std::uint8_t t : impl_->pairs.touching) n += t;
  return n;
}

std::uint64_t World::stateHash() const {
  const Impl& w = *impl_;
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < bytes; ++k) h = (h ^ p[k]) * 1099511628211ull;
  };
  const Bodies& b = w.bodies;
  mix(b.x.data(), b.size() * sizeof(Eigen::Vector3d));
  mix(b.v.data(), b.size() * sizeof(Eigen::Vector3d));
  mix(b.L.data(), b.size() * sizeof(Eigen::Vector3d));
  mix(b.q.data(), b.size() * sizeof(Eigen::Quaterniond));
  // Per contact its tangential spring, then its rolling spring (zero where the model keeps none):
  // the digest of restart format RST3, which stored both together, and of earlier runs.
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  auto histories = [&](const std::vector<contact::History>& tangential, const std::vector<Eigen::Vector3d>& rolling) {
    for (std::size_t k = 0; k < tangential.size(); ++k) {
      mix(&tangential[k].spring, sizeof(Eigen::Vector3d));
      mix(rolling.empty() ? &zero : &rolling[k], sizeof(Eigen::Vector3d));
    }
  };
  histories(w.pairs.history, w.pairs.rollingSpring);
  histories(w.wallHistory, w.wallRollingSpring);
  mix(&w.time, sizeof w.time);
  return h;
}

const Profile& World::profile() const {
  return impl_->profile;
}
void World::resetProfile() {
  impl_->profile = {};
}

// --- Impl helpers -----------------------------------------------------------------------

std::size_t World::Impl::slotOfBody(std::size_t body) const {
  if (body >= bodySlot.size()) throw std::out_of_range("dem::World: no body " + std::to_string(body));
  return bodySlot[body];
}

std::size_t World::Impl::slotOfSphere(std::size_t sphere) const {
  if (sphere >= sphereSlot.size()) throw std::out_of_range("dem::World: no sphere " + std::to_string(sphere));
  return sphereSlot[sphere];
}

int World::Impl::threads() const {
  return def.threads > 0 ? def.threads : omp_get_max_threads();
}

void World::Impl::freezeTimeStep() {
  if (dt > 0) return;
  if (def.timeStep > 0) {
    dt = def.timeStep;
    return;
  }
  double best = 0;
  for (const ClumpType& t : types) {
    const MaterialDef& m = materials.material(t.material);
    for (double r : t.shape.radii) {
      const double tr = rayleighTimeStep(r, m.density, m.shearModulus, m.poisson);
      if (best == 0 || tr < best) best = tr;
    }
  }
  if (best == 0)
    throw std::logic_error("World: no clump type to derive the Rayleigh time step from; set WorldDef::timeStep");
  dt = def.rayleighFraction * best;
}

void World::Impl::resizeWallHistory() {
  // Row-major by sphere, `wallStride` slots per sphere: new spheres append rows; a new wall
  // re-lays the rows out, keeping the history of the old walls.
  const std::size_t slots = spheres.size() * walls.size(), rollingSlots = rollingSprings() ? slots : 0;
  if (walls.size() == wallStride) {
    wallHistory.resize(slots);
    wallRollingSpring.resize(rollingSlots, Eigen::Vector3d::Zero());
    wallTouching.resize(slots, 0);
    return;
  }
  std::vector<contact::History> next(slots);
  std::vector<Eigen::Vector3d> nextRolling(rollingSlots, Eigen::Vector3d::Zero());
  std::vector<std::uint8_t> nextTouching(slots, 0);
  const std::size_t oldSpheres = wallStride ? wallHistory.size() / wallStride : 0;
  for (std::size_t s = 0; s < oldSpheres; ++s)
    for (std::size_t k = 0; k < wallStride; ++k) {
      next[s * walls.size() + k] = wallHistory[s * wallStride + k];
      if (rollingSlots) nextRolling[s * walls.size() + k] = wallRollingSpring[s * wallStride + k];
      nextTouching[s * walls.size() + k] = wallTouching[s * wallStride + k];
    }
  wallHistory = std::move(next);
  wallRollingSpring = std::move(nextRolling);
  wallTouching = std::move(nextTouching);
  wallStride = walls.size();
}

void World::Impl::ensureReady() {
  freezeTimeStep();
  invDt = 1 / dt;
  skin = def.skinFraction * maxRadius;
  if (!listValid) buildList();
  // A restart keeps the list but not wallNear; a new wall does not stale the list.
  if (wallNear.size() != spheres.size() || wallsMovedOn()) findWallNear();
  if (!forcesValid) {
    for (std::size_t b = 0; b < bodies.size(); ++b) updateSpinRate(b);
    contactSteps(1, false);
    forcesValid = true;
  }
}

}  // namespace repose::dem
