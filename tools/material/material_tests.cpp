#include "material_tests.h"

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "csv_table.h"

namespace repose::cli {

namespace fs = std::filesystem;

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// One test file being read: its parsed columns and the wording of its errors.
class TestFile {
 public:
  explicit TestFile(const fs::path& file) : file_(file), table_(CsvTable::read(file)) {}

  std::size_t rows() const { return table_.rowCount(); }
  /// CSV row number (header = 1) of data row i.
  static std::size_t csvRow(std::size_t i) { return i + 2; }

  /// Every cell of a column as a number (CsvTable names bad cells).
  std::vector<double> column(const std::string& name) const { return table_.numbers(name); }

  std::string text(std::size_t i, const std::string& name) const { return table_.cell(i, table_.columnIndex(name)); }
  bool has(const std::string& name) const { return table_.hasColumn(name); }

  /// Throws "<file>: row N, column 'c': <what>" unless ok.
  void check(bool ok, std::size_t i, const std::string& column, const std::string& what) const {
    if (!ok)
      throw std::runtime_error(file_.string() + ": row " + std::to_string(csvRow(i)) + ", column '" + column +
                               "': " + what);
  }

  void requireRows() const {
    if (rows() == 0) throw std::runtime_error(file_.string() + ": no data rows");
  }

  const fs::path& path() const { return file_; }

