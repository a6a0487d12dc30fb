#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "atomic_file.h"
#include "clump_preview.h"
#include "clump_template_io.h"
#include "commands.h"
#include "config_reader.h"
#include "errors.h"
#include "json_config.h"
#include "mesh_loader.h"
#include "repose/dem/seed_shape.h"
#include "repose/dem/sphere_fill.h"
#include "repose/dem/surface_extraction.h"
#include "stl_writer.h"

namespace repose::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct ShapeOptions {
  std::string config;
  std::optional<int> spheres;
  std::string output;
  std::string stl, png;
  std::optional<double> lengthMm, widthMm, thicknessMm;
  std::optional<int> voxels;
  std::optional<double> minRadiusMm;
  bool json = false;
};

// A seed's sizes from a fine powder grain to a boulder [mm]: beyond them a value is a typo or a
// unit slip (1e9 mm is 1000 km).
constexpr double kMinSizeMm = 0.01, kMaxSizeMm = 1000;
// The fewest voxels across the thickness a fill can resolve: with less than 2 the grid laid along
// the length misses the solid (a 1e9 mm seed 4.64 mm thick gave "error +52481315528642 %").
constexpr double kMinVoxelsAcross = 2;

// What to fill, read from the config or the size flags.
struct ShapeSource {
  std::optional<dem::SeedShapeDef> seed;
  std::optional<dem::TriangleMesh> mesh;
  json description;  // "source" in the template
  int spheres = 0;   // 0: not given
  int voxels = 120;
  double minRadius = 0;  // [m]
  double outsideWeight = 1;
};

// Reads a number at object[key]; `check` says what a valid value is.
double readNumber(const json& object, const json::json_pointer& where, const char* key, const fs::path& file,
                  bool positive) {
  const auto at = (where / key).to_string();
  const auto& v = object.at(key);
  if (!v.is_number()) throw std::runtime_error(file.string() + ": " + at + " must be a number (got " + v.dump() + ")");
  const double x = v.get<double>();
  if (positive ? !(x > 0) : !(x >= 0))
    throw std::runtime_error(file.string() + ": " + at + (positive ? " must be > 0" : " must be ≥ 0") + " (got " +
                             v.dump() + ")");
  return x;
}

void readSeed(const json& s, const fs::path& file, ShapeSource& src) {
  const json::json_pointer at("/seed");
  requireKnownKeys(s, at,
                   {"length_mm", "width_mm", "thickness_mm", "section_exponent", "width_blunt_exponent",
                    "width_tip_exponent", "thickness_blunt_exponent", "thickness_tip_exponent"},
                   file);
  dem::SeedShapeDef def;
  for (const char* key : {"length_mm", "width_mm", "thickness_mm"})
    if (!s.contains(key)) throw std::runtime_error(file.string() + ": " + (at / key).to_string() + " is missing");
  def.length = 1e-3 * readNumber(s, at, "length_mm", file, true);
  def.width = 1e-3 * readNumber(s, at, "width_mm", file, true);
  def.thickness = 1e-3 * readNumber(s, at, "thickness_mm", file, true);
  const std::pair<const char*, double*> optional[] = {{"section_exponent", &def.sectionExponent},
                                                      {"width_blunt_exponent", &def.widthBluntExponent},
                                                      {"width_tip_exponent", &def.widthTipExponent},
                                                      {"thickness_blunt_exponent", &def.thicknessBluntExponent},
                                                      {"thickness_tip_exponent", &def.thicknessTipExponent}};
  for (const auto& [key, field] : optional)
    if (s.contains(key)) *field = readNumber(s, at, key, file, true);
  src.seed = def;
}

json describeSeed(const dem::SeedShapeDef& d) {
  return {{"kind", "seed"},
          {"length_mm", 1e3 * d.length},
          {"width_mm", 1e3 * d.width},
          {"thickness_mm", 1e3 * d.thickness},
          {"section_exponent", d.sectionExponent},
          {"width_blunt_exponent", d.widthBluntExponent},
          {"width_tip_exponent", d.widthTipExponent},
          {"thickness_blunt_exponent", d.thicknessBluntExponent},
          {"thickness_tip_exponent", d.thicknessTipExponent}};
}

