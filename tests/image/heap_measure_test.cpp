#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <opencv2/imgproc.hpp>

#include "repose/image/heap_overlay.h"
#include "repose/image/heap_profile.h"
#include "repose/image/synthetic_heap.h"

using namespace repose;

// measureHeap as a whole: options, stages, warnings and errors.

TEST_CASE("measure heap: debug callback sees the eight stages of Fig. 10 in order") {
  image::SyntheticHeapOptions s;
  s.width = 640, s.height = 480;
  const auto h = image::drawSyntheticHeap(s);
  std::vector<std::string> names;
  image::MeasureOptions o;
  o.onStage = [&](const std::string& name, const cv::Mat& img) {
    CHECK(img.size() == cv::Size(640, 480));
    names.push_back(name);
  };
  image::measureHeap(h.image, o);
  CHECK(names == std::vector<std::string>{"a-input", "b-gray", "c-binary", "d-inverted", "e-filled", "f-heap",
                                          "g-profile", "h-fit"});
}

TEST_CASE("measure heap: region of interest and given base line report full-image coordinates") {
  image::SyntheticHeapOptions s;
  s.width = 800, s.height = 600;
  s.leftDeg = 28, s.rightDeg = 34;
  const auto h = image::drawSyntheticHeap(s);
  const auto whole = image::measureHeap(h.image);
  image::MeasureOptions o;
  o.roi = cv::Rect(40, 30, 740, 560);
  const auto part = image::measureHeap(h.image, o);
  CHECK(part.leftDeg == doctest::Approx(whole.leftDeg).epsilon(1e-3));
  CHECK(part.baseY == whole.baseY);
  CHECK(part.left.intercept == doctest::Approx(whole.left.intercept).epsilon(1e-3));
  CHECK(part.leftBoundary.front().y == whole.leftBoundary.front().y);
  o.roi.reset();
  o.baseY = whole.baseY;
  const auto given = image::measureHeap(h.image, o);
  CHECK(given.rightDeg == doctest::Approx(whole.rightDeg));
  CHECK(std::find(given.warnings.begin(), given.warnings.end(), whole.warnings.back()) == given.warnings.end());
}

TEST_CASE("measure heap: robust fit, triangle and adaptive thresholds also recover the angles") {
  image::SyntheticHeapOptions s;
  s.width = 800, s.height = 600;
  s.leftDeg = 24, s.rightDeg = 31;
  s.noiseSigma = 6;
  const auto h = image::drawSyntheticHeap(s);
  image::MeasureOptions o;
  o.fit = image::FitMethod::huber;
  auto r = image::measureHeap(h.image, o);
  CHECK(std::abs(r.leftDeg - 24) < 0.2);
  CHECK(std::abs(r.rightDeg - 31) < 0.2);
  o = {};
  o.threshold = image::ThresholdMethod::triangle;
  r = image::measureHeap(h.image, o);
  CHECK(std::abs(r.leftDeg - 24) < 0.5);
  CHECK(std::abs(r.rightDeg - 31) < 0.5);
  o.threshold = image::ThresholdMethod::adaptive;
  o.adaptiveBlockPx = 801;  // larger than the heap: local means see both classes
  r = image::measureHeap(h.image, o);
  CHECK(r.threshold == -1);
  CHECK(std::abs(r.leftDeg - 24) < 0.5);
  CHECK(std::abs(r.rightDeg - 31) < 0.5);
}

TEST_CASE("measure heap: fit window rows follow the documented fractions of the height") {
  image::SyntheticHeapOptions s;
  s.width = 800, s.height = 600;
  const auto h = image::drawSyntheticHeap(s);
  image::MeasureOptions o;
  o.fitFrom = 0.2, o.fitTo = 0.5;
  const auto r = image::measureHeap(h.image, o);
  CHECK(r.fitBottomY == doctest::Approx(r.baseY - 0.5 - 0.2 * r.heightPx).epsilon(0.01));
  CHECK(r.fitTopY == doctest::Approx(r.baseY - 0.5 - 0.5 * r.heightPx).epsilon(0.01));
  CHECK(r.left.points == r.fitBottomY - r.fitTopY + 1);
  CHECK(r.heightPx == doctest::Approx(h.baseY - h.apexY).epsilon(0.01));
}

