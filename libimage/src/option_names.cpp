#include <stdexcept>

#include "repose/image/heap_profile.h"

namespace repose::image {

std::string toString(ThresholdMethod m) {
  switch (m) {
    case ThresholdMethod::otsu:
      return "otsu";
    case ThresholdMethod::triangle:
      return "triangle";
    case ThresholdMethod::adaptive:
      return "adaptive";
    case ThresholdMethod::fixed:
      return "fixed";
  }
  return "?";
}

std::string toString(Polarity p) {
  switch (p) {
    case Polarity::automatic:
      return "auto";
    case Polarity::darkHeap:
      return "dark";
    case Polarity::lightHeap:
      return "light";
  }
  return "?";
}

std::string toString(FitMethod m) {
  return m == FitMethod::huber ? "huber" : "ols";
}

ThresholdMethod parseThresholdMethod(const std::string& name) {
  for (auto m : {ThresholdMethod::otsu, ThresholdMethod::triangle, ThresholdMethod::adaptive, ThresholdMethod::fixed})
    if (toString(m) == name) return m;
  throw std::invalid_argument("unknown threshold method '" + name + "' (valid: otsu, triangle, adaptive, fixed)");
}

Polarity parsePolarity(const std::string& name) {
  for (auto p : {Polarity::automatic, Polarity::darkHeap, Polarity::lightHeap})
    if (toString(p) == name) return p;
  throw std::invalid_argument("unknown polarity '" + name + "' (valid: auto, dark, light)");
}

FitMethod parseFitMethod(const std::string& name) {
  for (auto m : {FitMethod::leastSquares, FitMethod::huber})
    if (toString(m) == name) return m;
  throw std::invalid_argument("unknown fit method '" + name + "' (valid: ols, huber)");
}

}  // namespace repose::image
