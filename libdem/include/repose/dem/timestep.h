#pragma once

namespace repose::dem {

/// Rayleigh wave time step [s] of the smallest sphere:
/// t_R = π R √(ρ / G) / (0.1631 ν + 0.8766).
/// radius [m] > 0, density [kg/m³] > 0, shear modulus [Pa] > 0, Poisson ratio in (-1, 0.5).
/// Throws std::invalid_argument naming the first out-of-range argument.
double rayleighTimeStep(double radius, double density, double shearModulus, double poisson);

}  // namespace repose::dem
