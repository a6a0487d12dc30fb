#include <cmath>
#include <stdexcept>

#include <doctest/doctest.h>
#include <opencv2/imgproc.hpp>

#include "repose/image/synthetic_heap.h"

using namespace repose;

TEST_CASE("synthetic heap: drawn area equals the exact triangle area") {
  image::SyntheticHeapOptions o;
  o.width = 640, o.height = 480;
  o.leftDeg = 23, o.rightDeg = 41;
  const auto h = image::drawSyntheticHeap(o);
  cv::Mat red;
  cv::extractChannel(h.image, red, 2);
  // Coverage per pixel from the red channel: background 205, heap 55 (tint 1.0 on red).
  cv::Mat cover;
  red.convertTo(cover, CV_64F, -1.0 / 150, 205.0 / 150);
  const double height = h.baseY - h.apexY;
  const double area =
      0.5 * height * height * (1 / std::tan(o.leftDeg * M_PI / 180) + 1 / std::tan(o.rightDeg * M_PI / 180));
  // 8-bit rounding: ±0.5/150 per edge pixel, a few hundred edge pixels.
  CHECK(cv::sum(cover)[0] == doctest::Approx(area).epsilon(0.002));
  CHECK(h.leftDeg == 23);
  CHECK(h.rightDeg == 41);
}

TEST_CASE("synthetic heap: same seed same image, options checked") {
  image::SyntheticHeapOptions o;
  o.width = 320, o.height = 240;
  o.noiseSigma = 10, o.holes = 3, o.straySeeds = 2, o.textureAmplitude = 10;
  const auto a = image::drawSyntheticHeap(o), b = image::drawSyntheticHeap(o);
  CHECK(cv::norm(a.image, b.image, cv::NORM_INF) == 0);
  o.seed = 2;
  CHECK(cv::norm(a.image, image::drawSyntheticHeap(o).image, cv::NORM_INF) > 0);
  o.leftDeg = 85;
  CHECK_THROWS_AS(image::drawSyntheticHeap(o), std::invalid_argument);
  o.leftDeg = 30, o.width = 10;
  CHECK_THROWS_AS(image::drawSyntheticHeap(o), std::invalid_argument);
}

TEST_CASE("synthetic heap: a rounded cap and toe have the area of their parabolas, straight flanks between") {
  image::SyntheticHeapOptions o;
  o.width = 800, o.height = 600;
  o.leftDeg = 27, o.rightDeg = 35;
  const auto sharp = image::drawSyntheticHeap(o);
  o.capFraction = 0.3, o.toeFraction = 0.1;
  const auto round = image::drawSyntheticHeap(o);
  const auto coverage = [](const cv::Mat& bgr) {
    cv::Mat red, cover;
    cv::extractChannel(bgr, red, 2);
    red.convertTo(cover, CV_64F, -1.0 / 150, 205.0 / 150);
    return cv::sum(cover)[0];
  };
  // Each side's cap holds cot·d²/3 instead of the triangle's cot·d²/2; its toe cot·(H·t − t²/3)
  // instead of the flank's cot·(H·t − t²/2). The rounded heap is drawn smaller, with its own
  // height H, so it is compared with the analytic triangle of that H.
  const double H = round.baseY - round.flankApexY, d = 0.3 * H, t = 0.1 * H;
  const double cot = 1 / std::tan(27 * M_PI / 180) + 1 / std::tan(35 * M_PI / 180);
  CHECK(coverage(round.image) == doctest::Approx(0.5 * H * H * cot + cot * (t * t - d * d) / 6).epsilon(0.002));
  CHECK(round.apexY == doctest::Approx(round.flankApexY + d / 2));
  CHECK(round.straightTopY == doctest::Approx(round.flankApexY + d));
  CHECK(round.straightBottomY == doctest::Approx(round.baseY - t));
  // Without a cap the truth is the triangle's.
  CHECK(sharp.apexY == sharp.flankApexY);
  CHECK(sharp.straightTopY == sharp.apexY);
  CHECK(sharp.straightBottomY == sharp.baseY);
}

TEST_CASE("synthetic heap: photo-like knobs are deterministic, change the picture and are checked") {
  image::SyntheticHeapOptions o;
  o.width = 480, o.height = 360;
  const cv::Mat plain = image::drawSyntheticHeap(o).image;
  o.seedOutline = true, o.seedLengthPx = 14, o.shadowOffsetPx = 12, o.plateLevel = 130, o.plateStreaks = 10;
  o.textureAmplitude = 12, o.textureGrainPx = 3, o.jpegQuality = 85, o.capFraction = 0.2, o.toeFraction = 0.1;
  const cv::Mat photo = image::drawSyntheticHeap(o).image;
  CHECK(cv::norm(photo, image::drawSyntheticHeap(o).image, cv::NORM_INF) == 0);
  CHECK(cv::norm(photo, plain, cv::NORM_L1) > 100.0 * o.width * o.height / 10);
  for (auto bad : {&image::SyntheticHeapOptions::capFraction, &image::SyntheticHeapOptions::toeFraction,
                   &image::SyntheticHeapOptions::shadowStrength}) {
    auto b = o;
    b.*bad = 1.0;
    CHECK_THROWS_AS(image::drawSyntheticHeap(b), std::invalid_argument);
  }
  auto b = o;
  b.jpegQuality = 101;
  CHECK_THROWS_AS(image::drawSyntheticHeap(b), std::invalid_argument);
  b = o;
  b.textureGrainPx = 0.5;
  CHECK_THROWS_AS(image::drawSyntheticHeap(b), std::invalid_argument);
}
