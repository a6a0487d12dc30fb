#pragma once

#include "material_tests.h"

namespace repose::cli {

/// Measures every heap of `tests` that names a photo with the `repose measure` pipeline
/// (image::measureHeap with its default options, the paper's procedure of §4.1, Fig. 10) and
/// stores its left and right angle. Errors name the CSV file, the row and the photo.
void measureHeapPhotos(MaterialTests& tests);

}  // namespace repose::cli
