#include "heap_run.h"

#include <gsl/gsl_rng.h>
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <new>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "atomic_file.h"
#include "clump_template_io.h"
#include "content_hash.h"
#include "heap_angle.h"
#include "heap_time_step.h"
#include "image_output.h"
#include "json_config.h"
#include "particle_factory.h"
#include "repose/dem/output.h"
#include "repose/dem/seed_shape.h"
#include "repose/dem/sphere_fill.h"
#include "repose/dem/timestep.h"
#include "repose/dem/world.h"
#include "repose/image/heap_overlay.h"
#include "repose/image/render_views.h"
#include "view_files.h"
#include "view_json.h"

namespace repose::cli {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr int kCheckEvery = 200;  // steps between stop checks and progress reports
// The packing fraction the first batch of a fill to a height assumes: below a settled bed of
// flat seeds (about 0.43 for the paper's), so that it stays under the height and later batches
// top it up.
constexpr double kFirstBatchPacking = 0.35;

using Rng = std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)>;

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// User and system CPU time of this process so far, all its threads together [s].
double processCpuSeconds() {
  rusage u{};
  if (::getrusage(RUSAGE_SELF, &u) != 0) return 0;
  const auto s = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return s(u.ru_utime) + s(u.ru_stime);
}

struct Scene {
  dem::World world;
  dem::WallId cylinder = 0;
  double wallHeight = 0;  // of the simulated cylinder wall [m], ≥ the config's height
};

double topOfSpheres(const dem::World& w) {
  double top = 0;
  for (std::size_t i = 0; i < w.sphereCount(); ++i) top = std::max(top, w.spherePosition(i).z() + w.sphereRadius(i));
  return top;
}

double kePerSeed(const dem::World& w) {
  return w.bodyCount() ? w.kineticEnergy() / static_cast<double>(w.bodyCount()) : 0;
}

struct StageRun {
  std::string name;
  dem::RunResult run;
  double wallSeconds = 0;
  double kePerSeed = 0;
};

// The heap rendered from the config's azimuths and measured by the photo pipeline, with the
// same fit window as the geometric angle. heap_<azimuth>.png and heap_<azimuth>_overlay.png go
// into outDir. A renderer that cannot start is a warning, not a lost simulation.
json renderAndMeasure(const std::vector<Eigen::Vector3d>& centres, const std::vector<double>& radii,
                      const HeapConfig& c, const fs::path& outDir, std::vector<std::string>& warnings) {
  std::vector<image::Sphere> spheres(centres.size());
  std::vector<double> reaches(centres.size());
  double top = 0;
  for (std::size_t i = 0; i < centres.size(); ++i) {
    spheres[i] = {centres[i].x(), centres[i].y(), centres[i].z(), radii[i]};
    reaches[i] = std::hypot(centres[i].x(), centres[i].y()) + radii[i];
    top = std::max(top, centres[i].z() + radii[i]);
  }
  // A picture sized to the heap holds every sphere; a picture of a given size must hold the heap,
  // and a few seeds that rolled away may fall outside it, as in a photo.
  const double reachAll = reaches.empty() ? 0 : *std::max_element(reaches.begin(), reaches.end());
  double reach = reachAll;
  if (c.camera.widthPx && !reaches.empty()) {
    const auto at = reaches.begin() + static_cast<std::ptrdiff_t>(0.99 * static_cast<double>(reaches.size() - 1));
    std::nth_element(reaches.begin(), at, reaches.end());
    reach = *at;
  }
  image::MeasureOptions mo;
  mo.fitFrom = c.windowLow;
  mo.fitTo = c.windowHigh;
  try {
    const auto ro = heapRenderOptions(c.camera, 1e3 * reach, 1e3 * top);
    image::HeapRenderer renderer;
    const auto m =
        image::measureViews(renderer, spheres, ro, c.camera.azimuthsDeg, mo,
                            [&](double azimuth, const cv::Mat& render, const image::HeapMeasurement& hm) {
                              writeImageAtomically(viewImagePath(outDir / "heap.png", azimuth, true), render);
                              writeImageAtomically(viewImagePath(outDir / "heap.png", azimuth, true, "_overlay"),
                                                   image::drawMeasurementOverlay(render, hm));
                            });
    json j = viewsToJson(m);
    j["px_per_mm"] = c.camera.pxPerMm;
    return j;
  } catch (const std::exception& e) {
    warnings.push_back(std::string("rendered views not measured: ") + e.what());
    return {{"error", e.what()}};
  }
}

