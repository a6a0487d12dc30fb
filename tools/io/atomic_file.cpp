#include "atomic_file.h"

#include <unistd.h>
#include <fstream>
#include <stdexcept>
#include <string>

namespace repose::cli {

void writeFileAtomically(const std::filesystem::path& target, std::string_view content) {
  const auto parent = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  std::filesystem::create_directories(parent, ec);
  if (ec) throw std::runtime_error(parent.string() + ": cannot create directory: " + ec.message());
  if (std::filesystem::is_directory(target, ec))
    throw std::runtime_error(target.string() + ": is a directory; give a file name");
  auto tmp = target;
  tmp += ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(target.string() + ": cannot open for writing");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      out.close();
      std::filesystem::remove(tmp, ec);
      throw std::runtime_error(target.string() + ": write failed");
    }
  }
  std::filesystem::rename(tmp, target, ec);
  if (ec) {
    const std::string why = ec.message();  // before remove() overwrites ec ("Success")
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error(target.string() + ": cannot replace: " + why);
  }
}

}  // namespace repose::cli
