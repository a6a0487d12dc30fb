#include <cstdint>

#include <opencv2/core.hpp>

#include "photo_decoders.h"

namespace repose::image::detail {

int exifOrientation(std::span<const unsigned char> d) {
  // "Exif\0\0", then a TIFF header (byte order, 42, offset of IFD0) and IFD0's 12-byte entries.
  constexpr std::size_t tiff = 6;
  if (d.size() < tiff + 8 || !std::equal(d.begin(), d.begin() + 6, "Exif\0\0")) return 1;
  const bool little = d[tiff] == 'I';
  const auto u16 = [&](std::size_t at) -> std::uint32_t {
    return little ? d[at] | d[at + 1] << 8 : d[at] << 8 | d[at + 1];
  };
  const auto u32 = [&](std::size_t at) { return little ? u16(at) | u16(at + 2) << 16 : u16(at) << 16 | u16(at + 2); };
  const std::size_t ifd = tiff + u32(tiff + 4);
  if (ifd + 2 > d.size()) return 1;
  for (std::size_t i = 0, n = u16(ifd); i < n; ++i) {
    const std::size_t entry = ifd + 2 + 12 * i;
    if (entry + 12 > d.size()) return 1;
    if (u16(entry) == 0x0112) {  // Orientation, a SHORT
      const auto value = static_cast<int>(u16(entry + 8));
      return value >= 1 && value <= 8 ? value : 1;
    }
  }
  return 1;
}

void applyExifOrientation(cv::Mat& image, int orientation) {
  // EXIF 2.3, tag 0x0112: where row 0 and column 0 of the stored picture belong.
  switch (orientation) {
    case 2:
      cv::flip(image, image, 1);
      break;
    case 3:
      cv::flip(image, image, -1);
      break;
    case 4:
      cv::flip(image, image, 0);
      break;
    case 5:
      cv::transpose(image, image);
      break;
    case 6:
      cv::rotate(image, image, cv::ROTATE_90_CLOCKWISE);
      break;
    case 7:
      cv::transpose(image, image);
      cv::flip(image, image, -1);
      break;
    case 8:
      cv::rotate(image, image, cv::ROTATE_90_COUNTERCLOCKWISE);
      break;
    default:
      break;
  }
}

}  // namespace repose::image::detail
