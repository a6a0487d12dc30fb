// Binary restart: the definitions (to rebuild the world through the same calls) and every
// piece of dynamic state the next step reads, including the Verlet list, its reference
// positions and the contact history, so a resumed run continues bit for bit.
#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "repose/dem/atomic_file.h"
#include "world_impl.h"

namespace repose::dem {

namespace {

// The last character is the format's version: a change to the saved state bumps it. RST6 stores
// each clump type's mass properties: a type may have scaled ones (World::addScaledClumpTypes),
// which an integral of its shape on loading would match only to rounding, and a resumed run must
// go on with the same bits. RST5, still read (its types integrated again, as they were made), adds
// WorldDef::sphereOrientation to the definition. RST4, still read, stores the type C rolling
// springs apart from the tangential ones (none for the other models) and a pair's R* and m*
// together; RST3, still read, stored both springs in one 48-byte history per pair and wall slot,
// and R* and m* in two arrays. Both were written by builds that integrated every orientation.
constexpr char kMagic[16] = "REPOSE-DEM-RST6";
constexpr char kOldestVersion = '3';
constexpr std::size_t kMagicStem = 14;  // "REPOSE-DEM-RST"

// Raw bytes of plain value types (doubles, Eigen fixed-size vectors, small structs of them): the
// file is for resuming on the same build and machine, not for exchange.
struct Writer {
  std::ostream& out;
  template <typename T>
  void pod(const T& v) {
    out.write(reinterpret_cast<const char*>(&v), sizeof v);
  }
  template <typename T>
  void vec(const std::vector<T>& v) {
    pod<std::uint64_t>(v.size());
    if (!v.empty())
      out.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
  }
  void str(const std::string& s) {
    pod<std::uint64_t>(s.size());
    out.write(s.data(), static_cast<std::streamsize>(s.size()));
  }
};

struct Reader {
  std::istream& in;
  const std::string& path;
  int version = 6;  ///< the file's format, RST3 to RST6
  bool rst3() const { return version == 3; }
  void check() const {
    if (!in) throw std::runtime_error("restart file " + path + ": truncated or unreadable");
  }
  template <typename T>
  void pod(T& v) {
    v = pod<T>();
  }
  template <typename T>
  T pod() {
    T v;
    in.read(reinterpret_cast<char*>(&v), sizeof v);
    check();
    return v;
  }
  template <typename T>
  void vec(std::vector<T>& v) {
    const auto n = pod<std::uint64_t>();
    if (n > (1ull << 34)) throw std::runtime_error("restart file " + path + ": corrupt array length");
    v.resize(n);
    if (n) in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
    check();
  }
  std::string str() {
    std::string s(pod<std::uint64_t>(), '\0');
    in.read(s.data(), static_cast<std::streamsize>(s.size()));
    check();
    return s;
  }
};

// Same order for writing (M const) and reading.
template <typename Io, typename M>
void massProperties(Io& io, M& m) {
  io.pod(m.volume), io.pod(m.mass), io.pod(m.centreOfMass);
  io.pod(m.inertia), io.pod(m.principalMoments), io.pod(m.principalAxes);
}

void writeDef(Writer& w, const WorldDef& d) {
  w.pod(d.gravity);
  w.pod(d.timeStep);
  w.pod(d.rayleighFraction);
  w.str(d.contact.normal);
  w.str(d.contact.damping);
  w.str(d.contact.tangential);
  w.str(d.contact.rolling);
  w.pod(d.contact.rollingDampingRatio);
  w.pod(d.skinFraction);
  w.pod(d.threads);
  w.pod(d.parallelThreshold);
  w.pod(d.reorderEvery);
  w.pod(d.maxOverlapFraction);
  w.pod(d.maxSpeed);
  w.pod(static_cast<std::uint8_t>(d.sphereOrientation));
}

WorldDef readDef(Reader& r) {
  WorldDef d;
  d.gravity = r.pod<Eigen::Vector3d>();
  d.timeStep = r.pod<double>();
  d.rayleighFraction = r.pod<double>();
  d.contact.normal = r.str();
  d.contact.damping = r.str();
  d.contact.tangential = r.str();
  d.contact.rolling = r.str();
  d.contact.rollingDampingRatio = r.pod<double>();
  d.skinFraction = r.pod<double>();
  d.threads = r.pod<int>();
  d.parallelThreshold = r.pod<std::size_t>();
  d.reorderEvery = r.pod<int>();
  d.maxOverlapFraction = r.pod<double>();
  d.maxSpeed = r.pod<double>();
  d.sphereOrientation = r.version < 5 || r.pod<std::uint8_t>() != 0;
  return d;
}

// The contact histories: tangential springs, then the rolling springs (type C only; `typeC` is
// what the reader checks them against).
void histories(Writer& w, const std::vector<contact::History>& tangential, const std::vector<Eigen::Vector3d>& rolling,
               bool /*typeC*/) {
  w.vec(tangential), w.vec(rolling);
}

void histories(Reader& r, std::vector<contact::History>& tangential, std::vector<Eigen::Vector3d>& rolling,
               bool typeC) {
  if (r.rst3()) {
    struct Rst3History {
      Eigen::Vector3d spring, rollingSpring;
    };
    std::vector<Rst3History> both;
    r.vec(both);
    tangential.resize(both.size());
    rolling.resize(typeC ? both.size() : 0);
    for (std::size_t k = 0; k < both.size(); ++k) {
      tangential[k].spring = both[k].spring;
      if (typeC) rolling[k] = both[k].rollingSpring;  // zero in a file of another model
    }
    return;
  }
  r.vec(tangential), r.vec(rolling);
  if (rolling.size() != (typeC ? tangential.size() : 0))
    throw std::runtime_error("restart file " + r.path + ": rolling spring history does not match the contact model");
}

// The pairs' R* and m*: one array of both (since RST4), two arrays in RST3.
void reducedPairs(Writer& w, const std::vector<PairList::Reduced>& reduced) {
  w.vec(reduced);
}
void reducedPairs(Reader& r, std::vector<PairList::Reduced>& reduced) {
  if (!r.rst3()) {
    r.vec(reduced);
    return;
  }
  std::vector<double> rStar, mStar;
  r.vec(rStar), r.vec(mStar);
  if (rStar.size() != mStar.size())
    throw std::runtime_error("restart file " + r.path + ": the contact list does not match the spheres");
  reduced.resize(rStar.size());
  for (std::size_t k = 0; k < rStar.size(); ++k) reduced[k] = {rStar[k], mStar[k]};
}

// Each column slot's touching flag, which RST5 stores. In memory it is the flag of the slot's row
// pair, so it is written from the rows and read only to check the file.
void columnFlags(Writer& w, const PairList& pairs) {
  std::vector<std::uint8_t> flags(pairs.colResult.size(), 0);
  for (std::size_t p = 0; p < pairs.pairCol.size(); ++p) flags[pairs.pairCol[p]] = pairs.touching[p];
  w.vec(flags);
}
void columnFlags(Reader& r, const PairList& pairs) {
  std::vector<std::uint8_t> flags;
  r.vec(flags);
  if (flags.size() != pairs.colResult.size())
    throw std::runtime_error("restart file " + r.path + ": the contact list does not match the spheres");
}

template <typename Io, typename S>
void dynamicState(Io& io, S& w) {
  // Same order for writing and reading.
  io.vec(w.bodies.x), io.vec(w.bodies.v), io.vec(w.bodies.L), io.vec(w.bodies.w);
  io.vec(w.bodies.f), io.vec(w.bodies.t), io.vec(w.bodies.q), io.vec(w.bodies.rot);
  io.vec(w.spheres.x), io.vec(w.spheres.xRef);
  io.vec(w.pairs.rowStart), io.vec(w.pairs.j);
  histories(io, w.pairs.history, w.pairs.rollingSpring, w.rollingSprings());
  reducedPairs(io, w.pairs.reduced);
  io.vec(w.pairs.touching);
  io.vec(w.pairs.colStart), io.vec(w.pairs.pairCol), io.vec(w.pairs.colResult);
  columnFlags(io, w.pairs);
  io.vec(w.pairs.firstColumnRow);
  histories(io, w.wallHistory, w.wallRollingSpring, w.rollingSprings());
  io.vec(w.wallTouching);
  io.vec(w.bodyId), io.vec(w.bodySlot), io.vec(w.sphereId), io.vec(w.sphereSlot), io.pod(w.rebuildsSinceSort);
}

// The format version from the file's magic, from RST3 to this build's; throws if the file is
// not a restart file or of another version.
int readFormatVersion(std::istream& in, const std::string& path) {
  char magic[sizeof kMagic];
  in.read(magic, sizeof magic);
  if (!in || std::memcmp(magic, kMagic, kMagicStem) != 0)
    throw std::runtime_error("restart file " + path + ": not a Repose DEM restart file (bad magic)");
  const char version = magic[kMagicStem];
  if (version < kOldestVersion || version > kMagic[kMagicStem] || magic[kMagicStem + 1] != '\0')
    throw RestartFormatError("restart file " + path + ": written by another version of Repose (format " +
                             std::string(magic + kMagicStem - 3, 4) + ", this build reads RST" + kOldestVersion +
                             " to " + std::string(kMagic + kMagicStem - 3, 4) + "); rerun from the start");
  return version - '0';
}

// The materials and their pair table into `world`; returns the number of materials.
std::uint64_t readMaterials(Reader& r, World& world) {
  const auto nm = r.pod<std::uint64_t>();
  for (std::uint64_t a = 0; a < nm; ++a) world.addMaterial(r.pod<MaterialDef>());
  for (std::uint64_t a = 0; a < nm; ++a)
    for (std::uint64_t b = 0; b < nm; ++b) {
      const PairDef p = r.pod<PairDef>();
      if (b >= a) world.setPairProperties(static_cast<MaterialId>(a), static_cast<MaterialId>(b), p);
    }
  return nm;
}

// The clump types into `world` (whose Impl is `s`), of the `materials` read before; returns the
// number of types. RST3 to RST5 held the shapes only: their types are integrated again, as their
// writers made them, each run of one material together on the world's threads (the ids and bits
// of one by one).
std::uint64_t readClumpTypes(Reader& r, World& world, World::Impl& s, std::uint64_t materials) {
  const auto nt = r.pod<std::uint64_t>();
  std::vector<ClumpShape> integrate;
  MaterialId integrateMaterial = 0;
  auto integratePending = [&] {
    if (!integrate.empty()) world.addClumpTypes(integrate, integrateMaterial);
    integrate.clear();
  };
  for (std::uint64_t t = 0; t < nt; ++t) {
    const auto material = r.pod<MaterialId>();
    if (material >= materials)
      throw std::runtime_error("restart file " + r.path + ": clump type " + std::to_string(t) +
                               ": unknown material id " + std::to_string(material));
    ClumpShape shape;
    r.vec(shape.centres);
    r.vec(shape.radii);
    if (r.version < 6) {
      if (material != integrateMaterial) integratePending();
      integrateMaterial = material;
      integrate.push_back(std::move(shape));
      continue;
    }
    MassProperties mass;
    massProperties(r, mass);
    if (shape.radii.empty() || shape.radii.size() != shape.centres.size() || !(mass.volume > 0) || !(mass.mass > 0) ||
        !(mass.principalMoments.minCoeff() > 0))
      throw std::runtime_error("restart file " + r.path + ": clump type " + std::to_string(t) +
                               ": corrupt shape or mass properties");
    s.storeClumpType(shape, material, mass);
  }
  integratePending();
  return nt;
}

// The list and the wall history read must fit the spheres and the walls; then the list's derived
// parts are found again.
void checkContacts(World::Impl& s, const std::string& path) {
  const std::size_t nb = s.bodies.size(), ns = s.spheres.size(), np = s.pairs.j.size();
  if (s.listValid &&
      (s.pairs.rowStart.size() != ns + 1 || s.pairs.colStart.size() != ns + 1 || s.pairs.firstColumnRow.size() != nb ||
       s.pairs.pairCol.size() != np || s.pairs.colResult.size() != np || s.pairs.touching.size() != np ||
       s.pairs.reduced.size() != np || s.pairs.rollingSpring.size() != (s.rollingSprings() ? np : 0)))
    throw std::runtime_error("restart file " + path + ": the contact list does not match the spheres");
  if (s.listValid) {
    s.findColumnRows();  // lastColumnRow is derived, not stored
    // Files of earlier builds kept the last result of a contact that had ended.
    for (std::size_t p = 0; p < np; ++p) {
      if (s.pairs.pairCol[p] >= np)
        throw std::runtime_error("restart file " + path + ": the contact list does not match the spheres");
      if (!s.pairs.touching[p]) s.pairs.colResult[s.pairs.pairCol[p]] = {};
    }
  }
  if (s.wallHistory.size() != ns * s.walls.size() || s.wallTouching.size() != s.wallHistory.size() ||
      s.wallRollingSpring.size() != (s.rollingSprings() ? s.wallHistory.size() : 0))
    throw std::runtime_error("restart file " + path + ": wall history does not match the walls");
}

}  // namespace

void World::saveRestart(const std::string& path) const {
  const Impl& s = *impl_;
  writeFileAtomically(path, [&s](std::ostream& out) {
    Writer w{out};
    out.write(kMagic, sizeof kMagic);
    writeDef(w, s.def);
    const std::size_t nm = s.materials.size();
    w.pod<std::uint64_t>(nm);
    for (std::size_t a = 0; a < nm; ++a) w.pod(s.materials.material(static_cast<MaterialId>(a)));
    for (std::size_t a = 0; a < nm; ++a)
      for (std::size_t b = 0; b < nm; ++b)
        w.pod(s.materials.pairDef(static_cast<MaterialId>(a), static_cast<MaterialId>(b)));
    w.pod<std::uint64_t>(s.types.size());
    for (const ClumpType& t : s.types) {
      w.pod(t.material);
      w.vec(t.shape.centres);
      w.vec(t.shape.radii);
      massProperties(w, t.mass);
    }
    w.vec(s.walls);
    w.vec(s.bodies.type);
    dynamicState(w, s);
    w.pod(s.wallStride), w.pod(s.dt), w.pod(s.time), w.pod(s.steps), w.pod(s.forcesValid), w.pod(s.listValid);
    w.pod(s.skin), w.pod(s.maxRadius), w.pod(s.worstPairOverlap), w.pod(s.worstWallOverlap);
  });
}

World World::loadRestart(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open restart file " + path);
  Reader r{in, path};
  r.version = readFormatVersion(in, path);
  World world(readDef(r));
  const std::uint64_t materials = readMaterials(r, world);
  const std::uint64_t types = readClumpTypes(r, world, *world.impl_, materials);
  Impl& s = *world.impl_;
  r.vec(s.walls);
  std::vector<std::uint32_t> bodyTypes;
  r.vec(bodyTypes);
  for (std::uint32_t t : bodyTypes) {
    if (t >= types) throw std::runtime_error("restart file " + path + ": body of unknown clump type");
    world.addClump(t, ClumpInit{});
  }
  const std::size_t nb = s.bodies.size(), ns = s.spheres.size();
  dynamicState(r, s);
  if (s.bodies.x.size() != nb || s.spheres.x.size() != ns)
    throw std::runtime_error("restart file " + path + ": state arrays do not match the bodies");
  s.wallStride = r.pod<std::size_t>();
  s.dt = r.pod<double>();
  s.time = r.pod<double>();
  s.steps = r.pod<std::int64_t>();
  s.forcesValid = r.pod<bool>();
  s.listValid = r.pod<bool>();
  s.skin = r.pod<double>();
  s.maxRadius = r.pod<double>();
  s.worstPairOverlap = r.pod<double>();
  s.worstWallOverlap = r.pod<double>();
  checkContacts(s, path);
  // Old list buffers are scratch: the carried history lives in `pairs`.
  return world;
}

}  // namespace repose::dem