 private:
  fs::path file_;
  CsvTable table_;
};

void checkPositive(const TestFile& f, const std::vector<double>& v, const std::string& column,
                   const std::string& quantity) {
  for (std::size_t i = 0; i < v.size(); ++i) f.check(v[i] > 0, i, column, quantity + " must be > 0, got " + num(v[i]));
}

Contact readContact(const TestFile& f, std::size_t i) {
  const std::string s = f.text(i, "contact");
  if (s == "seed") return Contact::seed;
  if (s == "steel") return Contact::steel;
  f.check(false, i, "contact", "unknown contact material '" + s + "' (valid: seed, steel)");
  return Contact::seed;
}

std::vector<SeedSize> readSizes(const fs::path& file) {
  const TestFile f(file);
  f.requireRows();
  const auto L = f.column("length_mm"), W = f.column("width_mm"), T = f.column("thickness_mm");
  checkPositive(f, L, "length_mm", "length");
  checkPositive(f, W, "width_mm", "width");
  checkPositive(f, T, "thickness_mm", "thickness");
  std::vector<SeedSize> out;
  for (std::size_t i = 0; i < f.rows(); ++i) out.push_back({TestFile::csvRow(i), L[i], W[i], T[i]});
  return out;
}

std::vector<ImmersionTest> readImmersions(const fs::path& file) {
  const TestFile f(file);
  f.requireRows();
  const auto m = f.column("mass_g"), v = f.column("displaced_volume_cm3");
  checkPositive(f, m, "mass_g", "mass");
  checkPositive(f, v, "displaced_volume_cm3", "displaced volume");
  std::vector<ImmersionTest> out;
  for (std::size_t i = 0; i < f.rows(); ++i) out.push_back({TestFile::csvRow(i), m[i], v[i]});
  return out;
}

std::vector<CompressionTest> readCompressions(const fs::path& file) {
  const TestFile f(file);
  f.requireRows();
  const auto L = f.column("length_mm"), W = f.column("width_mm"), T = f.column("thickness_mm");
  const auto F = f.column("load_n"), d = f.column("deformation_mm");
  checkPositive(f, T, "thickness_mm", "thickness");
  checkPositive(f, F, "load_n", "load");
  std::vector<CompressionTest> out;
  for (std::size_t i = 0; i < f.rows(); ++i) {
    f.check(W[i] >= T[i], i, "width_mm", "width " + num(W[i]) + " mm is less than the thickness " + num(T[i]) + " mm");
    f.check(L[i] >= W[i], i, "length_mm", "length " + num(L[i]) + " mm is less than the width " + num(W[i]) + " mm");
    f.check(d[i] > 0, i, "deformation_mm", "deformation must be > 0, got " + num(d[i]));
    f.check(d[i] < T[i], i, "deformation_mm",
            "deformation " + num(d[i]) + " mm is not less than the thickness " + num(T[i]) + " mm");
    out.push_back({TestFile::csvRow(i), L[i], W[i], T[i], F[i], d[i]});
  }
  return out;
}

std::vector<DropTest> readDrops(const fs::path& file) {
  const TestFile f(file);
  f.requireRows();
  const auto h = f.column("drop_height_mm"), r = f.column("rebound_height_mm");
  checkPositive(f, h, "drop_height_mm", "drop height");
  std::vector<DropTest> out;
  for (std::size_t i = 0; i < f.rows(); ++i) {
    const Contact c = readContact(f, i);
    f.check(r[i] >= 0, i, "rebound_height_mm", "rebound height must be >= 0, got " + num(r[i]));
    f.check(r[i] <= h[i], i, "rebound_height_mm",
            "rebound height " + num(r[i]) + " mm is above the drop height " + num(h[i]) + " mm (h' <= h)");
    out.push_back({TestFile::csvRow(i), c, h[i], r[i]});
  }
  return out;
}

std::vector<InclineTest> readInclines(const fs::path& file) {
  const TestFile f(file);
  f.requireRows();
  const auto a = f.column("angle_deg");
  std::vector<InclineTest> out;
  for (std::size_t i = 0; i < f.rows(); ++i) {
    const Contact c = readContact(f, i);
    f.check(a[i] >= 0 && a[i] < 90, i, "angle_deg", "angle must be in [0, 90) degrees, got " + num(a[i]));
    out.push_back({TestFile::csvRow(i), c, a[i]});
  }
  return out;
}

std::vector<HeapTest> readHeaps(const fs::path& file) {
  const TestFile f(file);
  f.requireRows();
  std::vector<HeapTest> out;
  if (f.has("photo")) {
    for (std::size_t i = 0; i < f.rows(); ++i) {
      const std::string p = f.text(i, "photo");
      f.check(!p.empty(), i, "photo", "empty cell");
      HeapTest h;
      h.row = TestFile::csvRow(i);
      h.photo = fs::path(p).is_absolute() ? fs::path(p) : file.parent_path() / p;
      out.push_back(h);
    }
    return out;
  }
  const auto l = f.column("left_deg"), r = f.column("right_deg");
  for (std::size_t i = 0; i < f.rows(); ++i) {
    f.check(l[i] > 0 && l[i] < 90, i, "left_deg", "angle must be in (0, 90) degrees, got " + num(l[i]));
    f.check(r[i] > 0 && r[i] < 90, i, "right_deg", "angle must be in (0, 90) degrees, got " + num(r[i]));
    out.push_back({TestFile::csvRow(i), l[i], r[i], std::nullopt, true});
  }
  return out;
}

// The CSV files of one material, by test.
struct TestFiles {
  fs::path size, density, compression, restitution, friction, repose;
};

void readAll(MaterialTests& t, const TestFiles& files) {
  if (!files.size.empty()) t.sizes = readSizes(t.sizeFile = files.size);
  if (!files.density.empty()) t.immersions = readImmersions(t.densityFile = files.density);
  if (!files.compression.empty()) t.compressions = readCompressions(t.compressionFile = files.compression);
  if (!files.restitution.empty()) t.drops = readDrops(t.restitutionFile = files.restitution);
  if (!files.friction.empty()) t.inclines = readInclines(t.frictionFile = files.friction);
  if (!files.repose.empty()) t.heaps = readHeaps(t.reposeFile = files.repose);
}

MaterialTests fromJson(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open for reading");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error(file.string() + ": not valid JSON: " + e.what());
  }
  if (!j.is_object()) throw std::runtime_error(file.string() + ": expected a JSON object");
  MaterialTests t;
  t.name = file.parent_path().filename().string();
  TestFiles files;
  const fs::path base = file.parent_path();
  const auto pathOf = [&](const std::string& key, const nlohmann::json& v) {
    if (!v.is_string()) throw std::runtime_error(file.string() + ": /" + key + ": expected a file name (string)");
    const fs::path p = v.get<std::string>();
    const fs::path full = p.is_absolute() ? p : base / p;
    if (!fs::exists(full)) throw std::runtime_error(file.string() + ": /" + key + ": no such file: " + full.string());
    return full;
  };
  for (const auto& [key, v] : j.items()) {
    if (key == "name") {
      if (!v.is_string()) throw std::runtime_error(file.string() + ": /name: expected a string");
      t.name = v.get<std::string>();
    } else if (key == "poisson_ratio") {
      if (!v.is_number() || v.get<double>() <= -1 || v.get<double>() >= 0.5)
        throw std::runtime_error(file.string() + ": /poisson_ratio: expected a number in (-1, 0.5)");
      t.poissonRatio = v.get<double>();
    } else if (key == "size") {
      files.size = pathOf(key, v);
    } else if (key == "density") {
      files.density = pathOf(key, v);
    } else if (key == "compression") {
      files.compression = pathOf(key, v);
    } else if (key == "restitution") {
      files.restitution = pathOf(key, v);
    } else if (key == "friction") {
      files.friction = pathOf(key, v);
    } else if (key == "repose") {
      files.repose = pathOf(key, v);
    } else if (key != "comment") {
      throw std::runtime_error(file.string() + ": /" + key +
                               ": unknown key (valid: name, poisson_ratio, size, density, compression, restitution, "
                               "friction, repose, comment)");
    }
  }
  readAll(t, files);
  return t;
}

}  // namespace

const char* contactName(Contact c) {
  return c == Contact::seed ? "seed" : "steel";
}

MaterialTests readMaterialTests(const fs::path& input) {
  if (!fs::exists(input)) throw std::runtime_error(input.string() + ": no such file or directory");
  if (!fs::is_directory(input)) return fromJson(input);
  if (fs::exists(input / "tests.json")) return fromJson(input / "tests.json");
  MaterialTests t;
  const fs::path dir = fs::absolute(input).lexically_normal();
  t.name = (dir.has_filename() ? dir : dir.parent_path()).filename().string();
  const auto found = [&](const char* name) { return fs::exists(input / name) ? input / name : fs::path(); };
  TestFiles files{found("size.csv"),        found("density.csv"),  found("compression.csv"),
                  found("restitution.csv"), found("friction.csv"), found("repose.csv")};
  readAll(t, files);
  if (t.sizeFile.empty() && t.densityFile.empty() && t.compressionFile.empty() && t.restitutionFile.empty() &&
      t.frictionFile.empty() && t.reposeFile.empty())
    throw std::runtime_error(input.string() +
                             ": no tests.json and none of size.csv, density.csv, compression.csv, restitution.csv, "
                             "friction.csv, repose.csv");
  return t;
}

}  // namespace repose::cli