ShapeSource readConfig(const fs::path& file) {
  const json config = readJsonFile(file);
  requireKnownKeys(config, json::json_pointer(), {"description", "seed", "mesh", "fill"}, file);
  ShapeSource src;
  if (config.contains("seed") == config.contains("mesh"))
    throw std::runtime_error(file.string() + ": give exactly one of /seed and /mesh");
  if (config.contains("seed")) {
    readSeed(config["seed"], file, src);
  } else {
    const auto& m = config["mesh"];
    const json::json_pointer at("/mesh");
    requireKnownKeys(m, at, {"file", "scale_to_mm"}, file);
    if (!m.contains("file") || !m["file"].is_string())
      throw std::runtime_error(file.string() + ": /mesh/file must be a file name");
    const double mmPerUnit = m.contains("scale_to_mm") ? readNumber(m, at, "scale_to_mm", file, true) : 1.0;
    // Relative mesh paths are relative to the config file, so a config travels with its mesh.
    fs::path meshFile = m["file"].get<std::string>();
    if (meshFile.is_relative()) meshFile = file.parent_path() / meshFile;
    src.mesh = loadClosedMesh(meshFile, 1e-3 * mmPerUnit);
    src.description = {{"kind", "mesh"}, {"file", meshFile.string()}, {"scale_to_mm", mmPerUnit}};
  }
  if (config.contains("fill")) {
    const auto& f = config["fill"];
    const json::json_pointer at("/fill");
    requireKnownKeys(f, at, {"spheres", "voxels_along_length", "min_radius_mm", "outside_weight"}, file);
    if (f.contains("spheres")) src.spheres = static_cast<int>(readNumber(f, at, "spheres", file, true));
    if (f.contains("voxels_along_length"))
      src.voxels = static_cast<int>(readNumber(f, at, "voxels_along_length", file, true));
    if (f.contains("min_radius_mm")) src.minRadius = 1e-3 * readNumber(f, at, "min_radius_mm", file, false);
    if (f.contains("outside_weight")) src.outsideWeight = readNumber(f, at, "outside_weight", file, false);
  }
  return src;
}

// The seed model's axes, as `repose material` takes them: the length (x, along which the grid
// counts its voxels) the longest side, the width the middle one, the thickness the shortest.
// Returns what is wrong, naming the sizes as `names` ({length, width, thickness}) says; empty when
// nothing is.
std::string seedSizeProblem(const dem::SeedShapeDef& d, int voxels, const std::array<std::string, 3>& names) {
  const std::array<double, 3> mm{1e3 * d.length, 1e3 * d.width, 1e3 * d.thickness};
  auto shown = [&](std::size_t i) { return names[i] + " " + formatNumber(mm[i]); };
  for (std::size_t i = 0; i < 3; ++i)
    if (!(mm[i] >= kMinSizeMm && mm[i] <= kMaxSizeMm))
      return shown(i) + " mm is outside " + formatNumber(kMinSizeMm) + " … " + formatNumber(kMaxSizeMm) + " mm";
  if (mm[1] > mm[0] || mm[2] > mm[1])
    return shown(0) + ", " + shown(1) + ", " + shown(2) +
           " mm: the length must be the longest side and the thickness the shortest (L >= W >= T)";
  const double across = mm[2] * voxels / mm[0];
  if (across < kMinVoxelsAcross)
    return shown(2) + " mm spans " + formatNumber(across) + " of the " + std::to_string(voxels) +
           " voxels along the length (at least " + formatNumber(kMinVoxelsAcross) +
           " needed): raise the voxel count (at most 400) or give a less elongated seed";
  return {};
}

ShapeSource sourceFrom(const ShapeOptions& o) {
  const bool sizeFlags = o.lengthMm || o.widthMm || o.thicknessMm;
  if (o.config.empty() == !sizeFlags)
    throw UsageError("give either CONFIG.json or --length-mm, --width-mm and --thickness-mm");
  ShapeSource src;
  if (sizeFlags) {
    if (!(o.lengthMm && o.widthMm && o.thicknessMm))
      throw UsageError("--length-mm, --width-mm and --thickness-mm go together");
    dem::SeedShapeDef def;
    def.length = 1e-3 * *o.lengthMm;
    def.width = 1e-3 * *o.widthMm;
    def.thickness = 1e-3 * *o.thicknessMm;
    src.seed = def;
  } else {
    src = readConfig(o.config);
  }
  if (src.seed) {
    dem::validate(*src.seed);
    src.description = describeSeed(*src.seed);
  }
  if (o.spheres) src.spheres = *o.spheres;
  if (o.voxels) src.voxels = *o.voxels;
  if (o.minRadiusMm) src.minRadius = 1e-3 * *o.minRadiusMm;
  if (src.spheres == 0) throw UsageError("give the sphere count: --spheres N (or /fill/spheres in the config)");
  if (src.spheres < 5 || src.spheres > 300)
    throw UsageError("sphere count must be in 5 … 300 (got " + std::to_string(src.spheres) + ")");
  if (src.voxels < 16 || src.voxels > 400)
    throw UsageError("voxels along the length must be in 16 … 400 (got " + std::to_string(src.voxels) + ")");
  if (src.seed) {
    const bool fromFlags = o.config.empty();
    const std::string problem =
        fromFlags ? seedSizeProblem(*src.seed, src.voxels, {"--length-mm", "--width-mm", "--thickness-mm"})
                  : seedSizeProblem(*src.seed, src.voxels, {"/seed/length_mm", "/seed/width_mm", "/seed/thickness_mm"});
    if (!problem.empty()) {
      if (fromFlags) throw UsageError(problem);
      throw std::runtime_error(o.config + ": " + problem);
    }
  }
  return src;
}

