#include "image_output.h"

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "atomic_file.h"

namespace repose::cli {

void writeImageAtomically(const std::filesystem::path& target, const cv::Mat& image) {
  std::vector<unsigned char> bytes;
  const std::string ext = target.extension().string();
  bool encoded = false;
  try {
    encoded = !image.empty() && !ext.empty() && cv::imencode(ext, image, bytes);
  } catch (const cv::Exception&) {
    encoded = false;  // an extension OpenCV has no encoder for
  }
  if (!encoded) throw std::runtime_error(target.string() + ": cannot encode the image as '" + ext + "'");
  writeFileAtomically(target, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace repose::cli
