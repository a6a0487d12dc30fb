#include <cmath>
#include <stdexcept>

#include <doctest/doctest.h>

#include "repose/dem/timestep.h"

using namespace repose;

TEST_CASE("Rayleigh time step matches the formula for the paper's seed material") {
  // SH361: G 8.4 MPa, ν 0.35, ρ 461.5 kg/m³, smallest sphere r = 1 mm.
  const double expected = M_PI * 1e-3 * std::sqrt(461.5 / 8.4e6) / (0.1631 * 0.35 + 0.8766);
  CHECK(dem::rayleighTimeStep(1e-3, 461.5, 8.4e6, 0.35) == doctest::Approx(expected).epsilon(1e-14));
  CHECK(expected == doctest::Approx(2.4706e-5).epsilon(1e-4));
  // Linear in radius.
  CHECK(dem::rayleighTimeStep(2e-3, 461.5, 8.4e6, 0.35) == doctest::Approx(2 * expected));
}

TEST_CASE("Rayleigh time step rejects non-physical input") {
  CHECK_THROWS_WITH_AS(dem::rayleighTimeStep(-1e-3, 461.5, 8.4e6, 0.35), doctest::Contains("radius"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(dem::rayleighTimeStep(1e-3, 461.5, 0, 0.35), doctest::Contains("shear modulus"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(dem::rayleighTimeStep(1e-3, 461.5, 8.4e6, 0.5), doctest::Contains("Poisson"),
                       std::invalid_argument);
}