json toJson(const StageRun& s) {
  return {{"name", s.name},
          {"steps", s.run.steps},
          {"simulated_s", s.run.simulatedTime},
          {"wall_s", s.wallSeconds},
          {"ended_by", s.run.reason == dem::StopReason::criterion ? "criterion" : "time_limit"},
          {"ke_per_seed_j", s.kePerSeed}};
}

// A rest stage or the lift that ran no step reached no time limit: its limit is shorter than the
// step, which requireUsableTimeStep refuses before the run; this says so if a path slipped past.
void requireSteps(const StageRun& s, double limit, double timeStep) {
  if (s.run.steps == 0 && s.run.reason == dem::StopReason::timeLimit)
    throw std::logic_error("stage " + s.name + " ran no step: its time limit (" + std::to_string(limit) +
                           " s) is shorter than the time step (" + std::to_string(timeStep) + " s)");
}

class HeapTest {
 public:
  HeapTest(const HeapConfig& c, const HeapRunControl& ctl) : c_(c), ctl_(ctl) {}

  json run();

 private:
  json runStages();
  // With --resume and a progress file in the output folder: the world of its last finished stage,
  // whose name it returns; none for a fresh run, or, with `restartedWhy` set, a run of an older
  // build's restart format, which starts again.
  std::optional<std::string> resume(std::string& restartedWhy);
  // The settled bed's height and level in the result; a warning if it stands above the cylinder.
  void noteSettledBed();
  // The final heap's geometric angle and, if rendered, its views' angles, into the result; a
  // heap that cannot be measured ends the run with its final state written.
  void measureFinalHeap();
  bool interrupted() const { return ctl_.interrupted && ctl_.interrupted->load(); }
  void report(const dem::World& world, const std::string& stage, double t, double limit) const {
    if (ctl_.progress) ctl_.progress({stage, t, limit, kePerSeed(world)});
  }
  std::unique_ptr<Scene> build(const dem::ClumpShape& seed, const SeedFactory& factory, json& fill);
  dem::WorldDef worldDef(const SeedFactory& factory) const;
  // Rains the seeds into the cylinder: the count fill's drawn `seeds`, or to /fill/height_mm in
  // settled batches (returns their number, `level` the last settled level).
  int rainFill(Scene& scene, const SeedFactory& factory, dem::MaterialId material, gsl_rng* rng,
               const std::vector<SeedDraw>& seeds, std::optional<double>& level);
  // result.json's /fill: what the fill made, its column and its times.
  json fillSummary(const Scene& scene, const dem::ClumpShape& seed, double columnTop, double wallSeconds) const;
  // The fill has made every seed /fill/count allows.
  bool allSeedsUsed(const dem::World& w) const { return w.bodyCount() >= static_cast<std::size_t>(c_.fillCount); }
  dem::RunResult runToRest(dem::World& w, const std::string& label, const StageConfig& s);
  // Fills to /fill/height_mm by settled batches; returns their number.
  int placeToHeight(dem::World& w, const SeedFactory& factory, dem::MaterialId material, gsl_rng* rng, double ceiling,
                    std::optional<double>& level);
  // Adds a VTK frame when the series is on and its interval has passed.
  void frame(const dem::World& world) {
    if (!series_ || world.time() < nextFrame_) return;
    series_->write(world);
    nextFrame_ = world.time() + c_.vtkIntervalS;
  }
  StageRun restStage(const std::string& name, const StageConfig& s);
  StageRun liftStage();
  void finishStage(const StageRun& s);
  void writeResult(bool complete);
  void removeInterruptedState() const;

  const HeapConfig& c_;
  const HeapRunControl& ctl_;
  std::unique_ptr<Scene> scene_;
  std::optional<dem::VtkSeries> series_;
  double nextFrame_ = 0;
  json result_;
  std::vector<std::string> warnings_;
  std::string stage_ = "fill";  // the stage running, for an error's message
};