fs::path besideOutput(const std::string& output, const std::string& given, const char* extension) {
  if (!given.empty()) return given;
  return fs::path(output).replace_extension(extension);
}

json sizeJson(const Eigen::Vector3d& sizeMetres) {
  return {{"x", 1e3 * sizeMetres.x()}, {"y", 1e3 * sizeMetres.y()}, {"z", 1e3 * sizeMetres.z()}};
}

// The solid to fill: on a grid, with its exact volume, its target bounding box and its surface.
struct Solid {
  dem::VoxelGrid grid;
  double volume = 0;
  Eigen::Vector3d lower, upper;
  dem::TriangleMesh surface;
};

Solid solidOf(const ShapeSource& src) {
  Solid s;
  if (src.seed) {
    s.grid = dem::voxeliseSeed(*src.seed, src.voxels);
    s.volume = dem::seedVolume(*src.seed);
    s.upper = 0.5 * Eigen::Vector3d(src.seed->length, src.seed->width, src.seed->thickness);
    s.lower = -s.upper;
    s.surface = dem::extractSurface(s.grid);
  } else {
    s.grid = dem::voxeliseMesh(*src.mesh, src.voxels);
    s.volume = dem::meshVolume(*src.mesh);
    dem::meshBounds(*src.mesh, s.lower, s.upper);
    s.surface = *src.mesh;
  }
  return s;
}

json shapeReport(const ShapeSource& src, const Solid& solid, const dem::SphereFillOptions& fill,
                 const dem::SphereFillResult& filled, const dem::ClumpMeasures& measures, double seconds) {
  const Eigen::Vector3d bbox = measures.upper - measures.lower, target = solid.upper - solid.lower;
  const auto& grid = solid.grid;
  json report = {
      {"source", src.description},
      {"volume_mm3", 1e9 * measures.unionVolume},
      {"solid_volume_mm3", 1e9 * solid.volume},
      {"volume_error_pct", 100 * (measures.unionVolume / solid.volume - 1)},
      {"bbox_mm", sizeJson(bbox)},
      {"target_mm", sizeJson(target)},
      {"bbox_error_pct",
       {{"x", 100 * (bbox.x() / target.x() - 1)},
        {"y", 100 * (bbox.y() / target.y() - 1)},
        {"z", 100 * (bbox.z() / target.z() - 1)}}},
      {"min_radius_mm", 1e3 * measures.minRadius},
      {"max_radius_mm", 1e3 * measures.maxRadius},
      {"fill",
       {{"voxel_mm", 1e3 * grid.voxelSize},
        {"voxels_along_length", src.voxels},
        {"grid", {grid.count.x(), grid.count.y(), grid.count.z()}},
        {"solid_voxels", filled.solidVoxels},
        {"missed_pct", 100.0 * filled.missedVoxels / filled.solidVoxels},
        {"excess_pct", 100.0 * filled.excessVoxels / filled.solidVoxels},
        {"outside_weight", fill.outsideWeight},
        {"protrusion_steps", fill.protrusionSteps},
        {"min_radius_mm", 1e3 * fill.minRadius},
        {"seconds", seconds}}},
  };
  if (src.seed) {
    const double eq1 = dem::seedVolumeEq1(src.seed->length, src.seed->width, src.seed->thickness);
    report["eq1_volume_mm3"] = 1e9 * eq1;
    report["solid_vs_eq1_pct"] = 100 * (solid.volume / eq1 - 1);
  }
  return report;
}

