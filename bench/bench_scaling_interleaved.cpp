// The scaling benchmark's sizes in the same minutes: bench_dem_scaling runs each N alone for a
// second, so on a shared host the sizes it compares see different neighbours, clocks and cache
// shares (docs/PERFORMANCE.md "Scaling": the 1-thread 32k rate moved by a factor of two between
// runs minutes apart). Here the lattices of moving_lattice.h at every size live side by side and
// take turns: each round times one chunk of steps per size (about --chunk-ms, after a short
// untimed warm-up that brings the size's data back into the caches). The printed ratio, a size's
// rate over all rounds against the first size's over the same rounds (1 = linear), is then what
// the code does at that size with the host's minute-to-minute changes shared by both; the spread
// of the same ratio round by round is what remains of the host.
//
//   bench_scaling_interleaved [--sizes 2000,8000,32000] [--threads 1] [--shuffled] [--rounds 40]
//                             [--chunk-ms 20] [--json]
//
// Plain argument parsing: this is a benchmark driver, not a repose subcommand.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "driver_main.h"
#include "moving_lattice.h"
#include "repose/dem/world.h"
#include "spread.h"

using namespace repose;

namespace {

struct Options {
  std::vector<int> sizes{2000, 8000, 32000};
  int threads = 1;
  bool shuffled = false;
  int rounds = 40;
  double chunkMs = 20;
  bool json = false;
};

// The whole text as a number, or an error naming the option and the text.
template <class T>
T number(const std::string& option, const std::string& text) {
  std::size_t used = 0;
  T value{};
  try {
    if constexpr (std::is_same_v<T, int>)
      value = std::stoi(text, &used);
    else
      value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) throw std::invalid_argument(option + ": '" + text + "' is not a number");
  return value;
}

std::vector<int> parseSizes(const std::string& list) {
  std::vector<int> sizes;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    const int n = number<int>("--sizes", item);
    if (n < 10) throw std::invalid_argument("--sizes: " + item + " spheres is too few (at least 10, one column)");
    sizes.push_back(n);
  }
  if (sizes.size() < 2) throw std::invalid_argument("--sizes needs at least two counts, got '" + list + "'");
  return sizes;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    if (a == "--sizes")
      o.sizes = parseSizes(value());
    else if (a == "--threads")
      o.threads = number<int>(a, value());
    else if (a == "--shuffled")
      o.shuffled = true;
    else if (a == "--rounds")
      o.rounds = number<int>(a, value());
    else if (a == "--chunk-ms")
      o.chunkMs = number<double>(a, value());
    else if (a == "--json")
      o.json = true;
    else
      throw std::invalid_argument("unknown option '" + a + "'");
  }
  if (o.threads < 1) throw std::invalid_argument("--threads must be >= 1, got " + std::to_string(o.threads));
  if (o.rounds < 1) throw std::invalid_argument("--rounds must be >= 1, got " + std::to_string(o.rounds));
  if (!(o.chunkMs > 0)) throw std::invalid_argument("--chunk-ms must be > 0");
  return o;
}

double seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// Steps of a chunk: a multiple of 10 (World::advance's batches between runUntil's checks, as in
// bench_dem_scaling) lasting about chunkMs at the rate of a first, untimed chunk.
std::int64_t chunkSteps(dem::World& world, double chunkMs) {
  const auto t0 = std::chrono::steady_clock::now();
  world.advance(20);
  const double perStep = seconds(t0, std::chrono::steady_clock::now()) / 20;
  const auto steps = std::llround(1e-3 * chunkMs / std::max(perStep, 1e-9) / 10) * 10;
  return std::max<std::int64_t>(10, steps);
}

int run(const Options& o) {
  struct Size {
    int spheres = 0;
    std::unique_ptr<dem::World> world;
    std::int64_t steps = 0;               ///< per chunk
    std::vector<double> rate;             ///< sphere-steps/s per round
    double sphereSteps = 0, seconds = 0;  ///< over all rounds
  };
  std::vector<Size> sizes;
  for (const int n : o.sizes) {
    Size s;
    s.spheres = n;
    s.world = std::make_unique<dem::World>(bench::movingLattice(n, o.threads, o.shuffled));
    s.steps = chunkSteps(*s.world, o.chunkMs);
    sizes.push_back(std::move(s));
  }
  constexpr std::int64_t warmUpSteps = 2;
  for (int r = 0; r < o.rounds; ++r) {
    // The starting size turns with the round, so that no size always follows the largest one.
    for (std::size_t k = 0; k < sizes.size(); ++k) {
      Size& s = sizes[(k + static_cast<std::size_t>(r)) % sizes.size()];
      s.world->advance(warmUpSteps);
      const auto t0 = std::chrono::steady_clock::now();
      s.world->advance(s.steps);
      const double t = seconds(t0, std::chrono::steady_clock::now());
      const double work = static_cast<double>(s.steps) * static_cast<double>(s.world->sphereCount());
      s.rate.push_back(work / t);
      s.sphereSteps += work;
      s.seconds += t;
    }
  }
  // The rate over all rounds carries each size's list rebuilds in proportion (a chunk of the largest
  // size may hold none or one); the per-round ratios give the spread that the host leaves.
  const char* order = o.shuffled ? "shuffled" : "lattice";
  const double firstRate = sizes.front().sphereSteps / sizes.front().seconds;
  if (o.json) {
    std::printf("{\"threads\": %d, \"order\": \"%s\", \"rounds\": %d, \"sizes\": [", o.threads, order, o.rounds);
  } else {
    std::printf(
        "%d thread(s), %s order, %d rounds of interleaved chunks; the ratio is the rate over the %d-sphere "
        "rate in the same rounds (1 = linear)\n%8s %6s %9s %8s %26s\n",
        o.threads, order, o.rounds, o.sizes.front(), "spheres", "steps", "M s-st/s", "ratio",
        "per round: min / median / max");
  }
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    const Size& s = sizes[k];
    std::vector<double> perRound(s.rate.size());
    for (std::size_t r = 0; r < perRound.size(); ++r) perRound[r] = s.rate[r] / sizes.front().rate[r];
    const bench::Spread spread = bench::spreadOf(perRound);
    const double rate = s.sphereSteps / s.seconds;
    if (o.json) {
      std::printf(
          "%s{\"spheres\": %d, \"chunk_steps\": %lld, \"sphere_steps_per_s\": %.4g, \"ratio\": %.4g, "
          "\"ratio_per_round\": {\"min\": %.4g, \"median\": %.4g, \"max\": %.4g}}",
          k ? ", " : "", s.spheres, static_cast<long long>(s.steps), rate, rate / firstRate, spread.min, spread.median,
          spread.max);
    } else {
      std::printf("%8d %6lld %9.2f %8.3f %10.3f / %5.3f / %5.3f\n", s.spheres, static_cast<long long>(s.steps),
                  1e-6 * rate, rate / firstRate, spread.min, spread.median, spread.max);
    }
  }
  if (o.json) std::printf("]}\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return bench::guardedMain("bench_scaling_interleaved", [&] { return run(parse(argc, argv)); });
}
