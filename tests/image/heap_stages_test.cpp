#include <cmath>
#include <stdexcept>
#include <vector>

#include <doctest/doctest.h>
#include <opencv2/imgproc.hpp>

#include "repose/image/heap_stages.h"
#include "repose/image/synthetic_heap.h"

using namespace repose;

// Each pipeline stage on small hand-made images whose answer is known.

TEST_CASE("heap stage: Otsu binarisation and automatic polarity") {
  cv::Mat gray(100, 200, CV_8U, cv::Scalar(200));
  cv::rectangle(gray, cv::Rect(60, 50, 80, 50), cv::Scalar(40), cv::FILLED);  // dark block on the bottom
  cv::Mat bright;
  const double t = image::binarise(gray, {}, bright);
  CHECK(t >= 40);
  CHECK(t < 200);
  CHECK(bright.at<unsigned char>(10, 10) == 255);
  CHECK(bright.at<unsigned char>(70, 100) == 0);
  CHECK(image::heapIsDark(bright, image::Polarity::automatic));
  CHECK_FALSE(image::heapIsDark(~bright, image::Polarity::automatic));
  CHECK_FALSE(image::heapIsDark(bright, image::Polarity::lightHeap));
  image::MeasureOptions fixed;
  fixed.threshold = image::ThresholdMethod::fixed;
  fixed.fixedThreshold = 30;  // below both levels: everything is bright
  CHECK(image::binarise(gray, fixed, bright) == 30);
  CHECK(cv::countNonZero(bright) == gray.total());
}

TEST_CASE("heap stage: closing and hole filling fill enclosed holes, not bays open to the border") {
  cv::Mat mask = cv::Mat::zeros(100, 100, CV_8U);
  cv::rectangle(mask, cv::Rect(20, 20, 60, 80), cv::Scalar(255), cv::FILLED);
  cv::rectangle(mask, cv::Rect(40, 40, 10, 10), cv::Scalar(0), cv::FILLED);  // enclosed hole
  cv::rectangle(mask, cv::Rect(60, 70, 10, 30), cv::Scalar(0), cv::FILLED);  // bay open to the bottom edge
  cv::Mat filled;
  image::closeAndFillHoles(mask, 1, filled);
  CHECK(filled.at<unsigned char>(45, 45) == 255);
  CHECK(filled.at<unsigned char>(90, 65) == 0);
  CHECK(filled.at<unsigned char>(10, 10) == 0);
  // A 1-px gap in the heap's outline is bridged by a 3-px closing.
  cv::line(mask, {30, 60}, {30, 99}, cv::Scalar(0));
  image::closeAndFillHoles(mask, 3, filled);
  CHECK(filled.at<unsigned char>(80, 30) == 255);
  CHECK(image::defaultCloseKernelPx({4000, 3000}) == 15);
  CHECK(image::defaultCloseKernelPx({640, 480}) == 3);
}

TEST_CASE("heap stage: the heap is the largest region standing on the base") {
  cv::Mat mask = cv::Mat::zeros(200, 300, CV_8U);
  const std::vector<cv::Point> heap{{100, 150}, {150, 60}, {200, 150}};
  cv::fillConvexPoly(mask, heap, cv::Scalar(255));
  cv::rectangle(mask, cv::Rect(10, 140, 20, 11), cv::Scalar(255), cv::FILLED);  // seed on the base
  cv::rectangle(mask, cv::Rect(230, 20, 60, 60), cv::Scalar(255), cv::FILLED);  // bigger, floating clutter
  cv::rectangle(mask, cv::Rect(0, 151, 300, 49), cv::Scalar(255), cv::FILLED);  // plate band
  cv::Mat out;
  image::selectHeap(mask, 151, out);
  CHECK(out.at<unsigned char>(120, 150) == 255);
  CHECK(out.at<unsigned char>(145, 20) == 0);
  CHECK(out.at<unsigned char>(50, 260) == 0);
  CHECK(cv::countNonZero(out.rowRange(151, 200)) == 0);
  CHECK_THROWS_WITH_AS(image::selectHeap(cv::Mat::zeros(200, 300, CV_8U), 151, out),
                       "no heap found: no region stands on the base line at y=151", std::runtime_error);
}

