#include <cmath>
#include <stdexcept>

#include <doctest/doctest.h>
#include <opencv2/core.hpp>

#include "repose/image/heap_profile.h"
#include "repose/image/synthetic_heap.h"

using namespace repose;

// The pipeline against synthetic photos with exactly known side angles (synthetic_heap.h).
namespace {

image::HeapMeasurement measureSynthetic(const image::SyntheticHeapOptions& o, const image::MeasureOptions& m = {}) {
  const auto heap = image::drawSyntheticHeap(o);
  return image::measureHeap(heap.image, m);
}

void checkAngles(const image::SyntheticHeapOptions& o, double tolDeg, const image::MeasureOptions& m = {}) {
  const auto r = measureSynthetic(o, m);
  INFO("left " << o.leftDeg << " measured " << r.leftDeg << ", right " << o.rightDeg << " measured " << r.rightDeg);
  CHECK(std::abs(r.leftDeg - o.leftDeg) <= tolDeg);
  CHECK(std::abs(r.rightDeg - o.rightDeg) <= tolDeg);
  CHECK(r.meanDeg == doctest::Approx((r.leftDeg + r.rightDeg) / 2));
}

// A 1024 × 768 photo with the given side angles; the tests add one disturbance each.
image::SyntheticHeapOptions photo(double leftDeg, double rightDeg) {
  image::SyntheticHeapOptions o;
  o.width = 1024, o.height = 768;
  o.leftDeg = leftDeg, o.rightDeg = rightDeg;
  return o;
}

}  // namespace

TEST_CASE("heap pipeline: clean synthetic heaps 10-50 deg with unequal sides within 0.2 deg") {
  const double pairs[][2] = {{10, 14}, {20, 27}, {30, 24}, {38, 45}, {50, 42}};
  for (const auto& p : pairs) {
    image::SyntheticHeapOptions o;
    o.width = 800, o.height = 600;
    o.leftDeg = p[0], o.rightDeg = p[1];
    checkAngles(o, 0.2);
  }
}

TEST_CASE("heap pipeline: noise and blur within 0.5 deg") {
  auto o = photo(22, 31);
  o.noiseSigma = 12, o.blurSigmaPx = 1.5;
  checkAngles(o, 0.5);
}

TEST_CASE("heap pipeline: lighting gradient within 0.5 deg") {
  auto o = photo(35, 28);
  o.lightingGradient = 0.4;
  checkAngles(o, 0.5);
}

TEST_CASE("heap pipeline: visible plate band (dark and mid-gray) within 0.5 deg, plate found") {
  for (double plate : {40.0, 130.0, 240.0}) {
    auto o = photo(26, 33);
    o.plateLevel = plate;
    const auto heap = image::drawSyntheticHeap(o);
    const auto r = image::measureHeap(heap.image);
    INFO("plate " << plate << " left " << r.leftDeg << " right " << r.rightDeg << " base " << r.baseY);
    CHECK(std::abs(r.leftDeg - o.leftDeg) <= 0.5);
    CHECK(std::abs(r.rightDeg - o.rightDeg) <= 0.5);
    CHECK(r.plateFound);
    CHECK(std::abs(r.baseY - (heap.baseY + 0.5)) <= 2);
  }
}

TEST_CASE("heap pipeline: holes inside the heap within 0.5 deg") {
  auto o = photo(30, 36);
  o.holes = 12;
  checkAngles(o, 0.5);
}

TEST_CASE("heap pipeline: stray seeds beside the heap are ignored, within 0.5 deg") {
  auto o = photo(40, 33);
  o.plateLevel = 150;
  const cv::Mat without = image::drawSyntheticHeap(o).image;
  o.straySeeds = 6;
  // The seeds are really there: dark blobs on the base line beside the heap.
  CHECK(cv::norm(image::drawSyntheticHeap(o).image, without, cv::NORM_L1) > 6 * 100 * 100);
  checkAngles(o, 0.5);
}

TEST_CASE("heap pipeline: every disturbance at once within 0.5 deg") {
  auto o = photo(30, 24);
  o.noiseSigma = 10, o.blurSigmaPx = 1.2, o.lightingGradient = 0.3, o.plateLevel = 120;
  o.holes = 8, o.straySeeds = 5, o.textureAmplitude = 15;
  checkAngles(o, 0.5);
}

TEST_CASE("heap pipeline: textured background within 0.5 deg") {
  auto o = photo(18, 24);
  o.textureAmplitude = 25;
  checkAngles(o, 0.5);
}

TEST_CASE("heap pipeline: light heap on dark background within 0.2 deg, polarity detected") {
  image::SyntheticHeapOptions o;
  o.width = 800, o.height = 600;
  o.leftDeg = 32, o.rightDeg = 27;
  o.darkHeap = false;
  const auto r = measureSynthetic(o);
  CHECK_FALSE(r.darkHeap);
  CHECK(std::abs(r.leftDeg - o.leftDeg) <= 0.2);
  CHECK(std::abs(r.rightDeg - o.rightDeg) <= 0.2);
  o.darkHeap = true;
  CHECK(measureSynthetic(o).darkHeap);
}

TEST_CASE("heap pipeline: image sizes 640x480 and 4000x3000 within 0.2 deg") {
  for (auto size : {cv::Size(640, 480), cv::Size(4000, 3000)}) {
    image::SyntheticHeapOptions o;
    o.width = size.width, o.height = size.height;
    o.leftDeg = 27.5, o.rightDeg = 33.3;
    checkAngles(o, 0.2);
  }
}
