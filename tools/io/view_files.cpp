#include "view_files.h"

#include <cmath>
#include <sstream>

namespace repose::cli {

std::string azimuthLabel(double azimuthDeg) {
  std::ostringstream s;
  if (azimuthDeg == std::round(azimuthDeg))
    s << static_cast<long long>(azimuthDeg);
  else
    s << azimuthDeg;
  return s.str();
}

std::filesystem::path viewImagePath(const std::filesystem::path& output, double azimuthDeg, bool severalViews,
                                    const std::string& suffix) {
  // append() rather than "_" + label: g++ 12 warns falsely (-Wrestrict) on the latter.
  std::string name = output.stem().string();
  if (severalViews) name.append("_").append(azimuthLabel(azimuthDeg));
  name.append(suffix).append(output.extension().string());
  return output.parent_path() / name;
}

}  // namespace repose::cli
