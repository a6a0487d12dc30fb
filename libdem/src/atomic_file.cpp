#include "repose/dem/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

namespace repose::dem {

namespace {

std::filesystem::path temporaryFor(const std::filesystem::path& path) {
  static std::atomic<std::uint64_t> writes{0};
  auto tmp = path;
  tmp += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(writes.fetch_add(1));
  return tmp;
}

// The streams keep no reason of their own: the failed system call's errno is the reason, when it
// left one.
std::string failure(const std::filesystem::path& path, const char* what, int err) {
  return path.string() + ": " + what + (err != 0 ? ": " + std::generic_category().message(err) : std::string());
}

void removeQuietly(const std::filesystem::path& tmp) {
  std::error_code ignored;
  std::filesystem::remove(tmp, ignored);
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write) {
  const auto parent = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  std::filesystem::create_directories(parent, ec);
  if (ec) throw std::runtime_error(parent.string() + ": cannot create directory: " + ec.message());
  if (std::filesystem::is_directory(path, ec))
    throw std::runtime_error(path.string() + ": is a directory; give a file name");
  const auto tmp = temporaryFor(path);
  errno = 0;
  std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(failure(path, "cannot open for writing", errno));
  try {
    errno = 0;
    write(out);
  } catch (...) {
    out.close();
    removeQuietly(tmp);
    throw;
  }
  out.close();  // flushes; a full disk may show only here
  if (!out) {
    const int err = errno;
    removeQuietly(tmp);
    throw std::runtime_error(failure(path, "write failed", err));
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    removeQuietly(tmp);
    throw std::runtime_error(path.string() + ": cannot replace: " + ec.message());
  }
}

void writeFileAtomically(const std::filesystem::path& path, std::string_view content) {
  writeFileAtomically(
      path, [content](std::ostream& out) { out.write(content.data(), static_cast<std::streamsize>(content.size())); });
}

}  // namespace repose::dem
