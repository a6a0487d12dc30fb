#include <cctype>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "errors.h"
#include "image_output.h"
#include "repose/image/heap_overlay.h"
#include "repose/image/render.h"
#include "repose/image/render_views.h"
#include "sphere_csv.h"
#include "view_files.h"
#include "view_json.h"

namespace repose::cli {

namespace {

struct RenderCommandOptions {
  std::filesystem::path state;
  std::vector<double> views{0, 45, 90, 135};
  std::filesystem::path output = "heap.png";
  image::RenderOptions render;
  double perspectiveDistanceMm = 0;  // 0: orthographic
  bool measure = false;
  bool overlay = false;
  bool json = false;
};

void runRender(RenderCommandOptions o) {
  if (o.views.empty()) throw UsageError("--views: give at least one azimuth");
  // Each view is written to a file named by its azimuth: a repeat would write one file twice.
  for (std::size_t i = 0; i < o.views.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (o.views[i] == o.views[j])
        throw UsageError("--views: azimuth " + azimuthLabel(o.views[i]) + " is given twice");
  std::string ext = o.output.extension().string();
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (ext != ".png")
    throw UsageError("--output: renders are written as PNG, name a .png file (got '" + o.output.string() + "')");
  if (o.perspectiveDistanceMm > 0) {
    o.render.projection = image::Projection::perspective;
    o.render.cameraDistanceMm = o.perspectiveDistanceMm;
  }
  if (o.overlay) o.measure = true;
  const auto spheres = readSphereCsv(o.state);
  image::HeapRenderer renderer;
  const bool several = o.views.size() > 1;
  nlohmann::json files = nlohmann::json::array();
  auto save = [&](double azimuth, const cv::Mat& picture) {
    const auto file = viewImagePath(o.output, azimuth, several);
    writeImageAtomically(file, picture);
    files.push_back({{"azimuth_deg", azimuth}, {"file", file.string()}});
    if (!o.json) std::cout << file.string() << ": view " << azimuthLabel(azimuth) << "°\n";
  };
  nlohmann::json result = {
      {"state", o.state.string()}, {"spheres", spheres.size()}, {"renderer", renderer.description()}};
  if (!o.measure) {
    for (const double azimuth : o.views) {
      o.render.azimuthDeg = azimuth;
      save(azimuth, renderer.render(spheres, o.render));
    }
  } else {
    const auto views =
        image::measureViews(renderer, spheres, o.render, o.views, {},
                            [&](double azimuth, const cv::Mat& picture, const image::HeapMeasurement& m) {
                              save(azimuth, picture);
                              if (o.overlay)
                                writeImageAtomically(viewImagePath(o.output, azimuth, several, "_overlay"),
                                                     image::drawMeasurementOverlay(picture, m));
                            });
    result["image"] = viewsToJson(views);
    if (!o.json) {
      std::cout << std::fixed << std::setprecision(2);
      for (const auto& v : views.views)
        std::cout << "view " << azimuthLabel(v.azimuthDeg) << "°: left " << v.measurement.leftDeg << " ± "
                  << v.measurement.left.angleSeDeg << "°, right " << v.measurement.rightDeg << " ± "
                  << v.measurement.right.angleSeDeg << "°, mean " << v.measurement.meanDeg << " ± "
                  << v.measurement.meanSeDeg << "°\n";
      std::cout << "mean of " << views.views.size() << " view(s): " << views.meanDeg << "° (spread " << views.spreadDeg
                << "°)\n";
    }
  }
  result["files"] = files;
  if (o.json) std::cout << result.dump(2) << '\n';
}

}  // namespace

void addRenderCommand(CLI::App& app) {
  auto opts = std::make_shared<RenderCommandOptions>();
  auto& r = opts->render;
  auto* sub =
      app.add_subcommand("render", "Render a DEM state (spheres) off-screen as heap photos, optionally measured");
  sub->add_option("state", opts->state, "DEM state CSV (x,y,z,radius,... in metres)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--views", opts->views, "view azimuths [deg], comma-separated")
      ->delimiter(',')
      ->capture_default_str();
  sub->add_option("-o,--output", opts->output,
                  "image file; with several views the azimuth joins the name (heap_0.png, heap_45.png, ...)")
      ->capture_default_str();
  sub->add_option("--px-per-mm", r.pxPerMm, "image scale [px/mm]")->capture_default_str()->check(CLI::PositiveNumber);
  sub->add_option("--width", r.width, "image width [px]")->capture_default_str()->check(CLI::PositiveNumber);
  sub->add_option("--height", r.height, "image height [px]")->capture_default_str()->check(CLI::PositiveNumber);
  sub->add_option("--base-row", r.baseRowFraction, "row of the base on the axis, as a fraction of the height")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  sub->add_option("--supersampling", r.supersampling, "anti-aliasing: render k × k times the pixels, then average")
      ->capture_default_str()
      ->check(CLI::Range(1, 4));
  sub->add_option("--perspective-distance-mm", opts->perspectiveDistanceMm,
                  "perspective camera at this distance from the heap axis [mm] (default: orthographic)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--camera-height-mm", r.cameraHeightMm, "perspective camera height above the base [mm]")
      ->capture_default_str();
  sub->add_flag("!--no-plate", r.drawPlate, "leave out the base plate (a band from the base to the image bottom)");
  sub->add_flag("--exact-depth", r.exactDepth, "per-pixel depth of intersecting spheres (slower; same outline)");
  sub->add_flag("--measure", opts->measure, "measure each view with the photo pipeline and average the views");
  sub->add_flag("--overlay", opts->overlay,
                "also write <name>_<view>_overlay.png with the fitted lines (implies --measure)");
  sub->add_flag("--json", opts->json, "print JSON");
  sub->callback([opts] { runRender(*opts); });
}

}  // namespace repose::cli
