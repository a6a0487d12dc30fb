// Kernels that share no data between threads, to measure what the host gives two threads of any
// code, and the round trip of the one line that two threads do share (bench_host_ceiling,
// bench_heap_lift --ceiling; docs/PERFORMANCE.md).
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include <omp.h>

namespace bench {

inline double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Each kernel does `units` units of work on thread-private data and returns a value that depends
// on all of it, so the compiler cannot drop any.
/// A dependent integer multiply–add chain: the core's clock and nothing else.
inline double aluKernel(std::int64_t units) {
  std::uint64_t x = 88172645463325252ULL;
  for (std::int64_t i = 0; i < units * 1024; ++i) x = x * 6364136223846793005ULL + 1442695040888963407ULL;
  return static_cast<double>(x >> 11);
}

/// Independent double-precision work with a square root and a division per element on a 4 kB
/// array (in L1): the kind of arithmetic a contact law does.
inline double fpKernel(std::int64_t units) {
  constexpr int n = 512;
  std::vector<double> a(n), b(n);
  for (int i = 0; i < n; ++i) a[i] = 1.0 + 1e-3 * i, b[i] = 2.0 - 1e-3 * i;
  double sum = 0;
  for (std::int64_t u = 0; u < units; ++u) {
    for (int i = 0; i < n; ++i) {
      const double s = std::sqrt(a[i] * b[i]);
      const double f = (s * a[i] + b[i]) / (1.0 + s);
      sum += f;
      a[i] = 0.5 * (a[i] + f * 1e-9 + 1.0);
    }
  }
  return sum;
}

/// A thread's array for the memory kernel: 64 MiB, far beyond any cache.
struct Stream {
  std::vector<double> data = std::vector<double>(std::size_t{8} << 20, 1.0);
};

/// A sum over the stream: main-memory bandwidth.
inline double memoryKernel(std::int64_t units, const Stream& s) {
  double sum = 0;
  const std::size_t n = s.data.size();
  const double* p = s.data.data();
  for (std::int64_t u = 0; u < units; ++u) {
    double acc[4] = {0, 0, 0, 0};
    for (std::size_t i = 0; i < n; i += 4) {
      acc[0] += p[i], acc[1] += p[i + 1], acc[2] += p[i + 2], acc[3] += p[i + 3];
    }
    sum += acc[0] + acc[1] + acc[2] + acc[3];
  }
  return sum;
}

/// Seconds for every one of `threads` threads to run `kernel(units, thread)` at the same time;
/// the kernels' results are added to `sink`.
inline double timedParallel(const std::function<double(std::int64_t, int)>& kernel, std::int64_t units, int threads,
                            double& sink) {
  double t0 = 0, t1 = 0, total = 0;
#pragma omp parallel num_threads(threads) reduction(+ : total)
  {
#pragma omp barrier
#pragma omp master
    t0 = now();
    total += kernel(units, omp_get_thread_num());
#pragma omp barrier
#pragma omp master
    t1 = now();
  }
  sink += total;
  return t1 - t0;
}

/// Nanoseconds per round trip of one cache line between two threads: each waits for the other's
/// store to an atomic and answers with its own, up to `trips` times or for about `maxSeconds`
/// (a host that runs both threads on one core takes a time slice per trip). What the line's
/// journey costs decides what a 2-thread solver pays at its blocks' boundary; the kernels above
/// share no data and do not see it. NaN if the runtime gives fewer than two threads.
inline double lineRoundTripNs(int trips, double maxSeconds = 0.05) {
  constexpr int stop = -1;
  alignas(64) std::atomic<int> line{0};
  double t0 = 0, t1 = 0;
  int done = 0;
#pragma omp parallel num_threads(2)
  {
    const bool pair = omp_get_num_threads() == 2;
#pragma omp barrier
    if (pair && omp_get_thread_num() == 0) {
      t0 = now();
      for (; done < trips; ++done) {
        if ((done & 255) == 255 && now() - t0 > maxSeconds) break;
        line.store(2 * done + 1, std::memory_order_release);
        while (line.load(std::memory_order_acquire) != 2 * done + 2) {
        }
      }
      t1 = now();
      line.store(stop, std::memory_order_release);
    } else if (pair) {
      for (int i = 0;; ++i) {
        int seen = 0;
        while ((seen = line.load(std::memory_order_acquire)) != 2 * i + 1 && seen != stop) {
        }
        if (seen == stop) break;
        line.store(2 * i + 2, std::memory_order_release);
      }
    }
  }
  return done > 0 ? (t1 - t0) / done * 1e9 : std::nan("");
}

/// Units of `kernel` that take about `seconds` on one thread.
inline std::int64_t unitsFor(const std::function<double(std::int64_t, int)>& kernel, double seconds, double& sink) {
  std::int64_t units = 1;
  while (timedParallel(kernel, units, 1, sink) < 0.02) units *= 2;
  const double t = timedParallel(kernel, units, 1, sink);
  return std::max<std::int64_t>(1, static_cast<std::int64_t>(static_cast<double>(units) * seconds / t));
}

}  // namespace bench