std::unique_ptr<Scene> HeapTest::build(const dem::ClumpShape& seed, const SeedFactory& factory, json& fill) {
  const auto start = std::chrono::steady_clock::now();
  const bool toHeight = c_.fillHeightMm.has_value();
  auto scene = std::make_unique<Scene>(Scene{dem::World(worldDef(factory))});
  auto& w = scene->world;
  const auto seedMat = w.addMaterial(c_.seed);
  const auto steelMat = w.addMaterial(c_.steel);
  w.setPairProperties(seedMat, seedMat, c_.seedSeed);
  w.setPairProperties(seedMat, steelMat, c_.seedSteel);

  Rng rng(gsl_rng_alloc(gsl_rng_mt19937), &gsl_rng_free);
  gsl_rng_set(rng.get(), c_.randomSeed);
  // A count fill draws every seed first (all clump types exist before the first step); a fill to a
  // height draws them as it goes, from the same generator.
  std::vector<SeedDraw> seeds;
  if (!toHeight) seeds = factory.drawMany(w, seedMat, rng.get(), static_cast<std::size_t>(c_.fillCount));
  double columnTop = 0;
  if (c_.fillMethod == "place" && !toHeight) {
    double maxR = 0;
    for (const auto& s : seeds)
      for (double r : s.shape.radii) maxR = std::max(maxR, r);
    SeedPlacer placer(c_, maxR);
    for (const auto& s : seeds) placer.place(w, s, rng.get());
    columnTop = placer.top();
    // The wall is as tall as the loose column it holds; the test's cylinder height is what the
    // settled bed must stay under (checked after settling).
    scene->wallHeight = std::max(1e-3 * c_.cylinderHeightMm, columnTop + 0.01);
  } else {
    scene->wallHeight = 1e-3 * c_.cylinderHeightMm;
  }
  w.addPlane({Eigen::Vector3d::Zero(), {0, 0, 1}, steelMat, Eigen::Vector3d::Zero()});
  scene->cylinder = w.addCylinder(
      {Eigen::Vector3d::Zero(), 0.5e-3 * c_.cylinderDiameterMm, scene->wallHeight, steelMat, Eigen::Vector3d::Zero()});
  std::optional<double> level;
  int batches = 0;
  if (c_.fillMethod == "rain") {
    batches = rainFill(*scene, factory, seedMat, rng.get(), seeds, level);
    columnTop = topOfSpheres(w);
  } else if (toHeight) {
    batches = placeToHeight(w, factory, seedMat, rng.get(), scene->wallHeight, level);
    columnTop = topOfSpheres(w);
  }
  if (toHeight && level && !interrupted()) {
    if (allSeedsUsed(w) && *level < 1e-3 * *c_.fillHeightMm)
      warnings_.push_back("/fill/height_mm: all " + std::to_string(c_.fillCount) +
                          " seeds of /fill/count fill the cylinder to only " + std::to_string(1e3 * *level) +
                          " mm; raise /fill/count");
  }
  fill = fillSummary(*scene, seed, columnTop, seconds(start));
  if (toHeight) {
    fill["height_mm"] = *c_.fillHeightMm;
    fill["batches"] = batches;
    fill["level_mm"] = level ? json(1e3 * *level) : json();
  }
  return scene;
}

dem::WorldDef HeapTest::worldDef(const SeedFactory& factory) const {
  dem::WorldDef def;
  def.rayleighFraction = c_.timeStepFraction;
  if (c_.timeStepS) {
    def.timeStep = *c_.timeStepS;
  } else if (c_.fillHeightMm) {
    // Seeds are drawn while the run steps, so the step is fixed first: from the smallest sphere
    // the truncated volume distribution allows (a count fill uses the smallest one drawn).
    def.timeStep = c_.timeStepFraction * dem::rayleighTimeStep(factory.smallestRadius(), c_.seed.density,
                                                               c_.seed.shearModulus, c_.seed.poisson);
  }
  def.contact.rolling = c_.rollingModel;
  def.threads = ctl_.threads >= 0 ? ctl_.threads : c_.threads;
  return def;
}

