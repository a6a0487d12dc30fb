#include <cmath>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "camera_config.h"
#include "heap_config.h"
#include "repose/image/cone_heap.h"
#include "repose/image/heap_profile.h"
#include "repose/image/render.h"

using namespace repose;
using nlohmann::json;
using repose::cli::parseHeapConfig;

namespace {

repose::cli::HeapConfig parse(const json& j) {
  return parseHeapConfig(j, "cfg.json", "/cfgdir");
}

std::string refusal(const json& j) {
  try {
    parse(j);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "accepted";
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// A 30° cone of 1 mm spheres, 40 mm tall (a 69 mm radius), filled, measured in one view.
double measuredCone(const repose::cli::CameraConfig& camera) {
  image::ConeHeap cone;
  cone.filled = true;
  cone.spacingM = 0.001;
  const auto spheres = image::coneHeapSpheres(cone);
  double reach = 0, top = 0;
  for (const auto& s : spheres) {
    reach = std::max(reach, std::hypot(s.x, s.y) + s.r);
    top = std::max(top, s.z + s.r);
  }
  auto options = cli::heapRenderOptions(camera, 1e3 * reach, 1e3 * top);
  image::HeapRenderer renderer;
  image::MeasureOptions measure;
  measure.fitFrom = 0.15;
  measure.fitTo = 0.8;
  return image::measureHeap(renderer.render(spheres, options), measure).meanDeg;
}

}  // namespace

TEST_CASE("camera: views are equally spaced over half a turn, or listed") {
  CHECK(parse(json{{"camera", {{"views", 4}}}}).camera.azimuthsDeg == std::vector<double>{0, 45, 90, 135});
  CHECK(parse(json{{"camera", {{"azimuths_deg", {10, 200}}}}}).camera.azimuthsDeg == std::vector<double>{10, 200});
  const auto c = parse(
      json{{"camera",
            {{"projection", "perspective"}, {"distance_mm", 600}, {"height_mm", 30}, {"seed_rgb", {10, 20, 30}}}}});
  CHECK(c.camera.projection == image::Projection::perspective);
  CHECK(c.camera.distanceMm == 600);
  CHECK(c.camera.heightMm == 30);
  CHECK(c.camera.seedBgr == cv::Scalar(30, 20, 10));
}

TEST_CASE("camera: one that cannot see the heap is refused before the run, naming the key") {
  CHECK(has(refusal(json{{"camera", {{"views", 0}}}}), "cfg.json: /camera/views = 0: must be from 1 to 360"));
  CHECK(has(refusal(json{{"camera", {{"azimuths_deg", json::array()}}}}), "/camera/azimuths_deg"));
  CHECK(has(refusal(json{{"camera", {{"azimuths_deg", {0, 90, 0}}}}}), "lists 0 twice"));
  // The default fill (1,500 seeds) makes a heap at least 2 x 74 mm across: a camera 50 mm away
  // stands inside it, a 500 px picture at 8 px/mm is 62.5 mm wide.
  const auto close = refusal(json{{"camera", {{"projection", "perspective"}, {"distance_mm", 50}}}});
  CHECK(has(close, "/camera/distance_mm = 50: stands inside the heap"));
  const auto narrow = refusal(json{{"camera", {{"width_px", 500}}}});
  CHECK(has(narrow, "/camera/width_px = 500: at 8 px/mm shows 62.5 mm across, narrower than the heap"));
  CHECK(has(refusal(json{{"camera", {{"height_px", 20}}}}), "/camera/height_px = 20"));
  CHECK(has(refusal(json{{"camera", {{"px_per_mm", 0}}}}), "/camera/px_per_mm = 0"));
  CHECK(has(refusal(json{{"camera", {{"plate_rgb", {1, 2, 300}}}}}), "/camera/plate_rgb"));
  CHECK(has(refusal(json{{"camera", {{"projection", "fisheye"}}}}), "/camera/projection"));
  // The keys that moved into the camera say where they went.
  CHECK(has(refusal(json{{"output", {{"views_deg", {0, 90}}}}}), "/output/views_deg moved to /camera"));
  CHECK(has(refusal(json{{"output", {{"px_per_mm", 4}}}}), "/output/px_per_mm moved to /camera/px_per_mm"));
  // A picture wide enough for the smallest heap may still be too small for the one simulated.
  const auto c = parse(json{{"camera", {{"width_px", 1400}}}});
  CHECK_THROWS_WITH_AS(cli::heapRenderOptions(c.camera, 100, 40),
                       "/camera/width_px = 1400: the heap spans 1600 px at 8 px/mm and does not fit the picture",
                       std::runtime_error);
  CHECK(cli::heapRenderOptions(c.camera, 80, 40).width == 1400);
}

TEST_CASE("camera: a rendered exact cone measures within 0.3 deg under perspective as under orthographic") {
  const auto orthographic = parse(json::object()).camera;
  const double reference = measuredCone(orthographic);
  CHECK(reference == doctest::Approx(30).epsilon(0.5 / 30));
  for (const double height : {0.0, 40.0}) {
    auto perspective = parse(json{{"camera", {{"projection", "perspective"}, {"height_mm", height}}}}).camera;
    const double angle = measuredCone(perspective);
    INFO("camera at 1000 mm, ", height, " mm above the plate: ", angle, " deg against ", reference);
    CHECK(std::abs(angle - reference) <= 0.3);
  }
}
