#include <cmath>
#include <numbers>
#include <vector>

#include <doctest/doctest.h>

#include "repose/image/cone_heap.h"
#include "repose/image/heap_profile.h"
#include "repose/image/render.h"
#include "repose/image/render_views.h"

using namespace repose;

// Rendered heaps of known angle measured by the photo pipeline with its default options, as a
// lab photo is. The truth: spheres tangent to a cone from inside (cone_heap.h), whose outline
// between the rounded foot and apex is the cone's generatrix to within 0.03 mm.
namespace {

image::HeapRenderer& renderer() {
  static image::HeapRenderer r;
  return r;
}

std::vector<image::Sphere> cone(double leftDeg, double rightDeg, double heightM) {
  image::ConeHeap h;
  h.leftAngleDeg = leftDeg;
  h.rightAngleDeg = rightDeg;
  h.heightM = heightM;
  return image::coneHeapSpheres(h);
}

// An image that holds a heap of the given shallowest angle and height with a margin at `pxPerMm`.
image::RenderOptions framing(double shallowestDeg, double heightM, double pxPerMm) {
  const double t = std::tan(shallowestDeg * std::numbers::pi / 180);
  const double footMm = heightM * 1e3 / t + 2;
  image::RenderOptions o;
  o.pxPerMm = pxPerMm;
  o.width = static_cast<int>(2.3 * footMm * pxPerMm);
  o.height = static_cast<int>(heightM * 1e3 * pxPerMm / 0.6);
  o.baseRowFraction = 0.8;
  o.axisM = cv::Point2d{0, 0};
  return o;
}

}  // namespace

TEST_CASE("render+measure: cones of known angle measure within 0.5 deg at 4 and 8 px/mm") {
  for (const double angle : {24.0, 31.0, 38.0}) {
    const auto spheres = cone(angle, angle, 0.035);
    for (const double s : {4.0, 8.0})
      for (const bool plate : {true, false}) {
        CAPTURE(angle);
        CAPTURE(s);
        CAPTURE(plate);
        auto o = framing(angle, 0.035, s);
        o.drawPlate = plate;
        const auto m = image::measureHeap(renderer().render(spheres, o));
        CHECK(m.plateFound == plate);
        CHECK(std::abs(m.leftDeg - angle) < 0.5);
        CHECK(std::abs(m.rightDeg - angle) < 0.5);
        CHECK(std::abs(m.meanDeg - angle) < 0.5);
      }
  }
}

TEST_CASE("render+measure: a heap with unequal sides measures each side within 0.5 deg") {
  const auto spheres = cone(26, 37, 0.035);
  for (const double s : {4.0, 8.0}) {
    CAPTURE(s);
    auto o = framing(26, 0.035, s);
    const auto m = image::measureHeap(renderer().render(spheres, o));
    CHECK(std::abs(m.leftDeg - 26) < 0.5);
    CHECK(std::abs(m.rightDeg - 37) < 0.5);
    o.azimuthDeg = 180;  // seen from the other side the sides swap
    const auto back = image::measureHeap(renderer().render(spheres, o));
    CHECK(std::abs(back.leftDeg - 37) < 0.5);
    CHECK(std::abs(back.rightDeg - 26) < 0.5);
  }
}

TEST_CASE("render+measure: four views of a cone average to its angle") {
  const auto spheres = cone(33, 33, 0.03);
  std::vector<double> seen;
  const auto mv = image::measureViews(renderer(), spheres, framing(33, 0.03, 4), image::kDefaultViewAzimuthsDeg, {},
                                      [&](double az, const cv::Mat& img, const image::HeapMeasurement&) {
                                        seen.push_back(az);
                                        CHECK(img.type() == CV_8UC3);
                                      });
  REQUIRE(mv.views.size() == 4);
  CHECK(seen == std::vector<double>{0, 45, 90, 135});
  for (const auto& v : mv.views) CHECK(std::abs(v.measurement.meanDeg - 33) < 0.5);
  CHECK(std::abs(mv.meanDeg - 33) < 0.5);
  double mean = 0;
  for (const auto& v : mv.views) mean += v.measurement.meanDeg / 4;
  CHECK(mv.meanDeg == doctest::Approx(mean));
  CHECK(mv.spreadDeg < 0.5);
}

TEST_CASE("render+measure: the views of a heap with unequal sides average its sides") {
  // Two half-cones: seen at 0° the sides are 26° and 37°; at 90° the outline is the shallower
  // half's cross-section through the axis (26° on both sides), so the views differ.
  const auto spheres = cone(26, 37, 0.03);
  const double azimuths[] = {0, 90};
  const auto mv = image::measureViews(renderer(), spheres, framing(26, 0.03, 4), azimuths);
  REQUIRE(mv.views.size() == 2);
  CHECK(std::abs(mv.views[0].measurement.meanDeg - (26 + 37) / 2.0) < 0.5);
  CHECK(std::abs(mv.views[1].measurement.leftDeg - 26) < 0.5);
  CHECK(std::abs(mv.views[1].measurement.rightDeg - 26) < 0.5);
  CHECK(mv.meanDeg == doctest::Approx((mv.views[0].measurement.meanDeg + mv.views[1].measurement.meanDeg) / 2));
  CHECK(mv.spreadDeg > 0);
  CHECK_THROWS_AS(image::measureViews(renderer(), spheres, framing(26, 0.03, 4), std::span<const double>{}),
                  std::invalid_argument);
}
