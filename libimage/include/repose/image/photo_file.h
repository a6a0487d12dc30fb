#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace repose::image {

/// The most pixels a photo may have: 100 MP, eight times a 12-MP phone photo and as much as the
/// largest medium-format cameras give. Decoding one takes 300 MB as 8-bit BGR, and the pipeline
/// about as much again; a larger image is refused from its header, before anything is decoded.
inline constexpr std::int64_t kMaxPhotoPixels = 100'000'000;

/// A decoded photo and what the decoder had to work around.
struct Photo {
  /// 8-bit BGR.
  cv::Mat image;
  /// Damaged data the decoder read past (a corrupt JPEG segment, a damaged PNG chunk), one
  /// sentence each: part of the picture may be wrong.
  std::vector<std::string> warnings;
};

/// Reads a photo (PNG, JPEG, BMP, TIFF, PNM, WebP) as 8-bit BGR. Before decoding, the file is
/// checked: a truncated PNG or JPEG is an error instead of a half-gray picture, and an image of
/// more than kMaxPhotoPixels is refused from the size its header declares. PNG and JPEG are decoded
/// with libpng and libjpeg directly, so that their messages become the photo's warnings and errors
/// and never reach stderr; JPEG EXIF orientation is applied, as OpenCV does. Throws
/// std::runtime_error "<file>: <reason>" for a missing, unreadable, empty, truncated, oversized,
/// unknown or undecodable file and for an image with no pixels.
Photo loadPhoto(const std::filesystem::path& file);

/// loadPhoto for callers that cannot report a warning: damaged data is an error.
cv::Mat readPhoto(const std::filesystem::path& file);

/// Width and height an image file's header declares, read without decoding: PNG (IHDR), JPEG
/// (the first frame header), BMP, TIFF (the first image), PNM and WebP. Unset for another format
/// or a header that is cut short.
std::optional<cv::Size> photoHeaderSize(std::span<const unsigned char> data);

/// True for the file name extensions readPhoto is meant for (case-insensitive).
bool hasPhotoExtension(const std::filesystem::path& file);

}  // namespace repose::image
