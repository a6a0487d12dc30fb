#pragma once

#include <filesystem>

#include <opencv2/core/mat.hpp>

namespace repose::cli {

/// Encodes `image` in memory in the format its extension names (.png, .jpg, ...; OpenCV's
/// encoders) and writes it with writeFileAtomically, so a reader never sees half an image.
/// Throws std::runtime_error naming the file.
void writeImageAtomically(const std::filesystem::path& target, const cv::Mat& image);

}  // namespace repose::cli