namespace {

// The stages before the base line, run on a synthetic photo with the given plate gray level.
image::BaseLine baseLineOf(const image::SyntheticHeap& photo) {
  cv::Mat gray, bright, filled;
  image::toGray(photo.image, gray);
  image::binarise(gray, {}, bright);
  image::closeAndFillHoles(~bright, 3, filled);
  return image::findBaseLine(filled, gray);
}

}  // namespace

TEST_CASE("heap stage: base line at a plate edge, with and without plate contrast beside the heap") {
  image::SyntheticHeapOptions o;
  o.width = 640, o.height = 480;
  for (double plate : {-1.0, 40.0, 130.0}) {
    o.plateLevel = plate;
    const auto photo = image::drawSyntheticHeap(o);
    const auto base = baseLineOf(photo);
    INFO("plate gray level " << plate);
    CHECK(base.y == static_cast<int>(std::lround(photo.baseY)));
    CHECK(base.plateFound == (plate >= 0));
  }
}

TEST_CASE("heap stage: boundary crossing interpolated to sub-pixel accuracy") {
  // One row: background 200 up to x = 9, a pixel half covered (120 on a 40..200 scale), heap 40.
  cv::Mat gray(20, 30, CV_8U, cv::Scalar(200));
  gray.colRange(11, 20).setTo(40);
  gray.col(10).setTo(120);
  cv::Mat mask = cv::Mat::zeros(20, 30, CV_8U);
  mask.colRange(10, 20).setTo(255);  // the half-covered pixel binarised as heap
  // Threshold near the midpoint (121 on the gray scale, 134 on the heap-bright scale where the
  // background is 55, pixel 10 is 135 and the heap 215). The true edges: x = 10.0 (pixel 10 half
  // covered) and x = 19.5 (a hard edge between pixels 19 and 20).
  const auto b = image::extractBoundaries(mask, gray, 121, true);
  REQUIRE(b.left.size() == 20);
  CHECK(b.apexY == 0);
  CHECK(std::abs(b.left[5].x - 10) < 0.02);
  CHECK(std::abs(b.right[5].x - 19.5) < 0.01);
  // Without a global threshold (adaptive): the pixel edges of the mask.
  const auto edges = image::extractBoundaries(mask, gray, -1, true);
  CHECK(edges.left[5].x == 9.5);
  CHECK(edges.right[5].x == 19.5);
  const auto kept = image::cropToFitWindow(b.left, 20, 0, 0.1, 0.6);
  // Heights above the base at 19.5: rows 18 (1.5) … 7 (12.5) lie in [2, 12]: rows 8..17.
  CHECK(kept.size() == 10);
}

TEST_CASE("heap stage: Huber fit resists stray boundary points that pull least squares") {
  std::vector<cv::Point2d> pts;
  for (int i = 0; i < 100; ++i) pts.emplace_back(i, 500 - 0.5 * i);
  for (int i = 0; i < 8; ++i) pts[10 * i + 3].y += 40;  // eight boundary points on stray seeds
  const auto ols = image::fitSide(pts, image::FitMethod::leastSquares);
  const auto huber = image::fitSide(pts, image::FitMethod::huber);
  const double truth = std::atan(0.5) * 180 / M_PI;
  CHECK(std::abs(huber.angleDeg - truth) < 0.05);
  CHECK(std::abs(ols.angleDeg - truth) > 3 * std::abs(huber.angleDeg - truth));
  CHECK(huber.points == 100);
  CHECK_THROWS_AS(image::fitSide(std::vector<cv::Point2d>(pts.begin(), pts.begin() + 4), image::FitMethod::huber),
                  std::runtime_error);
}
