// The heap test's seed factory: seeds drawn together are the seeds drawn one at a time.
#include <gsl/gsl_rng.h>

#include <memory>
#include <vector>

#include <doctest/doctest.h>

#include "heap_config.h"
#include "heap_run.h"
#include "particle_factory.h"

using namespace repose;

namespace {

using Rng = std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)>;

Rng seededRng(unsigned long seed) {
  Rng rng(gsl_rng_alloc(gsl_rng_mt19937), &gsl_rng_free);
  gsl_rng_set(rng.get(), seed);
  return rng;
}

}  // namespace

TEST_CASE("seed factory: seeds drawn together are those drawn one at a time, types and generator state included") {
  const repose::cli::HeapConfig config =
      repose::cli::parseHeapConfig(nlohmann::json{{"seed", {{"spheres", 5}}}}, "cfg.json", "/cfgdir", {});
  const dem::ClumpShape base = repose::cli::seedShapeFor(config);
  const repose::cli::SeedFactory factory(base, config);
  constexpr std::size_t count = 40;

  dem::World oneByOne;
  const auto m1 = oneByOne.addMaterial(config.seed);
  Rng rng1 = seededRng(7);
  std::vector<repose::cli::SeedDraw> expected;
  for (std::size_t i = 0; i < count; ++i) expected.push_back(factory.draw(oneByOne, m1, rng1.get()));

  dem::WorldDef def;
  def.threads = 2;
  dem::World together(def);
  const auto m2 = together.addMaterial(config.seed);
  Rng rng2 = seededRng(7);
  const std::vector<repose::cli::SeedDraw> seeds = factory.drawMany(together, m2, rng2.get(), count);

  REQUIRE(seeds.size() == count);
  REQUIRE(together.clumpTypeCount() == oneByOne.clumpTypeCount());
  for (std::size_t i = 0; i < count; ++i) {
    CAPTURE(i);
    CHECK(seeds[i].type == expected[i].type);
    CHECK(seeds[i].lengthFactor == expected[i].lengthFactor);
    CHECK(seeds[i].shape.radii == expected[i].shape.radii);
    CHECK(seeds[i].shape.centres == expected[i].shape.centres);
    CHECK(seeds[i].orientation.coeffs() == expected[i].orientation.coeffs());
    const dem::MassProperties& a = together.clumpTypeMassProperties(seeds[i].type);
    const dem::MassProperties& b = oneByOne.clumpTypeMassProperties(expected[i].type);
    CHECK(a.mass == b.mass);
    CHECK(a.inertia == b.inertia);
  }
  // Both generators have made the same draws: their next numbers agree.
  CHECK(gsl_rng_get(rng1.get()) == gsl_rng_get(rng2.get()));
}
