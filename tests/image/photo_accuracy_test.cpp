#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "repose/image/heap_profile.h"
#include "repose/image/heap_stages.h"
#include "repose/image/synthetic_heap.h"

using namespace repose;

// How precise one photo's angle is: the default pipeline on 24 photo-like synthetic heaps of
// exactly known flank angles, 12 with a sharp apex and 12 with a rounded cap and toe, each with
// seeds on its outline (three seed sizes), textures, a steel plate or none, shadow, stray seeds,
// lighting gradient, noise, blur and JPEG compression. docs/IMAGE.md ("How precise is one
// photo's angle?") has the per-photo table this test prints (run it with -s) and the survey of
// 36 windows over 384 such photos that chose the default window.
namespace {

struct SetPhoto {
  image::SyntheticHeapOptions options;
  bool rounded = false;
};

std::vector<SetPhoto> photoSet() {
  const double angles[][2] = {{19.4, 19.7}, {22.2, 22.6}, {15, 17}, {28, 25}, {34, 30}, {25, 28},
                              {38, 35},     {18, 22},     {31, 31}, {24, 21}, {41, 37}, {27, 30}};
  std::vector<SetPhoto> set;
  for (const bool rounded : {false, true})
    for (int i = 0; i < 12; ++i) {
      image::SyntheticHeapOptions o;
      o.width = 1024, o.height = 768;
      o.leftDeg = angles[i][0], o.rightDeg = angles[i][1];
      o.seed = static_cast<std::uint32_t>(100 + i + (rounded ? 1000 : 0));
      // Seeds 5, 10 and 15 % of the height of a heap that spans 75 % of the width.
      const double cotSum = 1 / std::tan(o.leftDeg * M_PI / 180) + 1 / std::tan(o.rightDeg * M_PI / 180);
      const double heapPx = std::min(0.65 * o.height, 0.75 * o.width / cotSum);
      o.seedOutline = true;
      o.seedLengthPx = (0.05 + 0.05 * (i % 3)) * heapPx;
      o.textureAmplitude = 8.0 * (i % 4);
      o.textureGrainPx = i % 2 ? 4 : 24;
      o.plateLevel = i % 3 == 2 ? -1 : 110 + 10 * (i % 4);
      o.plateStreaks = o.plateLevel >= 0 ? 10 : 0;
      o.shadowOffsetPx = i % 2 ? 18 : 0;
      o.straySeeds = i % 3 == 1 ? 4 : 0;
      o.lightingGradient = 0.1 + 0.05 * (i % 4);
      o.noiseSigma = 3, o.blurSigmaPx = 1, o.jpegQuality = 88;
      o.darkHeap = i % 6 != 5;
      if (rounded) {
        o.capFraction = 0.2 + 0.1 * (i % 3);
        o.toeFraction = 0.05 + 0.05 * ((i / 3) % 3);
      }
      set.push_back({o, rounded});
    }
  return set;
}

struct Measured {
  const SetPhoto* photo;
  image::HeapMeasurement m;
  double leftError, rightError, meanError;  // measured − true [deg]
};

const std::vector<Measured>& measuredSet() {
  static const std::vector<Measured> all = [] {
    static const auto set = photoSet();
    std::vector<Measured> out;
    for (const auto& p : set) {
      const auto m = image::measureHeap(image::drawSyntheticHeap(p.options).image);
      const double l = p.options.leftDeg, r = p.options.rightDeg;
      out.push_back({&p, m, m.leftDeg - l, m.rightDeg - r, m.meanDeg - (l + r) / 2});
    }
    return out;
  }();
  return all;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

TEST_CASE("photo-like synthetic heaps: the default window measures the mean angle to 0.2 deg median, 0.6 deg worst") {
  std::vector<double> sharp, rounded, all;
  std::string table = "\nphoto shape   left  right seed/H  err L  err R  err mean  SE mean\n";
  int index = 0;
  for (const auto& r : measuredSet()) {
    const auto& o = r.photo->options;
    (r.photo->rounded ? rounded : sharp).push_back(std::abs(r.meanError));
    all.push_back(std::abs(r.meanError));
    char line[160];
    std::snprintf(line, sizeof line, "%5d %-7s %5.1f %5.1f %6.2f %+6.2f %+6.2f %+9.2f %8.2f\n", ++index,
                  r.photo->rounded ? "rounded" : "sharp", o.leftDeg, o.rightDeg, o.seedLengthPx / r.m.heightPx,
                  r.leftError, r.rightError, r.meanError, r.m.meanSeDeg);
    table += line;
  }
  MESSAGE(table);
  // Measured: median 0.07, worst 0.50 (sharp 0.38, rounded 0.50).
  CHECK(median(all) <= 0.2);
  CHECK(*std::max_element(all.begin(), all.end()) <= 0.6);
  CHECK(*std::max_element(sharp.begin(), sharp.end()) <= 0.6);
  CHECK(*std::max_element(rounded.begin(), rounded.end()) <= 0.6);
}

TEST_CASE("photo-like synthetic heaps: the default window beats the former 0.1-0.6 on the same boundaries") {
  // The boundaries do not depend on the window; only the crop and the fit do.
  double ssDefault = 0, ssFormer = 0;
  for (const auto& r : measuredSet()) {
    const double truth = (r.photo->options.leftDeg + r.photo->options.rightDeg) / 2;
    const auto side = [&](const std::vector<cv::Point2d>& b) {
      return image::fitSide(image::cropToFitWindow(b, r.m.baseY, r.m.apexY, 0.1, 0.6), image::FitMethod::leastSquares)
          .angleDeg;
    };
    const double former = (side(r.m.leftBoundary) + side(r.m.rightBoundary)) / 2 - truth;
    ssDefault += r.meanError * r.meanError;
    ssFormer += former * former;
  }
  const double n = static_cast<double>(measuredSet().size());
  MESSAGE("RMS error of the mean angle: default window " << std::sqrt(ssDefault / n) << " deg, 0.1-0.6 "
                                                         << std::sqrt(ssFormer / n) << " deg");
  CHECK(std::sqrt(ssDefault / n) < std::sqrt(ssFormer / n));
}

TEST_CASE("photo-like synthetic heaps: each side's standard error covers its true error") {
  int within1 = 0, within2 = 0, sides = 0;
  for (const auto& r : measuredSet())
    for (const auto& [error, fit] : {std::pair{r.leftError, r.m.left}, std::pair{r.rightError, r.m.right}}) {
      ++sides;
      CHECK(fit.angleSeDeg > 0);
      within1 += std::abs(error) <= fit.angleSeDeg;
      within2 += std::abs(error) <= 1.96 * fit.angleSeDeg;
    }
  MESSAGE(within1 << " of " << sides << " sides within 1 SE, " << within2 << " within 1.96 SE");
  // A normal error would put 68 % within 1 SE and 95 % within 1.96 SE.
  CHECK(within2 >= 0.85 * sides);
  CHECK(within1 <= 0.9 * sides);  // not so wide that it says nothing
}