void printShape(const ShapeSource& src, const Solid& solid, const dem::ClumpMeasures& measures, const json& report) {
  const auto& grid = solid.grid;
  const Eigen::Vector3d bbox = measures.upper - measures.lower, target = solid.upper - solid.lower;
  std::printf("%d spheres in %.2f s (grid %d x %d x %d, voxel %.3f mm)\n", src.spheres,
              report["fill"]["seconds"].get<double>(), grid.count.x(), grid.count.y(), grid.count.z(),
              1e3 * grid.voxelSize);
  std::printf("volume: clump %.2f mm3, solid %.2f mm3, error %+.2f %%\n", 1e9 * measures.unionVolume,
              1e9 * solid.volume, report["volume_error_pct"].get<double>());
  if (src.seed)
    std::printf("solid vs paper's Eq. 1 (%.2f mm3): %+.2f %%\n", report["eq1_volume_mm3"].get<double>(),
                report["solid_vs_eq1_pct"].get<double>());
  std::printf("bounding box: clump %.2f x %.2f x %.2f mm, target %.2f x %.2f x %.2f mm\n", 1e3 * bbox.x(),
              1e3 * bbox.y(), 1e3 * bbox.z(), 1e3 * target.x(), 1e3 * target.y(), 1e3 * target.z());
  std::printf("sphere radius: min %.3f mm, max %.3f mm\n", 1e3 * measures.minRadius, 1e3 * measures.maxRadius);
}

void runShape(const ShapeOptions& o) {
  const ShapeSource src = sourceFrom(o);
  const auto start = std::chrono::steady_clock::now();
  const Solid solid = solidOf(src);
  dem::SphereFillOptions fill;
  fill.sphereCount = src.spheres;
  fill.minRadius = src.minRadius;
  fill.outsideWeight = src.outsideWeight;
  const auto filled = dem::fillSpheres(solid.grid, fill);
  // The union is measured on a grid twice as fine as the fill's, independent of it.
  const auto measures = dem::measureClump(filled.shape, solid.grid.voxelSize / 2);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  json report = shapeReport(src, solid, fill, filled, measures, seconds);

  // Everything is computed; only now are files written (each atomically).
  const fs::path templateFile = o.output, stlFile = besideOutput(o.output, o.stl, ".stl"),
                 pngFile = besideOutput(o.output, o.png, ".png");
  char caption[160];
  std::snprintf(caption, sizeof caption, "%d spheres, volume error %+.2f %%, r_min %.3f mm", src.spheres,
                report["volume_error_pct"].get<double>(), 1e3 * measures.minRadius);
  const auto png = clumpPreviewPng(filled.shape, solid.lower, solid.upper, caption);
  writeFileAtomically(pngFile, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
  writeFileAtomically(stlFile, binaryStl(solid.surface, 1e3, "repose shape: solid [mm]"));
  writeFileAtomically(templateFile, clumpTemplateJson(filled.shape, report).dump(2) + "\n");

  if (o.json) {
    report["files"] = {{"template", templateFile.string()}, {"stl", stlFile.string()}, {"png", pngFile.string()}};
    std::cout << report.dump(2) << '\n';
    return;
  }
  printShape(src, solid, measures, report);
  std::printf("wrote %s, %s, %s\n", templateFile.c_str(), stlFile.c_str(), pngFile.c_str());
}

}  // namespace

void addShapeCommand(CLI::App& app) {
  auto opts = std::make_shared<ShapeOptions>();
  auto* sub = app.add_subcommand("shape", "Fill a seed solid or a closed surface mesh with spheres (a clump template)");
  sub->add_option("config", opts->config, "shape config (JSON: {\"seed\": {...}} or {\"mesh\": {...}})")
      ->check(CLI::ExistingFile);
  sub->add_option("--spheres", opts->spheres, "number of spheres, 5 … 300");
  sub->add_option("-o,--output", opts->output, "clump template to write (JSON)")->required();
  sub->add_option("--stl", opts->stl, "STL of the solid [mm] (default: output with .stl)");
  sub->add_option("--png", opts->png, "preview image (default: output with .png)");
  // Ranges, not CLI::PositiveNumber, whose message prints DBL_MAX in full.
  sub->add_option("--length-mm", opts->lengthMm, "seed length L [mm], the longest side, instead of a config")
      ->check(CLI::Range(kMinSizeMm, kMaxSizeMm));
  sub->add_option("--width-mm", opts->widthMm, "seed width W [mm], W <= L")->check(CLI::Range(kMinSizeMm, kMaxSizeMm));
  sub->add_option("--thickness-mm", opts->thicknessMm, "seed thickness T [mm], T <= W")
      ->check(CLI::Range(kMinSizeMm, kMaxSizeMm));
  sub->add_option("--voxels", opts->voxels, "voxels along the length (longest side), 16 … 400 (default 120)");
  sub->add_option("--min-radius-mm", opts->minRadiusMm, "smallest sphere radius allowed [mm] (default 0)")
      ->check(CLI::Range(0.0, kMaxSizeMm));
  sub->add_flag("--json", opts->json, "print the report as JSON");
  sub->callback([opts] { runShape(*opts); });
}

}  // namespace repose::cli
