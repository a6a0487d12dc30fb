#include "material_photos.h"

#include <stdexcept>

#include "repose/image/heap_profile.h"
#include "repose/image/photo_file.h"

namespace repose::cli {

void measureHeapPhotos(MaterialTests& tests) {
  for (auto& h : tests.heaps) {
    if (!h.photo) continue;
    try {
      const auto m = image::measureHeap(image::readPhoto(*h.photo));
      h.leftDeg = m.leftDeg;
      h.rightDeg = m.rightDeg;
      h.measured = true;
    } catch (const std::exception& e) {
      throw std::runtime_error(tests.reposeFile.string() + ": row " + std::to_string(h.row) +
                               ", column 'photo': " + e.what());
    }
  }
}

}  // namespace repose::cli