TEST_CASE("measure heap: warnings for unequal sides, border contact and missing plate") {
  image::SyntheticHeapOptions s;
  s.width = 800, s.height = 600;
  s.leftDeg = 20, s.rightDeg = 30;
  s.heightFraction = 0.32;  // 192 px high: the feet lie outside the image, the fit window inside
  const auto r = image::measureHeap(image::drawSyntheticHeap(s).image);
  const auto has = [&](const std::string& start) {
    for (const auto& w : r.warnings)
      if (w.rfind(start, 0) == 0) return true;
    return false;
  };
  CHECK(has("left and right angles differ by 10.0"));
  CHECK(has("heap touches the left and right image border"));
  CHECK(has("no plate found"));
  CHECK_FALSE(has("left fit R^2"));
}

TEST_CASE("measure heap: empty, blank and bad-option inputs are errors, not crashes") {
  CHECK_THROWS_WITH_AS(image::measureHeap(cv::Mat()), "empty image (no pixels)", std::runtime_error);
  const cv::Mat blank(480, 640, CV_8UC3, cv::Scalar(230, 230, 230));
  CHECK_THROWS_AS(image::measureHeap(blank), std::runtime_error);
  cv::Mat noise(480, 640, CV_8U);
  cv::randu(noise, 0, 256);
  CHECK_THROWS_AS(image::measureHeap(noise), std::runtime_error);
  const cv::Mat heap = image::drawSyntheticHeap({}).image;
  image::MeasureOptions o;
  o.fitFrom = 0.7, o.fitTo = 0.6;
  CHECK_THROWS_AS(image::measureHeap(heap, o), std::invalid_argument);
  o = {};
  o.roi = cv::Rect(1200, 900, 200, 200);
  CHECK_THROWS_AS(image::measureHeap(heap, o), std::invalid_argument);
  o = {};
  o.baseY = 5000;
  CHECK_THROWS_AS(image::measureHeap(heap, o), std::invalid_argument);
  CHECK_THROWS_AS(image::parsePolarity("grey"), std::invalid_argument);
  CHECK((image::parseThresholdMethod("triangle") == image::ThresholdMethod::triangle));
  CHECK(image::toString(image::FitMethod::huber) == "huber");
}

TEST_CASE("measure heap: a gray input is not written to by later colour inputs") {
  // measureHeap reuses buffers between calls; a gray input is shared, never a buffer.
  const auto h = image::drawSyntheticHeap({});
  cv::Mat gray;
  cv::cvtColor(h.image, gray, cv::COLOR_BGR2GRAY);
  const cv::Mat before = gray.clone();
  image::measureHeap(gray);
  image::SyntheticHeapOptions other;
  other.leftDeg = 45;
  image::measureHeap(image::drawSyntheticHeap(other).image);
  CHECK(cv::norm(gray, before, cv::NORM_INF) == 0);
}

TEST_CASE("measure heap: overlay is a colour copy with the fitted lines drawn") {
  const auto h = image::drawSyntheticHeap({});
  const auto r = image::measureHeap(h.image);
  const cv::Mat ov = image::drawMeasurementOverlay(h.image, r);
  CHECK(ov.size() == h.image.size());
  CHECK(ov.type() == CV_8UC3);
  CHECK(cv::norm(ov, h.image, cv::NORM_L1) > 0);
}

TEST_CASE("measure heap: a box is no heap, said in words, not in the line fit's") {
  cv::Mat box(480, 640, CV_8UC3, cv::Scalar(210, 210, 210));
  cv::rectangle(box, cv::Rect(200, 200, 240, 184), cv::Scalar(40, 40, 40), cv::FILLED);
  CHECK_THROWS_WITH_AS(image::measureHeap(box),
                       "no heap found: the left side of the shape is vertical (a box, a wall or a column, not a "
                       "heap's slope)",
                       std::runtime_error);
}

TEST_CASE("measure heap: a heap running off both image borders is fitted on its outline only, and says so") {
  // The flanks of a 30° heap 60 % of the image high reach the borders 61 rows into the window.
  image::SyntheticHeapOptions s;
  s.width = 640, s.height = 480, s.heightFraction = 0.6, s.plateLevel = 120;
  s.leftDeg = 30, s.rightDeg = 32;
  const auto m = image::measureHeap(image::drawSyntheticHeap(s).image);
  CHECK(std::abs(m.leftDeg - 30) < 0.1);
  CHECK(std::abs(m.rightDeg - 32) < 0.1);
  CHECK(m.left.r2 > 0.999);
  REQUIRE_FALSE(m.warnings.empty());
  CHECK(m.warnings[0].rfind("the heap runs off the left and right image borders: ", 0) == 0);
  CHECK(m.warnings[0].find("left out of the fit") != std::string::npos);
}
