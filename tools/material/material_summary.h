#pragma once

#include <optional>
#include <string>
#include <vector>

#include "material_stats.h"
#include "material_tests.h"

// From the raw tests to the quantities the paper reports (§2.1, §3, §4.1): per-seed volume by
// eq. 1, density per immersion, E and G per compressed seed by eq. 12–14, e per drop by eq. 15,
// μ per incline test, repose angles per heap; each summarised as in Tables 2–5 after the
// paper's outlier screening.
namespace repose::cli {

/// One reported quantity: its summary after outlier removal and the rows that were removed.
struct QuantityStats {
  SampleSummary summary;
  /// CSV rows (header = 1) removed as outliers, ascending.
  std::vector<std::size_t> removedRows;
  /// Lilliefors (KS) p value; reported for the seed volume only, NaN otherwise.
  double lillieforsP = 0;
};

struct MaterialSummary {
  std::string name;
  /// Poisson ratio the Hertz formula used (an input, not measured).
  double poissonRatio = 0.35;
  /// From size.csv: volume by eq. 1 [mm³] (KS/Lilliefors and SW; no outlier removal, as the
  /// paper) and the three axes [mm].
  std::optional<QuantityStats> volumeMm3, lengthMm, widthMm, thicknessMm;
  /// From density.csv, box-plot outliers removed [kg/m³].
  std::optional<QuantityStats> densityKgM3;
  /// From compression.csv, box-plot outliers of E removed (the same seeds for G) [MPa].
  std::optional<QuantityStats> youngsModulusMpa, shearModulusMpa;
  /// From restitution.csv, per contact material, box-plot outliers removed.
  std::optional<QuantityStats> restitutionSeedSeed, restitutionSeedSteel;
  /// From friction.csv, per contact material, box-plot outliers removed.
  std::optional<QuantityStats> frictionSeedSeed, frictionSeedSteel;
  /// From repose.csv: heaps that are Mahalanobis outliers over (ρL, ρR) removed; ρ0 = (ρL + ρR)/2
  /// per heap [deg].
  std::optional<QuantityStats> reposeLeftDeg, reposeRightDeg, reposeMeanDeg;
  /// Tests that were not given, by file name ("density.csv", ...).
  std::vector<std::string> notMeasured;
};

/// Computes every quantity of the tests that are present. Physics errors (a value the
/// formulas reject) are reported with the file and row.
MaterialSummary summarizeMaterial(const MaterialTests& tests);

}  // namespace repose::cli
