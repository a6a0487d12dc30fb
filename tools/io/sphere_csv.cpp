#include "sphere_csv.h"

#include <stdexcept>
#include <string>

#include "csv_table.h"

namespace repose::cli {

std::vector<image::Sphere> readSphereCsv(const std::filesystem::path& file) {
  const CsvTable t = CsvTable::read(file);
  const auto x = t.numbers("x"), y = t.numbers("y"), z = t.numbers("z"), r = t.numbers("radius");
  std::vector<image::Sphere> spheres;
  spheres.reserve(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(r[i] > 0))
      throw std::runtime_error(file.string() + ": row " + std::to_string(i + 2) +
                               ", column 'radius': must be > 0, got " + t.cell(i, t.columnIndex("radius")));
    spheres.push_back({x[i], y[i], z[i], r[i]});
  }
  if (spheres.empty()) throw std::runtime_error(file.string() + ": no spheres (only a header row)");
  return spheres;
}

}  // namespace repose::cli
