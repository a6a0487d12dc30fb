// Heap-lift benchmark, the Repose side of the LIGGGHTS comparison (bench/liggghts/, docs/PERFORMANCE.md
// "DEM vs LIGGGHTS"). Starts from the settled packing LIGGGHTS dumped, builds the same walls,
// material, contact model and time step, and times the cylinder lift (0.5 m/s for 0.5 s).
//
//   bench_heap_lift --case spheres --dump spheres_settled.dump [--threads 1] [--json]
//   bench_heap_lift --case clumps --dump clumps_settled.dump --template seed10.multisphere
//
// Options: --lift-s (lifted time [s], 0.5), --presettle-s (untimed steps with the cylinder at
// rest before the lift, so that Repose builds its own contact history, [s], 0.01),
// --compare-dump (LIGGGHTS' final dump: its heap summary is printed next to Repose's),
// --parallel-threshold (WorldDef::parallelThreshold: loops over fewer items run on one thread),
// --interleave N (with --threads T > 1: the lift alternates between 1 and T threads every N steps
// and times each count apart, so that both see the same mix of heap states and the same minutes
// of a noisy host; the results do not depend on the thread count, so the heap is the same; the
// chunks go 1, T, T, 1, 1, T, …, so that neither count always runs the earlier, denser part of
// each pair),
// --ceiling (with --interleave: after each chunk on T threads, bench/host_ceiling.h's fp kernel,
// which shares no data, runs about 0.05 s on 1 thread and then on T: the host's ceiling for any
// T-thread speedup in the same minutes, printed next to the lift's, with the smallest, median and
// largest round trip of one cache line between two threads after those chunks; their time is
// left out of the lift's wall and CPU seconds), --tangential (WorldDef contact.tangential: "mindlin", the default,
// or "mindlin_projected", the spring update of LIGGGHTS' tangential_model history).
// Plain argument parsing: this is a benchmark driver, not a repose subcommand.

#include <omp.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "driver_main.h"
#include "heap_lift_input.h"
#include "host_ceiling.h"
#include "repose/dem/timestep.h"
#include "repose/dem/world.h"

using namespace repose;

namespace {

// The benchmark material (issue 4): seed-like solid against Q235 steel.
constexpr double seedShearModulus = 8.4e6, seedPoisson = 0.35, seedDensity = 461;
constexpr double steelShearModulus = 8.2e10, steelPoisson = 0.28, steelDensity = 7850;
constexpr double restitution = 0.41, staticFriction = 0.4, rollingFriction = 0.05;
constexpr double cylinderRadius = 0.035, cylinderHeight = 0.21, liftSpeed = 0.5;

struct Options {
  std::string caseName, dump, templ, compareDump, tangential = "mindlin";
  int threads = 1;
  long parallelThreshold = -1;  // -1: libdem's default
  long interleave = 0;          // steps per chunk of alternating thread counts; 0: off
  bool ceiling = false;         // time the host's ceiling between the chunks
  double liftSeconds = 0.5, presettleSeconds = 0.01;
  bool json = false;
};

Options parse(int argc, char** argv) {
  Options o;
  std::map<std::string, std::string*> text{{"--case", &o.caseName},
                                           {"--dump", &o.dump},
                                           {"--template", &o.templ},
                                           {"--compare-dump", &o.compareDump},
                                           {"--tangential", &o.tangential}};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    if (a == "--json")
      o.json = true;
    else if (text.count(a))
      *text[a] = value();
    else if (a == "--threads")
      o.threads = std::stoi(value());
    else if (a == "--parallel-threshold")
      o.parallelThreshold = std::stol(value());
    else if (a == "--interleave")
      o.interleave = std::stol(value());
    else if (a == "--ceiling")
      o.ceiling = true;
    else if (a == "--lift-s")
      o.liftSeconds = std::stod(value());
    else if (a == "--presettle-s")
      o.presettleSeconds = std::stod(value());
    else
      throw std::invalid_argument("unknown option '" + a + "'");
  }
  if (o.caseName != "spheres" && o.caseName != "clumps")
    throw std::invalid_argument("--case must be 'spheres' or 'clumps', got '" + o.caseName + "'");
  if (o.dump.empty()) throw std::invalid_argument("--dump (the LIGGGHTS settled packing) is required");
  if (o.caseName == "clumps" && o.templ.empty()) throw std::invalid_argument("--case clumps needs --template");
  if (o.threads < 1) throw std::invalid_argument("--threads must be >= 1");
  if (o.interleave < 0 || (o.interleave > 0 && o.threads < 2))
    throw std::invalid_argument("--interleave needs a step count >= 1 and --threads >= 2");
  if (o.ceiling && o.interleave == 0) throw std::invalid_argument("--ceiling needs --interleave");
  return o;
}

double cpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// What the heap looks like: numbers to compare with LIGGGHTS' final state (not bit-equal:
/// two codes diverge chaotically, but the statistics must agree).
struct HeapSummary {
  double outsideFraction = 0;  ///< spheres with centre beyond the cylinder radius
  double meanZ = 0, maxZ = 0;  ///< [m]
  double rms = 0;              ///< rms horizontal distance from the axis [m]
};

HeapSummary summarise(const std::vector<Eigen::Vector3d>& x) {
  HeapSummary h;
  for (const auto& p : x) {
    const double r = std::hypot(p.x(), p.y());
    h.outsideFraction += r > cylinderRadius ? 1 : 0;
    h.meanZ += p.z();
    h.maxZ = std::max(h.maxZ, p.z());
    h.rms += r * r;
  }
  const double n = static_cast<double>(x.size());
  h.outsideFraction /= n;
  h.meanZ /= n;
  h.rms = std::sqrt(h.rms / n);
  return h;
}

std::string summaryJson(const HeapSummary& h) {
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "{\"outside_fraction\": %.4f, \"mean_z_mm\": %.2f, \"max_z_mm\": %.2f, \"rms_radius_mm\": %.2f}",
                h.outsideFraction, 1e3 * h.meanZ, 1e3 * h.maxZ, 1e3 * h.rms);
  return buf;
}

/// Builds the world from the packing: one body per sphere (case 1) or per 10 consecutive
/// LIGGGHTS ids (case 2, the template's sphere order), its pose fitted to the dumped centres.
dem::World build(const Options& o, const std::vector<bench::DumpSphere>& packing, double& dt, double& worstFit) {
  dem::ClumpShape shape;
  if (o.caseName == "spheres")
    shape = {{Eigen::Vector3d::Zero()}, {packing.front().radius}};
  else
    shape = bench::readClumpTemplate(o.templ, 1e-3);
  const double rMin = *std::min_element(shape.radii.begin(), shape.radii.end());
  dt = 0.2 * dem::rayleighTimeStep(rMin, seedDensity, seedShearModulus, seedPoisson);

  dem::WorldDef def;
  def.timeStep = dt;
  def.threads = o.threads;
  def.contact.tangential = o.tangential;
  if (o.parallelThreshold >= 0) def.parallelThreshold = static_cast<std::size_t>(o.parallelThreshold);
  dem::World world(def);
  const dem::MaterialId seed = world.addMaterial({seedShearModulus, seedPoisson, seedDensity});
  const dem::MaterialId steel = world.addMaterial({steelShearModulus, steelPoisson, steelDensity});
  const dem::PairDef pair{restitution, staticFriction, rollingFriction};
  world.setPairProperties(seed, seed, pair);
  world.setPairProperties(seed, steel, pair);
  world.setPairProperties(steel, steel, pair);
  const dem::ClumpTypeId type = world.addClumpType(shape, seed);

  const std::size_t per = shape.radii.size();
  if (packing.size() % per != 0)
    throw std::runtime_error(o.dump + ": " + std::to_string(packing.size()) +
                             " spheres is not a multiple of the template's " + std::to_string(per));
  std::vector<dem::Pose> poses;
  worstFit = 0;
  for (std::size_t first = 0; first < packing.size(); first += per) {
    std::vector<Eigen::Vector3d> placed;
    for (std::size_t k = 0; k < per; ++k) placed.push_back(packing[first + k].position);
    double rms = 0;
    poses.push_back(bench::fitClumpPose(shape, placed, rms));
    worstFit = std::max(worstFit, rms);
  }
  // The decks dump 10 significant digits (rounding ≈ 1e-10 m); anything larger means the ids do not
  // follow the template order and the clumps would be rebuilt wrongly.
  if (worstFit > 1e-6)
    throw std::runtime_error(o.dump + ": clump spheres do not match the template (rms " + std::to_string(worstFit) +
                             " m)");
  world.addClumps(type, poses);
  world.addPlane({Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), steel, Eigen::Vector3d::Zero()});
  dem::CylinderDef cylinder;
  cylinder.radius = cylinderRadius;
  cylinder.height = cylinderHeight;
  cylinder.material = steel;
  world.addCylinder(cylinder);
  return world;
}

