#include <benchmark/benchmark.h>

#include "repose/image/cone_heap.h"
#include "repose/image/render.h"

using namespace repose;

// One view of a heap of ~50,000 spheres at 2000 × 1500 px (issue 7: under 2 s per view).
// The heap: a filled 30° cone of 1 mm spheres, 49 mm high (about 170 mm across), at 8 px/mm, so
// that it fills most of the image width like a photo. Arguments: supersampling k, exact depth.
namespace {

const std::vector<image::Sphere>& benchHeap() {
  static const auto spheres = [] {
    image::ConeHeap h;
    h.heightM = 0.049;
    h.sphereRadiusM = 0.001;
    h.spacingM = 0.0015;
    h.filled = true;
    return image::coneHeapSpheres(h);
  }();
  return spheres;
}

void BM_RenderView(benchmark::State& state) {
  static image::HeapRenderer renderer;
  const auto& spheres = benchHeap();
  image::RenderOptions o;
  o.width = 2000, o.height = 1500, o.pxPerMm = 8;
  o.supersampling = static_cast<int>(state.range(0));
  o.exactDepth = state.range(1) != 0;
  renderer.render(spheres, o);  // allocate the framebuffers of this size outside the timing
  for (auto _ : state) {
    o.azimuthDeg += 45;  // a new view each time, as in a multi-view measurement
    benchmark::DoNotOptimize(renderer.render(spheres, o).data);
  }
  state.counters["spheres"] = static_cast<double>(spheres.size());
  state.SetLabel(renderer.description());
}
BENCHMARK(BM_RenderView)
    ->ArgNames({"k", "exact"})
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({3, 0})
    ->Args({2, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The same view through a perspective camera 600 mm from the axis at 40 mm height (no culling).
void BM_RenderPerspectiveView(benchmark::State& state) {
  static image::HeapRenderer renderer;
  const auto& spheres = benchHeap();
  image::RenderOptions o;
  o.width = 2000, o.height = 1500, o.pxPerMm = 8;
  o.projection = image::Projection::perspective;
  o.cameraDistanceMm = 600, o.cameraHeightMm = 40;
  renderer.render(spheres, o);
  for (auto _ : state) {
    o.azimuthDeg += 45;
    benchmark::DoNotOptimize(renderer.render(spheres, o).data);
  }
}
BENCHMARK(BM_RenderPerspectiveView)->Unit(benchmark::kMillisecond)->UseRealTime();

// Context creation and shader compilation: paid once per HeapRenderer.
void BM_CreateRenderer(benchmark::State& state) {
  for (auto _ : state) image::HeapRenderer r;
}
BENCHMARK(BM_CreateRenderer)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
