#include "photo_inputs.h"

#include <algorithm>

#include "repose/image/photo_file.h"

namespace repose::cli {

std::vector<PhotoInput> expandPhotoInputs(const std::vector<std::string>& inputs) {
  std::vector<PhotoInput> photos;
  for (const auto& input : inputs) {
    const std::filesystem::path p(input);
    std::error_code ec;
    if (!std::filesystem::is_directory(p, ec)) {
      photos.push_back({p, {}});
      continue;
    }
    std::vector<std::filesystem::path> found;
    for (auto it = std::filesystem::directory_iterator(p, ec); !ec && it != std::filesystem::directory_iterator();
         it.increment(ec))
      if (it->is_regular_file() && image::hasPhotoExtension(it->path())) found.push_back(it->path());
    if (ec) {
      photos.push_back({p, input + ": cannot list directory: " + ec.message()});
      continue;
    }
    if (found.empty()) {
      photos.push_back({p, input + ": directory holds no image files (.png, .jpg, .tif, ...)"});
      continue;
    }
    std::sort(found.begin(), found.end());
    for (auto& f : found) photos.push_back({std::move(f), {}});
  }
  return photos;
}

}  // namespace repose::cli