int run(const Options& o) {
  const auto packing = bench::readLiggghtsDump(o.dump);
  double dt = 0, worstFit = 0;
  dem::World world = build(o, packing, dt, worstFit);
  const dem::WallId cylinder = static_cast<dem::WallId>(world.wallCount() - 1);

  // Same step count as the deck: floor(lift / dt + 0.5).
  const auto steps = static_cast<long>(std::floor(o.liftSeconds / dt + 0.5));
  if (o.interleave >= steps)
    throw std::invalid_argument("--interleave " + std::to_string(o.interleave) + " leaves no chunk on " +
                                std::to_string(o.threads) + " threads: the lift has " + std::to_string(steps) +
                                " steps");
  const auto presettle = static_cast<long>(std::floor(o.presettleSeconds / dt + 0.5));
  world.advance(presettle);
  world.resetProfile();

  world.setWallVelocity(cylinder, {0, 0, liftSpeed});
  // The host ceiling's kernel, calibrated before the timed part: seconds on 1 and on T threads,
  // and the wall and CPU seconds it took, which the lift's are net of.
  double sink = 0, ceilingOne = 0, ceilingT = 0, ceilingWall = 0, ceilingCpu = 0;
  std::vector<double> lineTrips;  // ns per round trip of a line between two threads, per chunk
  const std::function<double(std::int64_t, int)> ceilingKernel = [](std::int64_t u, int) { return bench::fpKernel(u); };
  const std::int64_t ceilingUnits = o.ceiling ? bench::unitsFor(ceilingKernel, 0.05, sink) : 0;
  const double cpu0 = cpuSeconds();
  const auto t0 = std::chrono::steady_clock::now();
  double contactSamples = 0, contactSum = 0;  // mean sphere-sphere contacts, sampled every 100 steps
  // Per thread count of the interleaved run (index 0: 1 thread, 1: o.threads): steps and seconds.
  long chunkSteps[2] = {0, 0};
  double chunkWall[2] = {0, 0};
  const long chunk = o.interleave > 0 ? o.interleave : steps;
  for (long c = 0, s = 0; s < steps; ++c) {
    // A B B A: a cost that drifts along the lift weighs on both counts alike (with A B A B, A
    // always ran the earlier chunk of a pair, and a code against itself read up to 1.04).
    const int which = o.interleave > 0 ? static_cast<int>((c + c / 2) % 2) : 1;
    if (o.interleave > 0) world.setThreads(which == 0 ? 1 : o.threads);
    const long begin = s, end = std::min(steps, s + chunk);
    const auto c0 = std::chrono::steady_clock::now();
    for (; s < end; s += 100) {
      world.advance(std::min(100L, end - s));  // as runUntil does between its checks
      contactSum += static_cast<double>(world.contactCount()), ++contactSamples;
    }
    s = end;
    chunkWall[which] += std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
    chunkSteps[which] += end - begin;
    if (o.ceiling && which == 1) {
      const double k0 = bench::now(), kc0 = cpuSeconds();
      ceilingOne += bench::timedParallel(ceilingKernel, ceilingUnits, 1, sink);
      ceilingT += bench::timedParallel(ceilingKernel, ceilingUnits, o.threads, sink);
      lineTrips.push_back(bench::lineRoundTripNs(20000));
      ceilingWall += bench::now() - k0, ceilingCpu += cpuSeconds() - kc0;
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() - ceilingWall;
  const double cpu = cpuSeconds() - cpu0 - ceilingCpu;

  std::vector<Eigen::Vector3d> x(world.sphereCount());
  for (std::size_t s = 0; s < x.size(); ++s) x[s] = world.spherePosition(s);
  const HeapSummary mine = summarise(x);
  // Two runs with the same digest computed the same state to the last bit (a change meant to keep
  // the results can show it here).
  const std::uint64_t digest = world.stateHash();
  std::string theirs = "null";
  if (!o.compareDump.empty()) {
    std::vector<Eigen::Vector3d> y;
    for (const auto& s : bench::readLiggghtsDump(o.compareDump)) y.push_back(s.position);
    theirs = summaryJson(summarise(y));
  }
  const dem::Profile& p = world.profile();
  const double n = static_cast<double>(world.sphereCount());
  const double rate = n * static_cast<double>(steps) / wall;
  std::string interleaved = "null";
  if (o.interleave > 0) {
    const double rate1 = n * static_cast<double>(chunkSteps[0]) / chunkWall[0];
    const double rateT = n * static_cast<double>(chunkSteps[1]) / chunkWall[1];
    // The ceiling: T threads did T times the 1-thread work.
    const double ceiling = o.ceiling ? o.threads * ceilingOne / ceilingT : 0;
    char ceilingJson[200] = "null";
    if (o.ceiling) {
      std::sort(lineTrips.begin(), lineTrips.end());
      std::snprintf(ceilingJson, sizeof ceilingJson,
                    "{\"fp_speedup\": %.3f, \"lift_of_ceiling\": %.3f, \"line_round_trip_ns\": [%.0f, %.0f, %.0f]}",
                    ceiling, rateT / rate1 / ceiling, lineTrips.front(), lineTrips[lineTrips.size() / 2],
                    lineTrips.back());
    }
    char buffer[800];
    std::snprintf(buffer, sizeof buffer,
                  "{\"chunk_steps\": %ld, \"threads\": [1, %d], \"steps\": [%ld, %ld], \"wall_s\": [%.3f, %.3f], "
                  "\"sphere_steps_per_s\": [%.4e, %.4e], \"speedup\": %.3f, \"host_ceiling\": %s}",
                  o.interleave, o.threads, chunkSteps[0], chunkSteps[1], chunkWall[0], chunkWall[1], rate1, rateT,
                  rateT / rate1, ceilingJson);
    interleaved = buffer;
  }
  auto perStep = [&p](std::int64_t total) { return static_cast<double>(total) / static_cast<double>(p.steps); };
  if (o.json) {
    std::printf(
        "{\"case\": \"%s\", \"tangential\": \"%s\", \"threads\": %d, \"spheres\": %zu, \"bodies\": %zu, "
        "\"time_step_s\": %.6e, \"steps\": %ld, "
        "\"wall_s\": %.3f, \"cpu_s\": %.3f, "
        "\"sphere_steps_per_s\": %.4e, \"profile_s\": {\"integrate\": %.3f, \"neighbours\": %.3f, \"contacts\": %.3f, "
        "\"gather\": %.3f}, "
        "\"list_rebuilds\": %lld, \"contacts_per_sphere\": %.3f, \"per_step\": {\"listed_pairs\": %.0f, "
        "\"pair_contacts\": %.0f, \"wall_contacts\": %.0f}, \"pose_fit_rms_m\": %.2e, \"state_digest\": \"%016llx\", "
        "\"interleaved\": %s, \"repose_heap\": %s, \"liggghts_heap\": %s}\n",
        o.caseName.c_str(), o.tangential.c_str(), o.threads, world.sphereCount(), world.bodyCount(), dt, steps, wall,
        cpu, rate, p.integrate, p.neighbours, p.contacts, p.gather, static_cast<long long>(p.listRebuilds),
        contactSum / contactSamples / n, perStep(p.pairsListed), perStep(p.pairContacts), perStep(p.wallContacts),
        worstFit, static_cast<unsigned long long>(digest), interleaved.c_str(), summaryJson(mine).c_str(),
        theirs.c_str());
  } else {
    std::printf("case %s, %d thread(s): %zu spheres in %zu bodies, dt %.4e s, %ld steps\n", o.caseName.c_str(),
                o.threads, world.sphereCount(), world.bodyCount(), dt, steps);
    std::printf("wall %.3f s, cpu %.3f s, %.4e sphere-steps/s\n", wall, cpu, rate);
    std::printf(
        "stages [s]: integrate %.3f, neighbours %.3f (%lld rebuilds), contacts %.3f, gather %.3f; %.2f "
        "contacts/sphere\n",
        p.integrate, p.neighbours, static_cast<long long>(p.listRebuilds), p.contacts, p.gather,
        contactSum / contactSamples / n);
    if (o.interleave > 0) std::printf("interleaved %s\n", interleaved.c_str());
    std::printf("heap repose   %s\nheap liggghts %s\nstate digest %016llx\n", summaryJson(mine).c_str(), theirs.c_str(),
                static_cast<unsigned long long>(digest));
  }
  // The ceiling kernel's results only keep it from being optimised away.
  if (sink == 42.0) std::fprintf(stderr, "\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return bench::guardedMain("bench_heap_lift", [&] { return run(parse(argc, argv)); });
}
