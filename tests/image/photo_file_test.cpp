#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <opencv2/imgcodecs.hpp>

#include "repose/image/photo_file.h"

namespace {

std::filesystem::path scratchDir() {
  const auto d = std::filesystem::temp_directory_path() / ("repose-photo-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d;
}

void writeBytes(const std::filesystem::path& p, const std::vector<unsigned char>& bytes, std::size_t keep) {
  std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), static_cast<long>(keep));
}

std::string errorOf(const std::filesystem::path& p) {
  try {
    image::readPhoto(p);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("photo file: PNG and JPEG read back, bad files give one clear error each") {
  const auto dir = scratchDir();
  cv::Mat img(60, 80, CV_8UC3, cv::Scalar(10, 120, 230));
  std::vector<unsigned char> png, jpg;
  cv::imencode(".png", img, png);
  cv::imencode(".jpg", img, jpg);
  writeBytes(dir / "ok.png", png, png.size());
  writeBytes(dir / "ok.jpg", jpg, jpg.size());
  CHECK(image::readPhoto(dir / "ok.png").size() == cv::Size(80, 60));
  CHECK(image::readPhoto(dir / "ok.jpg").channels() == 3);

  writeBytes(dir / "cut.png", png, png.size() / 2);
  writeBytes(dir / "cut.jpg", jpg, jpg.size() / 2);
  writeBytes(dir / "empty.png", png, 0);
  std::ofstream(dir / "text.png") << "not an image at all\n";
  CHECK(errorOf(dir / "cut.png") == (dir / "cut.png").string() + ": truncated PNG file (no IEND chunk)");
  CHECK(errorOf(dir / "cut.jpg") == (dir / "cut.jpg").string() + ": truncated JPEG file (no end-of-image marker)");
  CHECK(errorOf(dir / "empty.png") == (dir / "empty.png").string() + ": empty file");
  CHECK(errorOf(dir / "text.png").find("not an image file") != std::string::npos);
  CHECK(errorOf(dir / "missing.png") == (dir / "missing.png").string() + ": no such file");
  CHECK(errorOf(dir) == dir.string() + ": is a directory");
  std::filesystem::remove_all(dir);
}

TEST_CASE("photo file: extensions recognised case-insensitively") {
  CHECK(image::hasPhotoExtension("a/B.JPG"));
  CHECK(image::hasPhotoExtension("x.tiff"));
  CHECK_FALSE(image::hasPhotoExtension("notes.txt"));
  CHECK_FALSE(image::hasPhotoExtension("png"));
}
