#include "repose/image/synthetic_heap.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "synthetic_outline.h"
#include "synthetic_seeds.h"

namespace repose::image {

namespace {

void checkOptions(const SyntheticHeapOptions& o) {
  if (o.width < 64 || o.height < 48) throw std::invalid_argument("synthetic heap: image must be at least 64x48 px");
  for (double a : {o.leftDeg, o.rightDeg})
    if (!(a > 0 && a < 80)) throw std::invalid_argument("synthetic heap: side angles must be in (0, 80) deg");
  if (!(o.baseFraction > 0.3 && o.baseFraction <= 1))
    throw std::invalid_argument("synthetic heap: base fraction must be in (0.3, 1]");
  if (o.heightFraction < 0 || o.heightFraction >= o.baseFraction)
    throw std::invalid_argument("synthetic heap: height fraction must be in [0, base fraction)");
  if (!(o.baseWidthFraction > 0 && o.baseWidthFraction <= 1))
    throw std::invalid_argument("synthetic heap: base width fraction must be in (0, 1]");
  if (!(o.capFraction >= 0 && o.capFraction <= 0.6 && o.toeFraction >= 0 && o.toeFraction <= 0.3 &&
        o.capFraction + o.toeFraction < 0.9))
    throw std::invalid_argument(
        "synthetic heap: cap fraction must be in [0, 0.6], toe fraction in [0, 0.3], "
        "their sum < 0.9");
  if (o.seedLengthPx < 0) throw std::invalid_argument("synthetic heap: seed length must be >= 0 px");
  if (o.shadowOffsetPx < 0 || !(o.shadowStrength >= 0 && o.shadowStrength < 1))
    throw std::invalid_argument("synthetic heap: shadow offset must be >= 0 px and its strength in [0, 1)");
  if (!(o.textureGrainPx >= 1)) throw std::invalid_argument("synthetic heap: texture grain must be >= 1 px");
  if (o.jpegQuality < 0 || o.jpegQuality > 100)
    throw std::invalid_argument("synthetic heap: JPEG quality must be in [1, 100] (0 = no JPEG)");
}

// A toe runs out a toe height further on each side than the flank would.
double toeSpread(const SyntheticHeapOptions& o) {
  return 1 + o.toeFraction;
}

// Random values every `grainPx` pixels, in [−1, 1], linearly interpolated to `size`.
cv::Mat speckle(cv::Size size, double grainPx, std::uint32_t seed) {
  cv::Mat coarse(std::max(2, static_cast<int>(size.height / grainPx)),
                 std::max(2, static_cast<int>(size.width / grainPx)), CV_32F);
  cv::RNG rng(seed);
  rng.fill(coarse, cv::RNG::UNIFORM, -1.0, 1.0);
  cv::Mat texture;
  cv::resize(coarse, texture, size, 0, 0, cv::INTER_LINEAR);
  return texture;
}

// Brushed steel below the base line: streaks long across the image, short in height, and a
// bright rim where the light catches the plate's top edge.
void brushSteel(cv::Mat& background, double baseY, double amplitude, double plateLevel, std::uint32_t seed) {
  const int top = std::clamp(static_cast<int>(std::ceil(baseY)), 0, background.rows);
  if (top == background.rows) return;
  cv::Mat plate = background.rowRange(top, background.rows);
  cv::Mat coarse(std::max(2, plate.rows / 2), std::max(2, plate.cols / 60), CV_32F);
  cv::RNG rng(seed + 104729);
  rng.fill(coarse, cv::RNG::UNIFORM, -1.0, 1.0);
  cv::Mat streaks;
  cv::resize(coarse, streaks, plate.size(), 0, 0, cv::INTER_LINEAR);
  plate += amplitude * streaks;
  const int rim = std::max(1, background.rows / 300);
  plate.rowRange(0, std::min(rim, plate.rows)).setTo(std::min(250.0, plateLevel + 60));
}

// The silhouette (and anything else in `cover`) shifted right by `offsetPx`, blurred by half of
// it: the share of the light each background pixel loses.
cv::Mat shadowOf(const cv::Mat& cover, double offsetPx, double strength) {
  const cv::Matx23d shift(1, 0, offsetPx, 0, 1, 0);
  cv::Mat shadow;
  cv::warpAffine(cover, shadow, shift, cover.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::GaussianBlur(shadow, shadow, {0, 0}, std::max(0.5, offsetPx / 2));
  return strength * shadow;
}

// The heap's outline, and its ground truth in `out`: the base line, the apex, the straight part
// of the flanks.
detail::HeapOutline layOutHeap(const SyntheticHeapOptions& o, SyntheticHeap& out) {
  const double W = o.width, H = o.height;
  detail::HeapOutline outline;
  outline.cotL = 1 / std::tan(o.leftDeg * std::numbers::pi / 180);
  outline.cotR = 1 / std::tan(o.rightDeg * std::numbers::pi / 180);
  const double cotL = outline.cotL, cotR = outline.cotR;
  out.leftDeg = o.leftDeg, out.rightDeg = o.rightDeg;
  // The base line on a pixel edge, so the heap covers whole rows above it.
  out.baseY = std::round(o.baseFraction * H) - 0.5;
  const double spread = toeSpread(o);
  const double maxHeight = std::min(out.baseY - 0.15 * H, o.baseWidthFraction * W / ((cotL + cotR) * spread));
  const double heapHeight = o.heightFraction > 0 ? o.heightFraction * H : maxHeight;
  // An explicit height may overflow the sides (a heap cut off by the image border).
  if ((o.heightFraction == 0 && heapHeight > maxHeight + 1e-9) || heapHeight * (1 - o.capFraction / 2) < 8)
    throw std::invalid_argument("synthetic heap: a heap " + std::to_string(heapHeight) + " px high with these angles " +
                                "does not fit the image");
  const double footL0 = (W - heapHeight * spread * (cotL + cotR)) / 2;
  out.apexX = footL0 + heapHeight * spread * cotL;
  out.flankApexY = out.baseY - heapHeight;
  outline.apexX = out.apexX, outline.flankApexY = out.flankApexY, outline.baseY = out.baseY;
  outline.height = heapHeight;
  outline.capPx = o.capFraction * heapHeight, outline.toePx = o.toeFraction * heapHeight;
  out.apexY = outline.topY();
  out.straightTopY = out.flankApexY + outline.capPx;
  out.straightBottomY = out.baseY - outline.toePx;
  return outline;
}

// Uniform draws in [0, 1) from the options' seed: the holes', then the stray seeds'.
struct Uniform {
  std::mt19937 rng;
  std::uniform_real_distribution<double> u{0, 1};
  double operator()() { return u(rng); }
};

// `count` background-coloured holes inside the heap, seed-sized ellipses cut out of `cover`.
void punchHoles(cv::Mat& cover, const detail::HeapOutline& outline, int count, double seedSize, Uniform& u) {
  const double cotL = outline.cotL, cotR = outline.cotR;
  std::vector<cv::RotatedRect> holes;
  for (int i = 0; i < count; ++i) {
    const double h = outline.height * (0.15 + 0.55 * u());  // height above the base
    const double y = outline.baseY - h;
    // Inside: the centre at least 2 seed half-lengths from each flank, measured square to it
    // (a hole that opened onto a flank would be a dent in the silhouette, not a hole).
    const double xl = outline.apexX - outline.halfWidthAbove(h, cotL) + 2 * seedSize * std::sqrt(1 + cotL * cotL);
    const double xr = outline.apexX + outline.halfWidthAbove(h, cotR) - 2 * seedSize * std::sqrt(1 + cotR * cotR);
    if (xr <= xl) continue;
    holes.emplace_back(cv::Point2f(static_cast<float>(xl + (xr - xl) * u()), static_cast<float>(y)),
                       cv::Size2f(static_cast<float>(seedSize * 2), static_cast<float>(seedSize)),
                       static_cast<float>(180 * u()));
  }
  cover = cover.mul(1 - detail::ellipseCoverage(cover.size(), holes));
}

// o.straySeeds seeds lying on the base beside the heap, alternately left and right of its feet
// and clear of them.
void addStraySeeds(cv::Mat& cover, const detail::HeapOutline& outline, const SyntheticHeapOptions& o, double seedSize,
                   Uniform& u) {
  const double spread = toeSpread(o);
  const double footL = outline.apexX - outline.height * spread * outline.cotL;
  const double footR = outline.apexX + outline.height * spread * outline.cotR;
  const double W = o.width;
  std::vector<cv::RotatedRect> seeds;
  const double gap = 4 * seedSize;
  for (int i = 0; i < o.straySeeds; ++i) {
    const bool leftSide = i % 2 == 0;
    const double lo = leftSide ? 2 * seedSize : footR + gap, hi = leftSide ? footL - gap : W - 2 * seedSize;
    if (hi <= lo) continue;
    // Lying on the base: a flat ellipse whose lowest point touches the base line.
    seeds.emplace_back(
        cv::Point2f(static_cast<float>(lo + (hi - lo) * u()), static_cast<float>(outline.baseY - 0.45 * seedSize)),
        cv::Size2f(static_cast<float>(seedSize * 2), static_cast<float>(seedSize)),
        static_cast<float>(20 * (u() - 0.5)));
  }
  cv::max(cover, detail::ellipseCoverage(cover.size(), seeds), cover);
}

// The background and the plate below the base line, as the options texture and shadow them.
cv::Mat backgroundOf(const SyntheticHeapOptions& o, double baseY, const cv::Mat& cover) {
  cv::Mat background(o.height, o.width, CV_32F, cv::Scalar(o.backgroundLevel));
  if (o.plateLevel >= 0) {
    for (int y = 0; y < o.height; ++y) {
      const double plate = std::clamp(y + 0.5 - baseY, 0.0, 1.0);
      background.row(y) = o.backgroundLevel + plate * (o.plateLevel - o.backgroundLevel);
    }
    if (o.plateStreaks > 0) brushSteel(background, baseY, o.plateStreaks, o.plateLevel, o.seed);
  }
  if (o.textureAmplitude > 0) background += o.textureAmplitude * speckle(cover.size(), o.textureGrainPx, o.seed);
  if (o.shadowOffsetPx > 0) background = background.mul(1 - shadowOf(cover, o.shadowOffsetPx, o.shadowStrength));
  return background;
}

// The heap (its gray `level` per pixel, or heapLevel where empty) over the background, by its
// coverage; a light heap on a dark background has the two levels swapped.
cv::Mat composite(const SyntheticHeapOptions& o, const cv::Mat& background, const cv::Mat& cover,
                  const cv::Mat& level) {
  if (o.darkHeap)
    return level.empty() ? background.mul(1 - cover) + o.heapLevel * cover
                         : background.mul(1 - cover) + level.mul(cover);
  // The plate, if any, darkened accordingly.
  cv::Mat darkBackground = 255 - background;
  return level.empty() ? darkBackground.mul(1 - cover) + (255 - o.heapLevel) * cover
                       : darkBackground.mul(1 - cover) + (255 - level).mul(cover);
}

// What the camera adds: uneven lighting, blur and noise.
void photograph(cv::Mat& value, const SyntheticHeapOptions& o) {
  const double W = o.width, H = o.height;
  if (o.lightingGradient != 0) {
    cv::Mat gain(o.height, o.width, CV_32F);
    for (int y = 0; y < o.height; ++y) {
      auto* g = gain.ptr<float>(y);
      for (int x = 0; x < o.width; ++x)
        g[x] = static_cast<float>(1 + o.lightingGradient * ((x / W - 0.5) + 0.5 * (y / H - 0.5)));
    }
    value = value.mul(gain);
  }
  if (o.blurSigmaPx > 0) cv::GaussianBlur(value, value, {0, 0}, o.blurSigmaPx);
  if (o.noiseSigma > 0) {
    cv::Mat noise(value.size(), CV_32F);
    cv::RNG cvRng(o.seed + 7919);
    cvRng.fill(noise, cv::RNG::NORMAL, 0.0, o.noiseSigma);
    value += noise;
  }
}

// The 8-bit BGR picture, with a faint warm tint (photos are colour: the pipeline must convert
// them), JPEG-compressed and decoded at `jpegQuality` (0: not).
cv::Mat toPhoto(const cv::Mat& value, int jpegQuality) {
  cv::Mat channels[3];
  value.convertTo(channels[0], CV_8U, 0.94);
  value.convertTo(channels[1], CV_8U, 0.98);
  value.convertTo(channels[2], CV_8U, 1.0);
  cv::Mat image;
  cv::merge(channels, 3, image);
  if (jpegQuality > 0) {
    std::vector<unsigned char> jpeg;
    cv::imencode(".jpg", image, jpeg, {cv::IMWRITE_JPEG_QUALITY, jpegQuality});
    image = cv::imdecode(jpeg, cv::IMREAD_COLOR);
  }
  return image;
}

}  // namespace

SyntheticHeap drawSyntheticHeap(const SyntheticHeapOptions& o) {
  checkOptions(o);
  SyntheticHeap out;
  const detail::HeapOutline outline = layOutHeap(o, out);
  cv::Mat cover = cv::Mat::zeros(o.height, o.width, CV_32F);
  detail::drawOutlineCoverage(cover, outline);
  // A seed's half-length [px].
  const double seedSize =
      o.seedLengthPx > 0 ? o.seedLengthPx / 2 : std::max(3.0, 0.012 * std::min<double>(o.width, o.height));
  cv::Mat level;  // the heap's gray per pixel; empty: heapLevel everywhere
  if (o.seedOutline) {
    level = cv::Mat(cover.size(), CV_32F, cv::Scalar(o.heapLevel));
    std::mt19937 seedRng(o.seed + 15485863);
    detail::drawHeapSeeds(outline, {2 * seedSize, o.heapLevel, o.backgroundLevel - o.heapLevel}, seedRng, cover, level);
  }
  Uniform u{std::mt19937(o.seed)};
  if (o.holes > 0) punchHoles(cover, outline, o.holes, seedSize, u);
  if (o.straySeeds > 0) addStraySeeds(cover, outline, o, seedSize, u);
  cv::Mat value = composite(o, backgroundOf(o, out.baseY, cover), cover, level);
  photograph(value, o);
  out.image = toPhoto(value, o.jpegQuality);
  return out;
}

}  // namespace repose::image
