#include "photo_target.h"

#include <glob.h>

#include <stdexcept>

#include "photo_inputs.h"
#include "repose/image/heap_profile.h"
#include "repose/image/photo_file.h"

namespace repose::cli {

namespace fs = std::filesystem;

namespace {

bool isGlob(const std::string& s) {
  return s.find_first_of("*?[") != std::string::npos;
}

// The files a glob names, sorted (glob(3)'s order); none is an error naming the pattern.
std::vector<std::string> expandGlob(const std::string& pattern, const std::string& where) {
  glob_t g{};
  const int rc = ::glob(pattern.c_str(), 0, nullptr, &g);
  std::vector<std::string> files(g.gl_pathv, g.gl_pathv + (rc == 0 ? g.gl_pathc : 0));
  ::globfree(&g);
  if (files.empty()) throw std::runtime_error(where + ": no photo matches '" + pattern + "'");
  return files;
}

}  // namespace

std::vector<PhotoResult> measureTargetPhotos(const std::vector<std::string>& patterns, const fs::path& baseDir,
                                             const std::string& where) {
  if (patterns.empty()) throw std::runtime_error(where + ": give a photo folder, file or glob");
  std::vector<std::string> inputs;
  for (const auto& p : patterns) {
    const std::string full = (baseDir / p).lexically_normal().string();
    if (isGlob(p)) {
      for (auto& f : expandGlob(full, where)) inputs.push_back(std::move(f));
    } else {
      inputs.push_back(full);
    }
  }
  std::vector<PhotoResult> results;
  std::size_t failed = 0;
  std::string firstError;
  for (const auto& input : expandPhotoInputs(inputs)) {
    PhotoResult r{input.path.string(), std::nullopt, input.error};
    if (r.error.empty()) {
      try {
        const image::Photo photo = image::loadPhoto(input.path);
        r.measurement = image::measureHeap(photo.image);
        r.measurement->warnings.insert(r.measurement->warnings.begin(), photo.warnings.begin(), photo.warnings.end());
      } catch (const std::exception& e) {
        // loadPhoto names the file; measureHeap does not.
        r.error = std::string(e.what()).rfind(r.file, 0) == 0 ? e.what() : r.file + ": " + e.what();
      }
    }
    if (!r.measurement && failed++ == 0) firstError = r.error;
    results.push_back(std::move(r));
  }
  if (failed > 0)
    throw std::runtime_error(where + ": " + firstError +
                             (failed > 1 ? " (and " + std::to_string(failed - 1) + " more photos failed)" : ""));
  return results;
}

}  // namespace repose::cli
