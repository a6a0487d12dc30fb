#include "repose/dem/timestep.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace repose::dem {

double rayleighTimeStep(double radius, double density, double shearModulus, double poisson) {
  auto require = [](bool ok, const char* name, double value) {
    if (!ok)
      throw std::invalid_argument(std::string("rayleighTimeStep: ") + name + " out of range: " + std::to_string(value));
  };
  require(radius > 0, "radius", radius);
  require(density > 0, "density", density);
  require(shearModulus > 0, "shear modulus", shearModulus);
  require(poisson > -1 && poisson < 0.5, "Poisson ratio", poisson);
  return std::numbers::pi * radius * std::sqrt(density / shearModulus) / (0.1631 * poisson + 0.8766);
}

}  // namespace repose::dem
