#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

#include "report_section.h"

namespace repose::cli {

/// "Material and interactions": what an EDEM user types in, from the calibrated configuration
/// (WORKDIR/calibrated.json): the seed's and steel's density, shear modulus and Poisson's ratio;
/// restitution, static and rolling friction per contact pair (the calibrated ones marked); the
/// seed model (spheres or template, size, volume distribution), the fill and the time step, with
/// the time step and seed count the verification runs actually had (their result.json).
ReportSection materialSection(const nlohmann::json& report, const std::filesystem::path& workdir);

}  // namespace repose::cli
