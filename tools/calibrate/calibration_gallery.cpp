#include "calibration_gallery.h"

#include <cstdio>
#include <string>

#include <opencv2/imgproc.hpp>

#include "image_output.h"
#include "repose/image/photo_file.h"
#include "view_files.h"

namespace repose::cli {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Thumbnails keep the self-contained HTML small: a lab photo may be 12 megapixels.
constexpr int kThumbnailWidthPx = 640;

// "21.35°" in captions; without the unit ("21.35") in table cells under a "[deg]" header.
std::string degrees(const json& v, const char* format = "%.2f°") {
  if (!v.is_number()) return "–";
  char b[32];
  std::snprintf(b, sizeof b, format, v.get<double>());
  return b;
}

// Writes a copy of `source` at most kThumbnailWidthPx wide to `target`; false (with the reason
// noted) when the picture cannot be read.
bool thumbnail(const fs::path& source, const fs::path& target, ReportSection& section, json& report) {
  try {
    const cv::Mat picture = image::readPhoto(source);
    cv::Mat small = picture;
    if (picture.cols > kThumbnailWidthPx) {
      const double scale = static_cast<double>(kThumbnailWidthPx) / picture.cols;
      cv::resize(picture, small, cv::Size(), scale, scale, cv::INTER_AREA);
    }
    writeImageAtomically(target, small);
    return true;
  } catch (const std::exception& e) {
    report["plot_errors"].push_back(e.what());
    section.text.push_back(std::string("(picture not shown: ") + e.what() + ")");
    return false;
  }
}

void addPhotos(const json& target, const fs::path& plots, ReportSection& s, json& report) {
  if (!target.contains("photos")) {
    s.text.push_back(
        "The target was given as numbers, not photos, so there are no photos to show: give /target/photos (a folder "
        "or glob of heap photos) to measure the target with the `repose measure` pipeline and show it here.");
    return;
  }
  const json& results = target["photos"]["results"];
  s.text.push_back("Target: " + std::to_string(results.size()) +
                   " photos measured by the `repose measure` pipeline (angle = mean of left and right).");
  int n = 0;
  for (const auto& p : results) {
    const fs::path file = p["file"].get<std::string>();
    const fs::path thumb = plots / ("photo-" + std::to_string(++n) + ".png");
    if (thumbnail(file, thumb, s, report))
      s.images.push_back({"photo " + file.filename().string() + ": " + degrees(p["mean_deg"]) + " (left " +
                              degrees(p["left_deg"]) + ", right " + degrees(p["right_deg"]) + ")",
                          thumb,
                          {}});
  }
}

// One run's picture: its first rendered view as a thumbnail, captioned with every view's angle,
// linked to its result.json and each view's full image. False when it has no view to show.
bool addRunView(const json& run, const fs::path& workdir, const fs::path& plots, ReportSection& s, json& report) {
  const std::string folder = run["run"];
  std::string angles;
  std::vector<std::pair<std::string, std::string>> links{{"result.json", folder + "/result.json"}};
  const json* shown = nullptr;
  for (const auto& view : run["views"]) {
    const std::string azimuth = azimuthLabel(view["azimuth_deg"].get<double>());
    angles += (angles.empty() ? "" : ", ") + azimuth + "°: " + degrees(view["mean_deg"]);
    if (!view.contains("file")) continue;
    links.emplace_back(azimuth + "°", view["file"].get<std::string>());
    if (!shown) shown = &view;
  }
  if (!shown) return false;
  const std::string azimuth = azimuthLabel((*shown)["azimuth_deg"].get<double>());
  const fs::path thumb = plots / ("heap-" + run["seed"].dump() + "-" + azimuth + ".png");
  if (!thumbnail(workdir / (*shown)["file"].get<std::string>(), thumb, s, report)) return false;
  s.images.push_back({"seed " + run["seed"].dump() + ", view at " + azimuth + "°: image angle " +
                          degrees(run["image_deg"]) + " (views " + angles + "), geometric " +
                          degrees(run["geometric_deg"]),
                      thumb, links});
  return true;
}

void addHeaps(const json& v, const fs::path& workdir, const fs::path& plots, ReportSection& s, json& report) {
  if (v.value("skipped", false) || !v.contains("runs")) {
    s.text.push_back("The verification was skipped: no heaps to show.");
    return;
  }
  ReportTable table{"Verification runs: geometric and rendered-image angle",
                    {"random seed", "geometric [deg]", "image, mean of views [deg]", "SD of views [deg]",
                     "SE of the image angle [deg]", "run folder"},
                    {}};
  std::size_t shown = 0;
  std::vector<std::string> errors;
  for (const auto& r : v["runs"]) {
    table.links[{table.rows.size(), 5}] = r["run"].get<std::string>() + "/result.json";
    table.rows.push_back({r["seed"].dump(), degrees(r["geometric_deg"], "%.2f"), degrees(r["image_deg"], "%.2f"),
                          degrees(r.value("image_sd_deg", json()), "%.2f"),
                          degrees(r.value("image_se_deg", json()), "%.2f"), r["run"]});
    if (r.contains("image_error"))
      errors.push_back("seed " + r["seed"].dump() + ": " + r["image_error"].get<std::string>());
    shown += addRunView(r, workdir, plots, s, report) ? 1 : 0;
  }
  s.tables.push_back(table);
  for (const auto& e : errors) s.text.push_back("Rendering failed for " + e + ".");
  if (shown == 0 && errors.empty())
    s.text.push_back(
        "The verification runs were not rendered (output/render is false), so there are no heap images to show. To "
        "see them here, set \"verification\": {\"render\": true} in the calibrate config (renders only the "
        "verification runs, a few seconds each) or /simulation/output/render to true (renders every run).");
  else if (shown > 0)
    s.text.push_back(
        "One rendered view per verification run (its first; heap_<azimuth>.png in the run folder), measured by the "
        "same photo pipeline as the photos; the caption gives every view's angle (mean of left and right) and links "
        "to the run's result.json and its full-size views. The run folders' links work where report.html sits in "
        "its calibration folder.");
}

}  // namespace

std::vector<ReportSection> heapGallerySections(json& report, const fs::path& workdir, const fs::path& plots) {
  ReportSection photos{"Target photos", {}, {}, {}, true};
  ReportSection heaps{"Rendered heaps (verification runs)", {}, {}, {}, true};
  const json& r = report;
  addPhotos(r["target"], plots, photos, report);
  addHeaps(r["verification"], workdir, plots, heaps, report);
  return {photos, heaps};
}

}  // namespace repose::cli
