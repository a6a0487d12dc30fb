#pragma once

#include <optional>
#include <span>
#include <string>

#include <opencv2/core/mat.hpp>

#include "repose/image/photo_file.h"

// Decoders whose library messages become a photo's warnings and errors instead of lines on
// stderr (photo_file.h). They throw std::runtime_error with a reason, without the file's name.
namespace repose::image::detail {

/// JPEG through libjpeg with an error manager of its own; EXIF orientation applied.
Photo decodeJpeg(std::span<const unsigned char> data);

/// PNG through libpng with error and warning handlers of its own, transformed to 8-bit BGR as
/// OpenCV's IMREAD_COLOR does (16 bits stripped to 8, alpha dropped, palette and gray expanded).
Photo decodePng(std::span<const unsigned char> data);

/// A reason ("truncated BMP file (20054 of 60054 bytes)") when an uncompressed BMP or a PNM file
/// holds fewer pixels than its header declares; unset for a complete file or another format.
std::optional<std::string> truncation(std::span<const unsigned char> data);

/// The EXIF orientation (1–8) in the payload of a JPEG APP1 segment ("Exif\0\0" and a TIFF
/// structure); 1 when there is none or it cannot be read.
int exifOrientation(std::span<const unsigned char> app1);

/// Turns a decoded picture upright by its EXIF orientation, as cv::imread does.
void applyExifOrientation(cv::Mat& image, int orientation);

}  // namespace repose::image::detail
