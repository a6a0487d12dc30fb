#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <doctest/doctest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "repose/image/cone_heap.h"
#include "repose/image/line_fit.h"
#include "repose/image/render.h"

using namespace repose;

namespace {

// One renderer for the whole suite: context creation is the slow part.
image::HeapRenderer& renderer() {
  static image::HeapRenderer r;
  return r;
}

// Flat, sharp-edged options: seed coverage of a pixel is then (background − grey) / (background − seed).
image::RenderOptions flatOptions(int width, int height, double pxPerMm) {
  image::RenderOptions o;
  o.width = width, o.height = height, o.pxPerMm = pxPerMm;
  o.axisM = cv::Point2d{0, 0};
  o.shading = 0;
  o.drawPlate = false;
  o.backgroundBgr = {255, 255, 255};
  o.seedBgr = {0, 0, 0};
  return o;
}

cv::Mat coverage(const cv::Mat& bgr) {
  cv::Mat grey, cov;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  grey.convertTo(cov, CV_64F, -1.0 / 255, 1.0);
  return cov;
}

}  // namespace

TEST_CASE("render: a sphere's silhouette has its radius and position in pixels (orthographic)") {
  // r = 10 mm at 4 px/mm: a disc of 40 px radius centred at (W/2 + s·x, baseRow − s·z).
  auto o = flatOptions(400, 300, 4);
  o.baseRowFraction = 0.8;
  const std::vector<image::Sphere> s{{0.005, 0.003, 0.02, 0.01}};
  const cv::Mat cov = coverage(renderer().render(s, o));
  CHECK(cov.cols == 400);
  CHECK(cov.rows == 300);
  const cv::Moments m = cv::moments(cov);
  const double area = m.m00, radius = std::sqrt(area / std::numbers::pi);
  CHECK(radius == doctest::Approx(40).epsilon(0.002));                       // within 0.08 px
  CHECK(m.m10 / m.m00 == doctest::Approx(200 + 4 * 5 - 0.5).epsilon(1e-3));  // pixel centres at i + 0.5
  CHECK(m.m01 / m.m00 == doctest::Approx(240 - 4 * 20 - 0.5).epsilon(1e-3));
}

TEST_CASE("render: azimuth turns the view about +z (image right is (cos φ, sin φ, 0))") {
  auto o = flatOptions(400, 300, 4);
  const std::vector<image::Sphere> s{{0.0, 0.02, 0.02, 0.005}};  // on +y: at φ = 90° it is 20 mm right
  o.azimuthDeg = 90;
  const cv::Moments m90 = cv::moments(coverage(renderer().render(s, o)));
  CHECK(m90.m10 / m90.m00 == doctest::Approx(200 + 80 - 0.5).epsilon(1e-3));
  o.azimuthDeg = -90;
  const cv::Moments m270 = cv::moments(coverage(renderer().render(s, o)));
  CHECK(m270.m10 / m270.m00 == doctest::Approx(200 - 80 - 0.5).epsilon(1e-3));
}

TEST_CASE("render: nearer spheres hide farther ones (depth written by the impostors)") {
  auto o = flatOptions(200, 200, 4);
  o.seedBgr = {0, 0, 0};
  std::vector<image::Sphere> s{{0, 0.01, 0.01, 0.01}, {0, -0.01, 0.01, 0.005}};  // the small one is nearer (−y)
  // Mark the spheres apart by drawing each alone in a colour: the near, small one must win its disc.
  o.shading = 1;  // grey level then follows the surface normal, so overlapping discs are told apart
  const cv::Mat both = renderer().render(s, o);
  const cv::Mat nearOnly = renderer().render(std::span(s).subspan(1, 1), o);
  const cv::Rect centre(100 - 8, 160 - 40 - 8, 16, 16);  // inside the small sphere's disc
  CHECK(cv::norm(both(centre), nearOnly(centre), cv::NORM_INF) == 0);
  std::swap(s[0], s[1]);  // draw order must not matter
  CHECK(cv::norm(renderer().render(s, o), both, cv::NORM_INF) == 0);
}

