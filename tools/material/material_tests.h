#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

// The raw physical tests `repose material` reads (Wang et al. 2022, §2.1, §3, §4.1): one CSV
// file per test, named by a TESTS.json file or found by name in a directory. Column names carry
// their units; docs/MATERIAL.md lists them. Reading checks every cell and throws
// std::runtime_error naming the file, the row (1-based, header = row 1) and the column.
namespace repose::cli {

/// A value read from a CSV cell, with the row it came from (for outlier reports).
struct RowValue {
  /// CSV row of the value, 1-based with the header as row 1.
  std::size_t row = 0;
  double value = 0;
};

/// Which surface a seed was tested against (restitution, friction).
enum class Contact { seed, steel };

/// One seed's three axes, size.csv: length_mm, width_mm, thickness_mm.
struct SeedSize {
  std::size_t row = 0;
  /// Length L, width W, thickness T [mm], > 0.
  double lengthMm = 0, widthMm = 0, thicknessMm = 0;
};

/// One immersion measurement, density.csv: mass_g, displaced_volume_cm3.
struct ImmersionTest {
  std::size_t row = 0;
  /// Sample mass [g] > 0.
  double massG = 0;
  /// Volume of liquid displaced by the sample [cm³] > 0.
  double displacedVolumeCm3 = 0;
};

/// One seed compressed in its thickness direction between parallel plates, compression.csv:
/// length_mm, width_mm, thickness_mm, load_n, deformation_mm.
struct CompressionTest {
  std::size_t row = 0;
  /// Seed axes [mm], length ≥ width ≥ thickness > 0.
  double lengthMm = 0, widthMm = 0, thicknessMm = 0;
  /// Load at the limit of cracking [N] > 0.
  double loadN = 0;
  /// Deformation at that load [mm], in (0, thickness).
  double deformationMm = 0;
};

/// One drop, restitution.csv: contact (seed|steel), drop_height_mm, rebound_height_mm.
struct DropTest {
  std::size_t row = 0;
  Contact contact = Contact::seed;
  /// Drop height h [mm] > 0.
  double dropHeightMm = 0;
  /// Highest rebound h′ [mm], in [0, h].
  double reboundHeightMm = 0;
};

/// One inclined-plane test, friction.csv: contact (seed|steel), angle_deg.
struct InclineTest {
  std::size_t row = 0;
  Contact contact = Contact::seed;
  /// Plane angle at which the sample starts to slide [deg], in [0, 90).
  double angleDeg = 0;
};

/// One physical heap, repose.csv: left_deg, right_deg, or photo (an image file the
/// `repose measure` pipeline measures; path relative to the CSV file).
struct HeapTest {
  std::size_t row = 0;
  /// Left and right repose angle [deg], in (0, 90); set after measuring when `photo` is given.
  double leftDeg = 0, rightDeg = 0;
  /// The heap photo, when the angles come from an image.
  std::optional<std::filesystem::path> photo;
  /// True once leftDeg and rightDeg hold the angles (at once for numbers, after measuring for photos).
  bool measured = false;
};

/// Everything one material's tests hold. A test that was not given is empty.
struct MaterialTests {
  /// Material (seed variety) name, e.g. "SH361".
  std::string name;
  /// Poisson ratio used by the Hertz formula, in (−1, 0.5); not measured (the paper takes 0.35).
  double poissonRatio = 0.35;
  /// The CSV file each test came from (empty when not given), for the report.
  std::filesystem::path sizeFile, densityFile, compressionFile, restitutionFile, frictionFile, reposeFile;
  std::vector<SeedSize> sizes;
  std::vector<ImmersionTest> immersions;
  std::vector<CompressionTest> compressions;
  std::vector<DropTest> drops;
  std::vector<InclineTest> inclines;
  std::vector<HeapTest> heaps;
};

/// Reads a TESTS.json file or a directory (DIR/tests.json if present, else the CSV files of
/// size.csv, density.csv, compression.csv, restitution.csv, friction.csv, repose.csv found in DIR). Throws
/// std::runtime_error naming the file, row and column of the first bad cell, or the JSON key that is wrong.
MaterialTests readMaterialTests(const std::filesystem::path& testsJsonOrDir);

/// "seed" or "steel".
const char* contactName(Contact c);

}  // namespace repose::cli
