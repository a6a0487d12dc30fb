#include <benchmark/benchmark.h>

#include "repose/image/heap_profile.h"
#include "repose/image/synthetic_heap.h"

using namespace repose;

// The heap-profile pipeline (measureHeap, default options) on synthetic photos: a 12-MP photo
// (4000 × 3000) with a plate band, noise 5 and 1 px blur, and smaller sizes for the scaling.
// The photo is decoded once outside the loop: this times the measurement, not the JPEG decoder.
static void BM_MeasureHeap(benchmark::State& state) {
  image::SyntheticHeapOptions o;
  o.width = static_cast<int>(state.range(0));
  o.height = static_cast<int>(state.range(1));
  o.leftDeg = 27, o.rightDeg = 31;
  o.plateLevel = 120, o.noiseSigma = 5, o.blurSigmaPx = 1;
  const cv::Mat photo = image::drawSyntheticHeap(o).image;
  for (auto _ : state) benchmark::DoNotOptimize(image::measureHeap(photo).leftDeg);
  state.counters["megapixels"] = o.width * double(o.height) / 1e6;
}
BENCHMARK(BM_MeasureHeap)->Args({640, 480})->Args({1920, 1080})->Args({4000, 3000})->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