int HeapTest::rainFill(Scene& scene, const SeedFactory& factory, dem::MaterialId material, gsl_rng* rng,
                       const std::vector<SeedDraw>& seeds, std::optional<double>& level) {
  auto& w = scene.world;
  const bool toHeight = c_.fillHeightMm.has_value();
  const double cylinderRadius = 0.5e-3 * c_.cylinderDiameterMm;
  std::size_t taken = 0;
  auto next = [&](SeedDraw& s) {
    if (toHeight) {
      if (allSeedsUsed(w)) return false;
      s = factory.draw(w, material, rng);
      return true;
    }
    if (taken == seeds.size()) return false;
    s = seeds[taken++];
    return true;
  };
  // Filled once the seeds at rest, plus those still falling at the bed's seeds per height, reach
  // the height; a seed counts as at rest below the factory's spawn zone and slower than 0.1 m/s.
  const double H = toHeight ? 1e-3 * *c_.fillHeightMm : 0;
  const double spawnZone = scene.wallHeight - 2 * factory.largestBoundingRadius();
  auto filled = [&] {
    if (!toHeight) return false;
    std::vector<char> resting(w.bodyCount());
    std::size_t n = 0;
    for (std::size_t b = 0; b < w.bodyCount(); ++b)
      if (w.bodyVelocity(b).norm() < 0.1 && w.bodyCentreOfMass(b).z() < spawnZone) resting[b] = 1, ++n;
    const double h = bedLevel(w, cylinderRadius, [&](std::size_t i) { return resting[w.sphereBody(i)] != 0; });
    // A few seeds on the floor say little about the bed's seeds per height: wait for a quarter.
    if (n < 10 || h < 0.25 * H) return false;
    return h * static_cast<double>(w.bodyCount()) / static_cast<double>(n) >= H;
  };
  const double expected = toHeight ? 0 : static_cast<double>(c_.fillCount) / c_.rainRatePerS;
  auto step = [&](double dt) {
    w.runUntil(
        [&](const dem::World& world) {
          frame(world);
          report(world, "fill", world.time(), std::max(expected, world.time()));
          return interrupted();
        },
        dt, kCheckEvery);
    return interrupted();
  };
  rainSeeds(w, next, c_, scene.wallHeight, rng, step, filled);
  // A loose bed predicts too few seeds per height: once it has settled, rain again on its level
  // until the settled level reaches the height (or the count is used up).
  int batches = 0;
  while (toHeight && !interrupted()) {
    runToRest(w, "fill", c_.settle);
    if (interrupted()) break;
    ++batches;
    level = bedLevel(w, cylinderRadius);
    if (*level >= H || allSeedsUsed(w)) break;
    rainSeeds(w, next, c_, scene.wallHeight, rng, step, filled);
  }
  return batches;
}

json HeapTest::fillSummary(const Scene& scene, const dem::ClumpShape& seed, double columnTop,
                           double wallSeconds) const {
  const dem::World& w = scene.world;
  double volume = 0;
  for (std::size_t b = 0; b < w.bodyCount(); ++b) volume += w.bodyMass(b) / c_.seed.density;
  return {{"method", c_.fillMethod},
          {"seeds", w.bodyCount()},
          {"spheres", w.sphereCount()},
          {"spheres_per_seed", seed.radii.size()},
          {"mean_seed_volume_mm3", w.bodyCount() ? 1e9 * volume / static_cast<double>(w.bodyCount()) : 0.0},
          {"column_top_mm", 1e3 * columnTop},
          {"cylinder_wall_height_mm", 1e3 * scene.wallHeight},
          {"wall_s", wallSeconds},
          {"simulated_s", w.time()},
          {"steps", w.stepCount()}};
}

// Steps until the seeds are at rest by `s`'s criterion (or its time limit, or an interruption),
// reporting progress as `label`: the rest stages, and the fill's batches between them.
dem::RunResult HeapTest::runToRest(dem::World& w, const std::string& label, const StageConfig& s) {
  const double t0 = w.time();
  return w.runUntil(
      [&](const dem::World& world) {
        const double t = world.time() - t0;
        frame(world);
        report(world, label, t, s.maxTimeS);
        return interrupted() || (t >= s.minTimeS && kePerSeed(world) < s.keThresholdJ);
      },
      s.maxTimeS, kCheckEvery);
}

