#pragma once

#include <span>
#include <vector>

#include "repose/image/render.h"

// The camera of a render on the CPU: options checked, spheres moved into view space (double
// precision before the cast to float), the projection's constants. No GL here.
namespace repose::image::detail {

struct ViewSphere {
  float x, y, z, r;  // view space [mm]: x right, y up, z depth from the eye (perspective) or a plane
};

struct Camera {
  int width = 0, height = 0;                     // framebuffer [px] (the image times the supersampling factor)
  double principalColumn = 0, principalRow = 0;  // [px], rows from the top
  double scale = 0;                              // orthographic: px/mm; perspective: focal length [px]
  bool perspective = false;
  double nearMm = 0, farMm = 1;  // depth range of the sphere surfaces [mm]
  std::vector<ViewSphere> spheres;
};

/// Throws std::invalid_argument naming the option or the sphere (0-based index) and its value.
void validate(std::span<const Sphere> spheres, const RenderOptions& options);

/// The camera for `options`, rendering at `supersampling` times the image size per axis.
Camera makeCamera(std::span<const Sphere> spheres, const RenderOptions& options);

}  // namespace repose::image::detail
