// What this host gives two threads, whatever the code: each of a few kernels with no shared data
// (a thread works on its own copy, bench/host_ceiling.h) runs on one thread, then on two at once,
// in alternation, and the program prints the aggregate speedup 2 T1 / T2 per kernel (2.0 = two
// full cores). A solver's 2-thread speedup on the same host in the same minutes cannot exceed
// what these kernels reach; docs/PERFORMANCE.md compares the heap lift's with them.
//
//   bench_host_ceiling [--rounds 15] [--slice-ms 300] [--json]
//
// Kernels: alu (the core's clock), fp (contact-law-like arithmetic in L1), memory (bandwidth).
// Then, once per round, the round trip of one cache line between the two threads (line): what
// any data shared at a block boundary costs. On a VM it moves with where the host puts the vCPUs.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include <omp.h>

#include "host_ceiling.h"
#include "spread.h"

namespace {

int usage(const char* why) {
  std::fprintf(stderr,
               "bench_host_ceiling: error: %s\nusage: bench_host_ceiling [--rounds N] [--slice-ms MS] [--json]\n", why);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  int rounds = 15;
  double sliceMs = 300;
  bool json = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--json") {
      json = true;
    } else if ((arg == "--rounds" || arg == "--slice-ms") && i + 1 < argc) {
      char* end = nullptr;
      const double value = std::strtod(argv[++i], &end);
      if (*end != '\0' || !(value >= 1)) return usage((arg + " needs a number >= 1, got '" + argv[i] + "'").c_str());
      if (arg == "--rounds") rounds = static_cast<int>(value);
      if (arg == "--slice-ms") sliceMs = value;
    } else {
      return usage(("unknown argument '" + arg + "'").c_str());
    }
  }
  if (omp_get_num_procs() < 2) return usage("needs at least 2 processors");

  std::vector<bench::Stream> streams(2);
  struct Kernel {
    const char* name;
    std::function<double(std::int64_t, int)> run;
  };
  const std::vector<Kernel> kernels = {
      {"alu", [](std::int64_t u, int) { return bench::aluKernel(u); }},
      {"fp", [](std::int64_t u, int) { return bench::fpKernel(u); }},
      {"memory",
       [&streams](std::int64_t u, int t) { return bench::memoryKernel(u, streams[static_cast<std::size_t>(t)]); }},
  };
  double sink = 0;
  if (!json)
    std::printf("%-8s %10s %10s %10s   (2 T1 / T2 over %d rounds; 2.00 = two full cores)\n", "kernel", "median", "min",
                "max", rounds);
  std::string rows;
  for (const Kernel& k : kernels) {
    const std::int64_t units = bench::unitsFor(k.run, sliceMs / 1000, sink);
    std::vector<double> speedup;
    for (int r = 0; r < rounds; ++r) {
      const double one = bench::timedParallel(k.run, units, 1, sink);
      const double two = bench::timedParallel(k.run, units, 2, sink);
      speedup.push_back(2 * one / two);
    }
    const bench::Spread s = bench::spreadOf(speedup);
    if (json) {
      char row[200];
      std::snprintf(row, sizeof row, "%s\"%s\": {\"median\": %.3f, \"min\": %.3f, \"max\": %.3f}",
                    rows.empty() ? "" : ", ", k.name, s.median, s.min, s.max);
      rows += row;
    } else {
      std::printf("%-8s %10.2f %10.2f %10.2f\n", k.name, s.median, s.min, s.max);
    }
  }
  std::vector<double> trip;
  for (int r = 0; r < rounds; ++r) trip.push_back(bench::lineRoundTripNs(100000));
  const bench::Spread t = bench::spreadOf(trip);
  if (json)
    std::printf(
        "{\"rounds\": %d, \"slice_ms\": %g, \"speedup_2_threads\": {%s}, "
        "\"line_round_trip_ns\": {\"median\": %.1f, \"min\": %.1f, \"max\": %.1f}}\n",
        rounds, sliceMs, rows.c_str(), t.median, t.min, t.max);
  else
    std::printf("%-8s %10.0f %10.0f %10.0f   (ns per round trip of one cache line between the threads)\n", "line",
                t.median, t.min, t.max);
  // The sink keeps the kernels' results alive; printing it where nobody looks costs nothing.
  if (sink == 42.0) std::fprintf(stderr, "\n");
  return 0;
}