// Fills to the config's height by batches: each is placed above the bed and settled (the settle
// stage's criterion), then the bed's level sets the next batch from the seeds per height so far.
// Returns the number of batches; `level` is
// the last settled level.
int HeapTest::placeToHeight(dem::World& w, const SeedFactory& factory, dem::MaterialId material, gsl_rng* rng,
                            double ceiling, std::optional<double>& level) {
  const double R = 0.5e-3 * c_.cylinderDiameterMm, H = 1e-3 * *c_.fillHeightMm;
  const double meanVolume = 1e-9 * c_.volumeMeanMm3;
  SeedPlacer placer(c_, factory.largestRadius());
  std::optional<SeedDraw> pending;  // drawn but not yet placed: the ceiling stopped its batch
  double h = 0;
  int batches = 0;
  auto batch = static_cast<long>(std::ceil(kFirstBatchPacking * std::numbers::pi * R * R * H / meanVolume));
  while (!allSeedsUsed(w)) {
    ++batches;
    placer.startAbove(w, std::max(0.0, h - 2 * factory.largestBoundingRadius()));
    long placed = 0;
    for (; placed < batch && !allSeedsUsed(w); ++placed) {
      if (!pending) pending = factory.draw(w, material, rng);
      if (!placer.place(w, *pending, rng, ceiling)) break;
      pending.reset();
    }
    if (placed == 0) {
      warnings_.push_back("/fill/height_mm: the cylinder holds no more seeds; its bed stays at " +
                          std::to_string(1e3 * h) + " mm");
      return batches;
    }
    runToRest(w, "fill", c_.settle);
    if (interrupted()) return batches;
    h = bedLevel(w, R);
    level = h;
    if (h >= H) break;
    const double perSeed = h / static_cast<double>(w.bodyCount());
    batch = perSeed > 0 ? std::max(1L, static_cast<long>(std::ceil((H - h) / perSeed))) : batch;
  }
  return batches;
}

StageRun HeapTest::restStage(const std::string& name, const StageConfig& s) {
  auto& w = scene_->world;
  stage_ = name;
  const auto start = std::chrono::steady_clock::now();
  StageRun out{name, runToRest(w, name, s), 0, 0};
  out.wallSeconds = seconds(start);
  out.kePerSeed = kePerSeed(w);
  requireSteps(out, s.maxTimeS, w.timeStep());
  if (!interrupted() && out.run.reason == dem::StopReason::timeLimit)
    warnings_.push_back("stage " + name + " reached its time limit (" + std::to_string(s.maxTimeS) +
                        " s) before the seeds were at rest");
  return out;
}

StageRun HeapTest::liftStage() {
  auto& w = scene_->world;
  stage_ = "lift";
  const double v = 1e-3 * c_.liftSpeedMmS, clearance = 1e-3 * c_.liftClearanceMm;
  const double limit = liftTimeLimit(c_, scene_->wallHeight);
  const double t0 = w.time();
  const auto start = std::chrono::steady_clock::now();
  w.setWallVelocity(scene_->cylinder, {0, 0, v});
  StageRun out{"lift", {}, 0, 0};
  out.run = w.runUntil(
      [&](const dem::World& world) {
        frame(world);
        report(world, "lift", world.time() - t0, limit);
        return interrupted() || world.wallCylinder(scene_->cylinder).base.z() >= topOfSpheres(world) + clearance;
      },
      limit, kCheckEvery);
  w.setWallVelocity(scene_->cylinder, Eigen::Vector3d::Zero());
  out.wallSeconds = seconds(start);
  out.kePerSeed = kePerSeed(w);
  requireSteps(out, limit, w.timeStep());
  return out;
}

void HeapTest::writeResult(bool complete) {
  result_["complete"] = complete;
  result_["warnings"] = warnings_;
  writeFileAtomically(ctl_.outDir / "result.json", result_.dump(2) + "\n");
}

// Where a stage's steps spent their time (docs/PERFORMANCE.md): the solver's phases and counts.
json profileJson(const dem::Profile& p) {
  return {{"integrate_s", p.integrate},
          {"neighbours_s", p.neighbours},
          {"contacts_s", p.contacts},
          {"gather_s", p.gather},
          {"steps", p.steps},
          {"list_rebuilds", p.listRebuilds},
          {"pairs_listed", p.pairsListed},
          {"pair_contacts", p.pairContacts},
          {"wall_contacts", p.wallContacts}};
}

void HeapTest::finishStage(const StageRun& s) {
  auto& w = scene_->world;
  result_["stages"].push_back(toJson(s));
  // The profile counts from the world's making or its last reset: a resumed stage's is its own.
  result_["stages"].back()["profile"] = profileJson(w.profile());
  w.resetProfile();
  if (interrupted()) {
    dem::writeSpheresCsv(w, (ctl_.outDir / "partial_state.csv").string());
    w.saveRestart((ctl_.outDir / "interrupted.restart").string());
    result_["interrupted_in"] = s.name;
    writeResult(false);
    throw HeapInterrupted("interrupted during stage " + s.name + "; partial state in " + ctl_.outDir.string());
  }
  w.saveRestart((ctl_.outDir / ("stage_" + s.name + ".restart")).string());
  json progress{{"config_hash", contentHash(c_.json)},
                {"cylinder", scene_->cylinder},
                {"wall_height_m", scene_->wallHeight},
                {"result", result_},
                {"warnings", warnings_}};
  writeFileAtomically(ctl_.outDir / "progress.json", progress.dump(2) + "\n");
}

