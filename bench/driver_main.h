// The main of the plain benchmark drivers (bench_heap_lift, bench_scaling_interleaved): a bad
// option or input is one line on stderr, named after the driver, and exit status 1.
#pragma once

#include <cstdio>
#include <exception>

namespace bench {

template <class Run>
int guardedMain(const char* driver, Run&& run) {
  try {
    return run();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", driver, e.what());
    return 1;
  }
}

}  // namespace bench
