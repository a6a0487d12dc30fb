#include <iostream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "errors.h"
#include "image_output.h"
#include "repose/image/synthetic_heap.h"

// A hidden helper command: draws a synthetic heap photo with exactly known side angles
// (scripts/make-sample-photos.sh makes samples/photos/ with it; tests use the library directly).
namespace repose::cli {

namespace {

struct SyntheticHeapCommandOptions {
  std::string output;
  image::SyntheticHeapOptions heap;
  bool lightHeap = false;
  bool json = false;
};

void runSyntheticHeap(SyntheticHeapCommandOptions o) {
  o.heap.darkHeap = !o.lightHeap;
  image::SyntheticHeap h;
  try {
    h = image::drawSyntheticHeap(o.heap);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  writeImageAtomically(o.output, h.image);
  const nlohmann::json truth = {{"file", o.output},
                                {"left_deg", h.leftDeg},
                                {"right_deg", h.rightDeg},
                                {"base_y_px", h.baseY},
                                {"apex_x_px", h.apexX},
                                {"apex_y_px", h.apexY},
                                {"straight_y_px", {h.straightTopY, h.straightBottomY}}};
  if (o.json)
    std::cout << truth.dump(2) << '\n';
  else
    std::cout << o.output << ": left " << h.leftDeg << " deg, right " << h.rightDeg << " deg (synthetic)\n";
}

}  // namespace

void addSyntheticHeapCommand(CLI::App& app) {
  auto o = std::make_shared<SyntheticHeapCommandOptions>();
  auto* sub = app.add_subcommand("synthetic-heap", "Draw a synthetic heap photo with known side angles");
  sub->group("");  // hidden: a tool for tests and samples, not part of the user's workflow
  auto& h = o->heap;
  sub->add_option("output", o->output, "image file to write (.png, .jpg, ...)")->required();
  sub->add_option("--left-deg", h.leftDeg, "left side angle [deg]")->capture_default_str();
  sub->add_option("--right-deg", h.rightDeg, "right side angle [deg]")->capture_default_str();
  sub->add_option("--width", h.width, "image width [px]")->capture_default_str();
  sub->add_option("--height", h.height, "image height [px]")->capture_default_str();
  sub->add_option("--noise", h.noiseSigma, "Gaussian noise sigma [gray levels]");
  sub->add_option("--blur", h.blurSigmaPx, "Gaussian blur sigma [px]");
  sub->add_option("--gradient", h.lightingGradient, "relative lighting change across the image");
  sub->add_option("--plate", h.plateLevel, "plate band gray level (default: no plate)");
  sub->add_option("--holes", h.holes, "holes inside the heap");
  sub->add_option("--stray-seeds", h.straySeeds, "seeds on the base beside the heap");
  sub->add_option("--texture", h.textureAmplitude, "background texture amplitude [gray levels]");
  sub->add_option("--cap", h.capFraction, "rounded cap: share of the flanks' height [0, 0.6]");
  sub->add_option("--toe", h.toeFraction, "rounded toe: share of the flanks' height [0, 0.3]");
  sub->add_flag("--seed-outline", h.seedOutline, "seeds on the outline and inside the heap");
  sub->add_option("--seed-length", h.seedLengthPx, "seed length [px] (default 2.4 % of the shorter side)");
  sub->add_option("--shadow", h.shadowOffsetPx, "shadow beside the heap, offset to the right [px]");
  sub->add_option("--steel", h.plateStreaks, "brushed-steel streaks on the plate [gray levels]");
  sub->add_option("--grain", h.textureGrainPx, "texture grain [px]")->capture_default_str();
  sub->add_option("--jpeg-quality", h.jpegQuality, "JPEG round trip at this quality [1, 100]");
  sub->add_flag("--light", o->lightHeap, "light heap on a dark background");
  sub->add_option("--seed", h.seed, "random seed")->capture_default_str();
  sub->add_flag("--json", o->json, "print the ground truth as JSON");
  sub->callback([o] { runSyntheticHeap(*o); });
}

}  // namespace repose::cli