void HeapTest::removeInterruptedState() const {
  std::error_code ec;
  fs::remove(ctl_.outDir / "partial_state.csv", ec);
  fs::remove(ctl_.outDir / "interrupted.restart", ec);
}

json HeapTest::run() {
  try {
    return runStages();
  } catch (const dem::UnstableRunError& e) {
    throw std::runtime_error(describeInstability(e, c_, stage_));
  } catch (const std::bad_alloc&) {
    // The count fill makes all its seeds before the first step: most often, too many of them.
    throw std::runtime_error("not enough memory for the heap test (stage " + stage_ + ", " +
                             (scene_ ? std::to_string(scene_->world.bodyCount()) + " seeds made, " : std::string()) +
                             "/fill/count = " + std::to_string(c_.fillCount) + ")");
  }
}

json HeapTest::runStages() {
  const auto start = std::chrono::steady_clock::now();
  const double cpuStart = processCpuSeconds();
  const std::vector<std::string> order{"fill", "settle", "lift", "heap_settle"};
  std::string restartedWhy;
  std::size_t next = 0;
  if (const std::optional<std::string> last = resume(restartedWhy))
    next = static_cast<std::size_t>(std::find(order.begin(), order.end(), *last) - order.begin()) + 1;
  // A fresh run makes its seed and checks the time step it will give before writing anything.
  std::optional<dem::ClumpShape> seed;
  std::optional<SeedFactory> factory;
  if (!scene_) {
    seed = seedShapeFor(c_);
    factory.emplace(*seed, c_);
    requireUsableTimeStep(c_, timeStepRange(c_, factory->smallestRadius(), factory->smallestRadiusOfLargestSeed()));
  }
  fs::create_directories(ctl_.outDir);
  if (!scene_) {
    result_ = {{"repose_version", REPOSE_VERSION}, {"config", c_.json}, {"stages", json::array()}};
    if (c_.materialFile) result_["material_file"] = c_.materialFile->string();
    if (!restartedWhy.empty()) warnings_.push_back(restartedWhy + "; the run was started again from the fill");
  }
  if (c_.vtkSeries) {
    fs::create_directories(ctl_.outDir / "vtk");
    series_.emplace((ctl_.outDir / "vtk").string(), "heap", 1e-3 * c_.plateSizeMm);
    nextFrame_ = scene_ ? scene_->world.time() : 0;
  }
  if (next == 0) {
    json fill;
    scene_ = build(*seed, *factory, fill);
    result_["fill"] = fill;
    result_["time_step_s"] = scene_->world.timeStep();
    finishStage({"fill", {dem::StopReason::criterion, fill["steps"], fill["simulated_s"]}, fill["wall_s"], 0});
    next = 1;
  }
  for (; next < order.size(); ++next) {
    if (order[next] == "settle") {
      finishStage(restStage("settle", c_.settle));
      noteSettledBed();
    } else if (order[next] == "lift") {
      finishStage(liftStage());
    } else {
      finishStage(restStage("heap_settle", c_.heapSettle));
    }
  }

  auto& w = scene_->world;
  const auto measureStart = std::chrono::steady_clock::now();
  measureFinalHeap();
  result_["measure_wall_s"] = seconds(measureStart);  // the geometric fit and the rendered views
  result_["spheres"] = w.sphereCount();
  result_["seeds"] = w.bodyCount();
  result_["simulated_s"] = w.time();
  result_["steps"] = w.stepCount();
  result_["wall_s"] = result_.value("wall_s", 0.0) + seconds(start);
  result_["cpu_s"] = result_.value("cpu_s", 0.0) + processCpuSeconds() - cpuStart;
  dem::writeSpheresCsv(w, (ctl_.outDir / "final_state.csv").string());
  dem::VtkSeries(ctl_.outDir.string(), "final", 1e-3 * c_.plateSizeMm).write(w);
  writeResult(true);
  removeInterruptedState();
  return result_;
}

