#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

#include "repose/dem/clump_shape.h"

namespace repose::cli {

/// A clump template as `repose shape` writes it (seed.json; format in docs/SHAPE.md), in SI units.
struct ClumpTemplate {
  dem::ClumpShape shape;   ///< sphere centres and radii [m], in the seed's frame
  double volume = 0;       ///< volume of the union of the spheres [m³]
  double solidVolume = 0;  ///< volume of the solid the spheres fill [m³]
  nlohmann::json source;   ///< where the solid came from ({"kind": "seed" | "mesh", ...})
};

/// The template's JSON ("units": "mm", "spheres": [{"x", "y", "z", "r"}], ...); `report` holds
/// the other fields (volumes, bounding boxes, fill settings) and is merged in first.
nlohmann::json clumpTemplateJson(const dem::ClumpShape& shape, const nlohmann::json& report);

/// Reads a clump template file back (millimetres → metres). Throws std::runtime_error
/// "FILE: /spheres/3/r must be a number > 0" and the like.
ClumpTemplate readClumpTemplate(const std::filesystem::path& file);

}  // namespace repose::cli
