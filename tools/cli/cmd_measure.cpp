#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "atomic_file.h"
#include "commands.h"
#include "errors.h"
#include "image_output.h"
#include "measure_report.h"
#include "photo_inputs.h"
#include "repose/image/heap_overlay.h"
#include "repose/image/heap_profile.h"
#include "repose/image/photo_file.h"

namespace repose::cli {

namespace {

struct MeasureCommandOptions {
  std::vector<std::string> inputs;
  bool json = false;
  std::string csvFile, overlayDir, debugDir;
  std::optional<double> pxPerMm;
  std::string threshold = "otsu", polarity = "auto", fit = "ols";
  double thresholdValue = 128, adaptiveOffset = 0;
  int adaptiveBlockPx = 0, closeKernelPx = 0;
  // The library's window: photos, renders and the heap config's /measure/window_* share it.
  double fitFrom = image::MeasureOptions{}.fitFrom, fitTo = image::MeasureOptions{}.fitTo;
  std::optional<int> baseY;
  std::string roi;
};

cv::Rect parseRoi(const std::string& text) {
  int x, y, w, h;
  char c1, c2, c3;
  std::istringstream in(text);
  if (!(in >> x >> c1 >> y >> c2 >> w >> c3 >> h) || c1 != ',' || c2 != ',' || c3 != ',' || !(in >> std::ws).eof() ||
      x < 0 || y < 0 || w <= 0 || h <= 0)
    throw UsageError("--roi: expected X,Y,WIDTH,HEIGHT in pixels (non-negative, size > 0), got '" + text + "'");
  return {x, y, w, h};
}

image::MeasureOptions pipelineOptions(const MeasureCommandOptions& o) {
  image::MeasureOptions m;
  try {
    m.threshold = image::parseThresholdMethod(o.threshold);
    m.polarity = image::parsePolarity(o.polarity);
    m.fit = image::parseFitMethod(o.fit);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  m.fixedThreshold = o.thresholdValue;
  m.adaptiveBlockPx = o.adaptiveBlockPx;
  m.adaptiveOffset = o.adaptiveOffset;
  m.closeKernelPx = o.closeKernelPx;
  m.fitFrom = o.fitFrom;
  m.fitTo = o.fitTo;
  if (!(o.fitFrom >= 0 && o.fitFrom < o.fitTo && o.fitTo <= 1))
    throw UsageError("--fit-from/--fit-to: need 0 <= from < to <= 1, got " + std::to_string(o.fitFrom) + " and " +
                     std::to_string(o.fitTo));
  if (o.adaptiveBlockPx != 0 && (o.adaptiveBlockPx < 3 || o.adaptiveBlockPx % 2 == 0))
    throw UsageError("--adaptive-block: must be an odd number >= 3, got " + std::to_string(o.adaptiveBlockPx));
  m.baseY = o.baseY;
  if (!o.roi.empty()) m.roi = parseRoi(o.roi);
  return m;
}

// Output names from the photo's stem, made unique within one batch (a/x.png and b/x.png).
class UniqueStems {
 public:
  std::string operator()(const std::filesystem::path& file) {
    const std::string stem = file.stem().string().empty() ? "photo" : file.stem().string();
    const int n = ++seen_[stem];
    return n == 1 ? stem : stem + "-" + std::to_string(n);
  }

 private:
  std::map<std::string, int> seen_;
};

PhotoResult measureOne(const PhotoInput& input, image::MeasureOptions options, const MeasureCommandOptions& o,
                       const std::string& stem) {
  PhotoResult r{input.path.string(), std::nullopt, input.error};
  if (!input.error.empty()) return r;
  try {
    const image::Photo file = image::loadPhoto(input.path);
    const cv::Mat& photo = file.image;
    if (!o.debugDir.empty()) {
      const auto dir = std::filesystem::path(o.debugDir) / stem;
      options.onStage = [dir](const std::string& name, const cv::Mat& img) {
        writeImageAtomically(dir / (name + ".png"), img);
      };
    }
    try {
      r.measurement = image::measureHeap(photo, options);
    } catch (const std::exception& e) {
      throw std::runtime_error(r.file + ": " + e.what());
    }
    // What the decoder read past comes first: it may explain any other warning.
    r.measurement->warnings.insert(r.measurement->warnings.begin(), file.warnings.begin(), file.warnings.end());
    if (!o.overlayDir.empty())
      writeImageAtomically(std::filesystem::path(o.overlayDir) / (stem + ".overlay.png"),
                           image::drawMeasurementOverlay(photo, *r.measurement));
  } catch (const std::exception& e) {
    r.measurement.reset();
    r.error = e.what();
  }
  return r;
}

void runMeasure(const MeasureCommandOptions& o) {
  const image::MeasureOptions options = pipelineOptions(o);
  if (o.pxPerMm && !(*o.pxPerMm > 0)) throw UsageError("--px-per-mm: must be > 0");
  std::vector<PhotoResult> results;
  UniqueStems stems;
  std::size_t failed = 0;
  for (const auto& input : expandPhotoInputs(o.inputs)) {
    results.push_back(measureOne(input, options, o, stems(input.path)));
    if (!results.back().measurement) {
      ++failed;
      std::cerr << "repose: error: " << results.back().error << '\n';
    }
  }
  if (o.json)
    std::cout << measureReportJson(results, o.pxPerMm).dump(2) << '\n';
  else
    printMeasureTable(std::cout, results, o.pxPerMm);
  // After the report: a CSV file that cannot be written does not cost the measurements.
  if (!o.csvFile.empty()) writeFileAtomically(o.csvFile, measureReportCsv(results, o.pxPerMm));
  if (failed > 0)
    throw std::runtime_error(std::to_string(failed) + " of " + std::to_string(results.size()) +
                             " photos could not be measured");
}

}  // namespace

void addMeasureCommand(CLI::App& app) {
  auto o = std::make_shared<MeasureCommandOptions>();
  auto* sub = app.add_subcommand("measure", "Repose angles of heaps in photos (left, right, mean; batch summary)");
  sub->add_option("photos", o->inputs, "photo files and/or directories of photos")->required();
  sub->add_flag("--json", o->json, "print JSON");
  sub->add_option("--csv", o->csvFile, "also write one CSV row per photo to this file");
  sub->add_option("--overlay", o->overlayDir,
                  "write each photo with silhouette, fit window and lines to this directory");
  sub->add_option("--debug-dir", o->debugDir, "write every pipeline stage (Fig. 10 a-h) to DIR/<photo>/");
  sub->add_option("--px-per-mm", o->pxPerMm, "image scale: also report heap height and base width in mm");
  sub->add_option("--threshold", o->threshold, "binarisation: otsu, triangle, adaptive or fixed")
      ->capture_default_str();
  sub->add_option("--threshold-value", o->thresholdValue, "gray level for --threshold fixed")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 255.0));
  sub->add_option("--adaptive-block", o->adaptiveBlockPx, "block side [px] for --threshold adaptive (0 = auto)");
  sub->add_option("--adaptive-offset", o->adaptiveOffset, "offset subtracted from the local mean (adaptive)");
  sub->add_option("--polarity", o->polarity, "heap colour: auto, dark or light")->capture_default_str();
  sub->add_option("--close-kernel", o->closeKernelPx, "closing kernel side [px] (0 = 0.5 % of the shorter side)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--fit-from", o->fitFrom, "fit window lower edge, fraction of heap height above the base")
      ->capture_default_str();
  sub->add_option("--fit-to", o->fitTo, "fit window upper edge, fraction of heap height above the base")
      ->capture_default_str();
  sub->add_option("--fit", o->fit, "line fit: ols (least squares, as the paper) or huber (robust)")
      ->capture_default_str();
  sub->add_option("--base-y", o->baseY, "base line row [px] instead of detecting the plate");
  sub->add_option("--roi", o->roi, "region of interest X,Y,WIDTH,HEIGHT [px]");
  sub->callback([o] { runMeasure(*o); });
}

}  // namespace repose::cli