TEST_CASE("render: perspective silhouette of a sphere follows the pinhole model") {
  // A sphere of radius r on the axis at the eye's height, at distance D: its outline is a circle
  // of radius f · r / sqrt(D² − r²) px with f = s · D.
  auto o = flatOptions(400, 400, 4);
  o.projection = image::Projection::perspective;
  o.cameraDistanceMm = 100;
  o.cameraHeightMm = 30;
  o.baseRowFraction = 0.75;
  const std::vector<image::Sphere> s{{0, 0, 0.03, 0.02}};
  const cv::Moments m = cv::moments(coverage(renderer().render(s, o)));
  const double expected = 4 * 100 * 20 / std::sqrt(100.0 * 100 - 20 * 20);
  CHECK(std::sqrt(m.m00 / std::numbers::pi) == doctest::Approx(expected).epsilon(0.002));
  CHECK(m.m10 / m.m00 == doctest::Approx(200 - 0.5).epsilon(1e-3));
  CHECK(m.m01 / m.m00 == doctest::Approx(300 - 4 * 30 - 0.5).epsilon(1e-3));
  // Nearer spheres look larger: the same sphere 50 mm closer to the camera (−y at φ = 0).
  const std::vector<image::Sphere> nearer{{0, -0.05, 0.03, 0.02}};
  const cv::Moments mn = cv::moments(coverage(renderer().render(nearer, o)));
  CHECK(std::sqrt(mn.m00 / std::numbers::pi) ==
        doctest::Approx(4 * 100 * 20 / std::sqrt(50.0 * 50 - 20 * 20)).epsilon(0.003));
}

TEST_CASE("render: the same spheres give the same pixels, in one renderer and a new one") {
  image::ConeHeap h;
  h.filled = true;
  h.spacingM = 0.001;
  const auto spheres = image::coneHeapSpheres(h);
  image::RenderOptions o;
  o.width = 640, o.height = 480, o.pxPerMm = 4;
  const cv::Mat a = renderer().render(spheres, o);
  const cv::Mat b = renderer().render(spheres, o);
  image::HeapRenderer other;
  const cv::Mat c = other.render(spheres, o);
  CHECK(cv::norm(a, b, cv::NORM_INF) == 0);
  CHECK(cv::norm(a, c, cv::NORM_INF) == 0);
  CHECK(cv::countNonZero(coverage(a) > 0.5) > 1000);  // it drew the heap
}

TEST_CASE("render: skipping hidden spheres changes no pixel") {
  image::ConeHeap h;
  h.leftAngleDeg = 27, h.rightAngleDeg = 36;
  h.filled = true;
  h.spacingM = 0.0012;
  const auto spheres = image::coneHeapSpheres(h);
  image::RenderOptions o;
  o.width = 900, o.height = 400, o.pxPerMm = 4;
  for (const bool exact : {false, true})
    for (const double az : {0.0, 60.0}) {
      o.exactDepth = exact, o.azimuthDeg = az;
      o.cullHidden = true;
      const cv::Mat culled = renderer().render(spheres, o);
      o.cullHidden = false;
      const cv::Mat all = renderer().render(spheres, o);
      CHECK(cv::norm(culled, all, cv::NORM_INF) == 0);
    }
}

TEST_CASE("render: orthographic cone silhouette lies on the generatrix within half a pixel") {
  // Column sums of the coverage give the silhouette height per column with sub-pixel precision.
  for (const double angle : {25.0, 35.0}) {
    image::ConeHeap h;
    h.leftAngleDeg = h.rightAngleDeg = angle;
    h.heightM = 0.03;
    const auto spheres = image::coneHeapSpheres(h);
    for (const double az : {0.0, 45.0}) {
      auto o = flatOptions(800, 200, 4);
      o.baseRowFraction = 0.9;
      o.azimuthDeg = az;
      const cv::Mat cov = coverage(renderer().render(spheres, o));
      std::vector<cv::Point2d> right;
      double worst = 0;
      const double tanA = std::tan(angle * std::numbers::pi / 180), radius = 30 / tanA;
      for (int col = 0; col < cov.cols; ++col) {
        const double u = (col + 0.5 - 400) / 4;                                  // mm from the axis
        if (std::abs(u) < 0.2 * radius || std::abs(u) > 0.8 * radius) continue;  // skip apex and foot
        const double top = cv::sum(cov.col(col))[0] / 4;                         // silhouette height [mm]
        worst = std::max(worst, std::abs(top - (30 - std::abs(u) * tanA)));
        if (u > 0) right.emplace_back(u, top);
      }
      CHECK(worst * 4 < 0.5);  // px
      CHECK(image::reposeAngleDeg(image::fitLeastSquares(right).slope) == doctest::Approx(angle).epsilon(0.005));
    }
  }
}

