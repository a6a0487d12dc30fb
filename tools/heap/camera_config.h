#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "config_reader.h"
#include "repose/image/render.h"

// The virtual camera that photographs a simulated heap (docs/CONFIG.md "camera"), set up like the
// lab camera whose photos are the target, so that a rendered heap is measured as a photo is.
namespace repose::cli {

struct CameraConfig {
  image::Projection projection = image::Projection::orthographic;
  double distanceMm = 1000;         ///< perspective: camera to heap axis, horizontally [mm]
  double heightMm = 0;              ///< perspective: camera above the plate's top [mm]
  double pxPerMm = 8;               ///< image scale at the vertical plane through the axis [px/mm]
  std::optional<int> widthPx;       ///< unset: wide enough for the heap with a margin
  std::optional<int> heightPx;      ///< unset: tall enough for the heap, its base at 80 % of it
  std::vector<double> azimuthsDeg;  ///< the views, [deg]
  cv::Scalar backgroundBgr{235, 235, 235}, plateBgr{140, 140, 140}, seedBgr{40, 40, 40};
  double shading = 0.25;  ///< fraction of the seed colour shaded by the light, [0, 1]
};

/// The extent a heap of the config's fill can have, known before it is simulated: used to refuse a
/// camera that cannot see it.
struct HeapExtentBounds {
  double minRadiusMm = 0;  ///< the heap reaches at least this far from its axis
  double minHeightMm = 0;  ///< and is at least this tall
};

/// Reads /camera of a heap config laid over its defaults, checking each value and that the camera
/// can see a heap of `bounds`: a picture narrower or lower than the heap must be, or a perspective
/// camera that stands inside it, is refused naming the key.
CameraConfig readCameraConfig(const ConfigReader& r, const HeapExtentBounds& bounds);

/// `views` equally spaced azimuths from `firstDeg` over half a turn: a view and the one opposite see
/// mirrored outlines, so half a turn covers every side of the heap.
std::vector<double> equallySpacedAzimuths(int views, double firstDeg);

/// Throws, naming the keys that moved into /camera, for a user config that still has them.
void refuseMovedCameraKeys(const nlohmann::json& user, const std::string& origin);

/// The render options of one simulated heap that reaches `reachMm` from its axis and `topMm` above
/// the plate: the camera's, the image sized to the heap where the camera leaves it open. Throws
/// std::runtime_error, naming the key, when the heap does not fit the camera's picture or the
/// perspective camera stands inside it.
image::RenderOptions heapRenderOptions(const CameraConfig& camera, double reachMm, double topMm);

}  // namespace repose::cli