std::optional<std::string> HeapTest::resume(std::string& restartedWhy) {
  const auto progressFile = ctl_.outDir / "progress.json";
  if (!ctl_.resume || !fs::exists(progressFile)) return std::nullopt;
  const json p = readJsonFile(progressFile);
  if (p.at("config_hash") != contentHash(c_.json))
    throw HeapOutDirMismatch(ctl_.outDir.string() + ": holds a run of a different configuration; cannot resume");
  const std::string last = p.at("result").at("stages").back().at("name");
  try {
    scene_ = std::make_unique<Scene>(
        Scene{dem::World::loadRestart((ctl_.outDir / ("stage_" + last + ".restart")).string())});
    result_ = p.at("result");
    warnings_ = p.at("warnings").get<std::vector<std::string>>();
    scene_->cylinder = p.at("cylinder");
    scene_->wallHeight = p.at("wall_height_m");
    if (ctl_.threads >= 0) scene_->world.setThreads(ctl_.threads);
    result_["resumed_after"] = last;
    return last;
  } catch (const dem::RestartFormatError& e) {
    // A run interrupted under an older build: its stages cannot be continued bit for bit, so
    // the run starts again rather than leaving the user to delete it.
    restartedWhy = e.what();
    return std::nullopt;
  }
}

void HeapTest::noteSettledBed() {
  const double bed = topOfSpheres(scene_->world);
  result_["bed_height_mm"] = 1e3 * bed;
  result_["bed_level_mm"] = 1e3 * bedLevel(scene_->world, 0.5e-3 * c_.cylinderDiameterMm);
  if (bed > 1e-3 * c_.cylinderHeightMm)
    warnings_.push_back("the settled bed (" + std::to_string(1e3 * bed) + " mm) is higher than the cylinder (" +
                        std::to_string(c_.cylinderHeightMm) + " mm): fewer seeds would fill it");
}

void HeapTest::measureFinalHeap() {
  auto& w = scene_->world;
  std::vector<Eigen::Vector3d> centres(w.sphereCount());
  std::vector<double> radii(w.sphereCount());
  double reach = 0;
  for (std::size_t i = 0; i < w.sphereCount(); ++i) {
    centres[i] = w.spherePosition(i);
    radii[i] = w.sphereRadius(i);
    reach = std::max(reach, std::max(std::abs(centres[i].x()), std::abs(centres[i].y())));
  }
  if (reach > 0.5e-3 * c_.plateSizeMm)
    warnings_.push_back("seeds rolled beyond the edge of the plate (" + std::to_string(c_.plateSizeMm) + " mm)");
  HeapAngleOptions angle;
  angle.windowLow = c_.windowLow;
  angle.windowHigh = c_.windowHigh;
  angle.slices = c_.azimuthSlices;
  try {
    result_["geometric"] = toJson(measureHeapAngle(centres, radii, {0, 0}, angle));
  } catch (const std::exception& e) {
    // The simulation is kept: its final state and an incomplete result say what happened.
    dem::writeSpheresCsv(w, (ctl_.outDir / "final_state.csv").string());
    std::string error = std::string("heap not measurable: ") + e.what();
    if (dynamic_cast<const TooFewProfilePoints*>(&e)) {
      const std::string n = std::to_string(c_.azimuthSlices);
      error += "; with /measure/azimuth_slices = " + n + " each side is a wedge of 180°/" + n +
               ": fewer slices, a wider fit window (/measure/window_low, /measure/window_high) or more seeds give a "
               "side more points";
    }
    result_["error"] = error;
    writeResult(false);
    throw std::runtime_error(error + "; final state in " + ctl_.outDir.string());
  }
  if (c_.render) result_["image"] = renderAndMeasure(centres, radii, c_, ctl_.outDir, warnings_);
}

}  // namespace

dem::ClumpShape seedShapeFor(const HeapConfig& c) {
  if (c.seedTemplateFile) return readClumpTemplate(*c.seedTemplateFile).shape;
  dem::SeedShapeDef def;
  def.length = 1e-3 * c.seedLengthMm;
  def.width = 1e-3 * c.seedWidthMm;
  def.thickness = 1e-3 * c.seedThicknessMm;
  dem::SphereFillOptions fill;
  fill.sphereCount = c.seedSpheres;
  return dem::fillSpheres(dem::voxeliseSeed(def, 64), fill).shape;
}

json runHeapTest(const HeapConfig& config, const HeapRunControl& control) {
  return HeapTest(config, control).run();
}

}  // namespace repose::cli
