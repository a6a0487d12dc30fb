#include <iostream>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "heap_config.h"
#include "repose/dem/timestep.h"

namespace repose::cli {

namespace {

struct TimestepOptions {
  double radiusMm = 0;
  double densityKgM3 = 461.5;
  double shearModulusPa = 8.4e6;
  double poisson = 0.35;
  double fraction = 0.2;
  bool json = false;
};

void runTimestep(const TimestepOptions& o) {
  const double tR = dem::rayleighTimeStep(o.radiusMm * 1e-3, o.densityKgM3, o.shearModulusPa, o.poisson);
  if (o.json) {
    std::cout << nlohmann::json{{"rayleigh_s", tR}, {"fraction", o.fraction}, {"dt_s", o.fraction * tR}}.dump(2)
              << '\n';
  } else {
    std::cout << "Rayleigh time step: " << tR << " s\n"
              << "time step at " << o.fraction * 100 << " %: " << o.fraction * tR << " s\n";
  }
}

}  // namespace

void addTimestepCommand(CLI::App& app) {
  auto opts = std::make_shared<TimestepOptions>();
  auto* sub = app.add_subcommand("timestep", "Rayleigh time step of the smallest sphere of a material");
  sub->add_option("--radius-mm", opts->radiusMm, "smallest sphere radius [mm]")->required()->check(CLI::PositiveNumber);
  // The heap config's plausible ranges (docs/CONFIG.md): a unit slip is a usage error here too.
  sub->add_option("--density-kg-m3", opts->densityKgM3, "particle density [kg/m³]")
      ->capture_default_str()
      ->check(CLI::Range(kMinDensityKgM3, kMaxDensityKgM3));
  sub->add_option("--shear-modulus-pa", opts->shearModulusPa, "shear modulus [Pa]")
      ->capture_default_str()
      ->check(CLI::Range(kMinShearModulusPa, kMaxShearModulusPa));
  sub->add_option("--poisson", opts->poisson, "Poisson ratio, in (-1, 0.5)")
      ->capture_default_str()
      ->check(CLI::Range(-0.999999, 0.499999));
  sub->add_option("--fraction", opts->fraction, "fraction of the Rayleigh step to use")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  sub->add_flag("--json", opts->json, "print JSON");
  sub->callback([opts] { runTimestep(*opts); });
}

}  // namespace repose::cli
