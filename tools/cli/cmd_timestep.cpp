#include <filesystem>
#include <iostream>
#include <optional>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "errors.h"
#include "heap_config.h"
#include "heap_run.h"
#include "particle_factory.h"
#include "repose/dem/timestep.h"

namespace repose::cli {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct TimestepOptions {
  std::optional<double> radiusMm;
  std::optional<double> densityKgM3, shearModulusPa, poisson;
  std::string material, clumpTemplate;
  std::optional<int> spheres;
  double fraction = 0.2;
  bool json = false;
};

// The heap config the time step is taken from: the material file and the clump template (as
// `repose simulate` reads them through /material_file and /seed/template_file), with the
// options given on the command line over them.
HeapConfig timestepConfig(const TimestepOptions& o) {
  json c = json::object();
  if (!o.material.empty()) c["material_file"] = fs::absolute(o.material).string();
  if (!o.clumpTemplate.empty()) c["seed"]["template_file"] = fs::absolute(o.clumpTemplate).string();
  if (o.spheres) c["seed"]["spheres"] = *o.spheres;
  if (o.densityKgM3) c["seed_material"]["density_kg_m3"] = *o.densityKgM3;
  if (o.shearModulusPa) c["seed_material"]["shear_modulus_pa"] = *o.shearModulusPa;
  if (o.poisson) c["seed_material"]["poisson_ratio"] = *o.poisson;
  return parseHeapConfig(c, "repose timestep", fs::path(), {}, "timestep");
}

void runTimestep(const TimestepOptions& o) {
  if (!o.radiusMm && o.material.empty() && o.clumpTemplate.empty())
    throw UsageError("timestep: give --radius-mm, or --material and/or --template to take it from the seeds");
  if (o.spheres && !o.clumpTemplate.empty())
    throw UsageError("timestep: --spheres is the default seed's sphere count; a --template has its own spheres");
  const HeapConfig config = timestepConfig(o);
  // The smallest sphere of the smallest seed the volume distribution draws, as `repose simulate`
  // takes it, unless given.
  double radius = 0;
  if (o.radiusMm) {
    radius = 1e-3 * *o.radiusMm;
  } else {
    const dem::ClumpShape shape = seedShapeFor(config);
    radius = SeedFactory(shape, config).smallestRadius();
  }
  const auto& m = config.seed;
  const double tR = dem::rayleighTimeStep(radius, m.density, m.shearModulus, m.poisson);
  if (o.json) {
    std::cout << json{{"smallest_radius_mm", 1e3 * radius}, {"density_kg_m3", m.density},
                      {"shear_modulus_pa", m.shearModulus}, {"poisson_ratio", m.poisson},
                      {"rayleigh_time_step_s", tR},         {"time_step_fraction", o.fraction},
                      {"time_step_s", o.fraction * tR}}
                     .dump(2)
              << '\n';
  } else {
    std::cout << "smallest sphere radius: " << 1e3 * radius << " mm (density " << m.density << " kg/m3, G "
              << m.shearModulus << " Pa, Poisson " << m.poisson << ")\n"
              << "Rayleigh time step: " << tR << " s\n"
              << "time step at " << o.fraction * 100 << " %: " << o.fraction * tR << " s\n";
  }
}

}  // namespace

void addTimestepCommand(CLI::App& app) {
  auto opts = std::make_shared<TimestepOptions>();
  auto* sub = app.add_subcommand("timestep", "Rayleigh time step of the smallest sphere of a material");
  sub->add_option("--material", opts->material, "material file (`repose material`'s output): density, G, Poisson")
      ->check(CLI::ExistingFile);
  sub->add_option("--template", opts->clumpTemplate, "clump template (`repose shape`'s seed.json): the spheres")
      ->check(CLI::ExistingFile);
  sub->add_option("--spheres", opts->spheres, "spheres of the default seed, without --template (default 10)")
      ->check(CLI::Range(5, 300));
  sub->add_option("--radius-mm", opts->radiusMm, "smallest sphere radius [mm] (default: from the seeds)")
      ->check(CLI::PositiveNumber);
  // The heap config's plausible ranges (docs/CONFIG.md): a unit slip is a usage error here too.
  sub->add_option("--density-kg-m3", opts->densityKgM3, "particle density [kg/m³] (default: the material's, or 461.5)")
      ->check(CLI::Range(kMinDensityKgM3, kMaxDensityKgM3));
  sub->add_option("--shear-modulus-pa", opts->shearModulusPa, "shear modulus [Pa] (default: the material's, or 8.4e6)")
      ->check(CLI::Range(kMinShearModulusPa, kMaxShearModulusPa));
  sub->add_option("--poisson", opts->poisson, "Poisson ratio, in (-1, 0.5) (default: the material's, or 0.35)")
      ->check(CLI::Range(-0.999999, 0.499999));
  sub->add_option("--fraction", opts->fraction, "fraction of the Rayleigh step to use")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  sub->add_flag("--json", opts->json, "print JSON");
  sub->callback([opts] { runTimestep(*opts); });
}

}  // namespace repose::cli