TEST_CASE("render: anti-aliased edges have intermediate grey levels, supersampling 1 does not") {
  auto o = flatOptions(200, 200, 4);
  const std::vector<image::Sphere> s{{0, 0, 0.02, 0.01}};
  auto greyLevels = [&](int k) {
    o.supersampling = k;
    const cv::Mat cov = coverage(renderer().render(s, o));
    return cv::countNonZero((cov > 0.05) & (cov < 0.95));
  };
  CHECK(greyLevels(1) == 0);
  CHECK(greyLevels(3) > 100);  // the ~250 px of the outline
}

TEST_CASE("render: the plate is a band under the base, spheres are drawn over it") {
  auto o = flatOptions(200, 100, 2);
  o.baseRowFraction = 0.5;
  o.drawPlate = true;
  o.plateWidthMm = 50;
  o.plateThicknessMm = 5;
  o.plateBgr = {100, 100, 100};
  o.supersampling = 1;
  const std::vector<image::Sphere> s{{0, 0, 0.004, 0.005}};  // dips 1 mm below the base
  const cv::Mat img = renderer().render(s, o);
  CHECK(img.at<cv::Vec3b>(55, 20) == cv::Vec3b(255, 255, 255));  // beside the plate
  CHECK(img.at<cv::Vec3b>(55, 60) == cv::Vec3b(100, 100, 100));  // plate: columns 50..150, rows 50..60
  CHECK(img.at<cv::Vec3b>(61, 60) == cv::Vec3b(255, 255, 255));  // below it
  CHECK(img.at<cv::Vec3b>(51, 100) == cv::Vec3b(0, 0, 0));       // the sphere over the plate
}

TEST_CASE("render: bad options and spheres are rejected naming the field") {
  auto o = flatOptions(100, 100, 4);
  const std::vector<image::Sphere> ok{{0, 0, 0.01, 0.001}}, bad{{0, 0, 0.01, 0.001}, {0, 0, 0.01, -1}};
  CHECK_THROWS_WITH_AS(renderer().render(bad, o), "render: sphere 1 radius = -1: must be > 0", std::invalid_argument);
  o.pxPerMm = 0;
  CHECK_THROWS_WITH_AS(renderer().render(ok, o), "render: px_per_mm = 0: must be > 0", std::invalid_argument);
  o.pxPerMm = 4, o.supersampling = 5;
  CHECK_THROWS_WITH_AS(renderer().render(ok, o), "render: supersampling = 5: must be in 1..4", std::invalid_argument);
  o.supersampling = 3, o.projection = image::Projection::perspective, o.cameraDistanceMm = 0.5;
  CHECK_THROWS_AS(renderer().render(ok, o), std::invalid_argument);  // camera inside the heap
}

TEST_CASE("render: a missing OSMesa library is a RenderError naming it, not a crash") {
  CHECK_THROWS_AS(image::HeapRenderer("/nonexistent/libOSMesa.so.8"), image::RenderError);
  try {
    image::HeapRenderer r("/nonexistent/libOSMesa.so.8");
  } catch (const image::RenderError& e) {
    CHECK(std::string(e.what()).find("/nonexistent/libOSMesa.so.8") != std::string::npos);
  }
}

TEST_CASE("render: the renderer reports an OpenGL core context") {
  const std::string d = renderer().description();
  CHECK(d.find("Core Profile") != std::string::npos);
}
