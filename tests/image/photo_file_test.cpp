#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "repose/image/photo_file.h"
#include "repose/image/synthetic_heap.h"

using namespace repose;

namespace {

std::filesystem::path scratchDir() {
  const auto d = std::filesystem::temp_directory_path() / ("repose-photo-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d;
}

void writeBytes(const std::filesystem::path& p, const std::vector<unsigned char>& bytes, std::size_t keep) {
  std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), static_cast<long>(keep));
}

// Everything written to file descriptor 2 while it lives: decoders print there, not to std::cerr.
class StderrCapture {
 public:
  StderrCapture() : file_(std::tmpfile()), saved_(::dup(2)) {
    std::fflush(stderr);
    ::dup2(::fileno(file_), 2);
  }
  ~StderrCapture() { restore(); }
  std::string text() {
    restore();
    std::string s;
    std::rewind(file_);
    for (int c; (c = std::fgetc(file_)) != EOF;) s += static_cast<char>(c);
    return s;
  }

 private:
  void restore() {
    if (saved_ < 0) return;
    std::cerr.flush();
    std::fflush(stderr);
    ::dup2(saved_, 2);
    ::close(saved_);
    saved_ = -1;
  }
  std::FILE* file_;
  int saved_;
};

std::vector<unsigned char> encoded(const cv::Mat& image, const std::string& ext, const std::vector<int>& params = {}) {
  std::vector<unsigned char> bytes;
  REQUIRE(cv::imencode(ext, image, bytes, params));
  return bytes;
}

// The review's damage (D13): samples/photos/sh363-like-plate.jpg with 300 bytes zeroed at
// `fraction` of the file.
std::vector<unsigned char> damagedJpeg(double fraction) {
  std::ifstream in(std::filesystem::path(REPOSE_SOURCE_DIR) / "samples/photos/sh363-like-plate.jpg", std::ios::binary);
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  REQUIRE(bytes.size() > 10000);
  const auto at = static_cast<long>(fraction * static_cast<double>(bytes.size()));
  std::fill(bytes.begin() + at, bytes.begin() + at + 300, 0);
  return bytes;
}

// A PNG signature, an IHDR chunk declaring width × height (8-bit gray), and IEND: a header only.
std::vector<unsigned char> pngHeaderOnly(std::uint32_t width, std::uint32_t height) {
  std::vector<unsigned char> d{0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A, 0, 0, 0, 13, 'I', 'H', 'D', 'R'};
  for (auto v : {width, height})
    for (int shift = 24; shift >= 0; shift -= 8) d.push_back(static_cast<unsigned char>(v >> shift));
  // Bit depth, colour type, compression, filter, interlace; the IHDR checksum (not checked
  // before decoding); the IEND chunk.
  const std::vector<unsigned char> rest{8, 0, 0,   0,   0,   0,   0,    0,    0,    0,   0,
                                        0, 0, 'I', 'E', 'N', 'D', 0xAE, 0x42, 0x60, 0x82};
  d.insert(d.end(), rest.begin(), rest.end());
  return d;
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

TEST_CASE("photo file: the header's size of every format, read without decoding") {
  const cv::Mat img(23, 37, CV_8UC3, cv::Scalar(40, 90, 200)), gray(23, 37, CV_8UC1, cv::Scalar(90));
  for (const char* ext : {".png", ".jpg", ".bmp", ".tiff", ".ppm", ".pgm", ".webp"}) {
    CAPTURE(ext);
    const auto size = image::photoHeaderSize(encoded(std::string(ext) == ".pgm" ? gray : img, ext));
    REQUIRE(size.has_value());
    CHECK(*size == cv::Size(37, 23));
  }
  CHECK(image::photoHeaderSize(encoded(img, ".webp", {cv::IMWRITE_WEBP_QUALITY, 101})) == cv::Size(37, 23));
  CHECK(image::photoHeaderSize(pngHeaderOnly(20000, 15000)) == cv::Size(20000, 15000));
  const std::vector<unsigned char> pgm{'P', '5', '\n', '#', ' ', 'c', '\n', '7', '0', '0', '0', '0', ' ', '9', '\n'};
  CHECK(image::photoHeaderSize(pgm) == cv::Size(70000, 9));
  const std::vector<unsigned char> cut{0xFF, 0xD8, 0xFF, 0xE0, 0x00};
  CHECK_FALSE(image::photoHeaderSize(cut).has_value());
}

TEST_CASE("photo file: an image above the pixel budget is refused from its header, naming its size") {
  const auto dir = scratchDir();
  // The review's bomb (D10): a PNG declaring 20000 x 20000 pixels; a header is all it needs.
  writeBytes(dir / "huge.png", pngHeaderOnly(20000, 20000), pngHeaderOnly(20000, 20000).size());
  StderrCapture err;
  CHECK(errorOf(dir / "huge.png") == (dir / "huge.png").string() +
                                         ": the image is 20000 x 20000 px (400 MP), more than the 100 MP a photo "
                                         "may have (refused before decoding)");
  // A JPEG whose frame header says 12000 x 9000: 108 MP.
  auto jpg = encoded(cv::Mat(16, 16, CV_8UC3, cv::Scalar(1, 2, 3)), ".jpg");
  const unsigned char sof0[] = {0xFF, 0xC0};
  const auto sof = std::search(jpg.begin(), jpg.end(), std::begin(sof0), std::end(sof0));
  REQUIRE(sof != jpg.end());
  sof[5] = 9000 >> 8, sof[6] = 9000 & 0xFF, sof[7] = 12000 >> 8, sof[8] = 12000 & 0xFF;
  writeBytes(dir / "big.jpg", jpg, jpg.size());
  CHECK(errorOf(dir / "big.jpg").find(": the image is 12000 x 9000 px (108 MP), more than the 100 MP") !=
        std::string::npos);
  // 10000 x 10000 is exactly the budget: past the check, to the decoder (which finds no pixels).
  writeBytes(dir / "budget.png", pngHeaderOnly(10000, 10000), pngHeaderOnly(10000, 10000).size());
  CHECK(errorOf(dir / "budget.png").find(": cannot decode the PNG data") != std::string::npos);
  CHECK(err.text().empty());
  std::filesystem::remove_all(dir);
}

TEST_CASE("photo file: damaged JPEG data is a warning of the photo, and nothing reaches stderr") {
  const auto dir = scratchDir();
  // At 60 % libjpeg notices the damage; at 70 % the zeros decode as valid data (a shifted band in
  // the picture) and only the run of zero bytes gives it away.
  for (const double at : {0.6, 0.7}) {
    CAPTURE(at);
    const auto bytes = damagedJpeg(at);
    writeBytes(dir / "damaged.jpg", bytes, bytes.size());
    StderrCapture err;
    const auto photo = image::loadPhoto(dir / "damaged.jpg");
    CHECK(err.text().empty());
    CHECK(photo.image.size() == cv::Size(800, 600));
    REQUIRE(photo.warnings.size() == (at == 0.6 ? 2 : 1));
    if (at == 0.6)
      CHECK(photo.warnings[0] ==
            "damaged JPEG data: the decoder read past 1 fault (the first: stray bytes before a marker); part of the "
            "picture may be wrong");
    CHECK(photo.warnings.back() ==
          "damaged JPEG data: 300 zero bytes in a row inside the compressed picture (a block of the file was wiped); "
          "part of the picture may be wrong");
    // A caller that cannot report warnings gets an error instead.
    CHECK(errorOf(dir / "damaged.jpg") == (dir / "damaged.jpg").string() + ": " + photo.warnings[0]);
  }
  // The undamaged sample photos have no warning.
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(REPOSE_SOURCE_DIR) / "samples/photos"))
    if (image::hasPhotoExtension(e.path())) {
      CAPTURE(e.path());
      CHECK(image::loadPhoto(e.path()).warnings.empty());
    }
  std::filesystem::remove_all(dir);
}

TEST_CASE("photo file: damaged PNG data is an error naming the file, and nothing reaches stderr") {
  const auto dir = scratchDir();
  image::SyntheticHeapOptions o;
  o.width = 320, o.height = 240, o.noiseSigma = 10;
  auto png = encoded(image::drawSyntheticHeap(o).image, ".png");
  // A byte of the compressed pixels flipped: the IDAT chunk's checksum no longer matches.
  const unsigned char chunk[] = {'I', 'D', 'A', 'T'};
  const auto idat = std::search(png.begin(), png.end(), std::begin(chunk), std::end(chunk));
  REQUIRE(idat != png.end());
  idat[100] ^= 0x55;
  writeBytes(dir / "crc.png", png, png.size());
  // A header of 2000 x 2000 pixels with no pixel data at all ("Not enough image data").
  writeBytes(dir / "empty-data.png", pngHeaderOnly(2000, 2000), pngHeaderOnly(2000, 2000).size());
  StderrCapture err;
  CHECK(errorOf(dir / "crc.png") ==
        (dir / "crc.png").string() + ": cannot decode the PNG data: it is damaged or uses a feature the decoder lacks");
  CHECK(errorOf(dir / "empty-data.png").find("cannot decode the PNG data") != std::string::npos);
  CHECK(err.text().empty());
  std::filesystem::remove_all(dir);
}

TEST_CASE("photo file: PNG and JPEG decode to the pixels cv::imdecode gives, EXIF orientation applied") {
  image::SyntheticHeapOptions o;
  o.width = 160, o.height = 120, o.noiseSigma = 20, o.textureAmplitude = 20;
  const cv::Mat bgr = image::drawSyntheticHeap(o).image;
  cv::Mat gray, bgra, wide;
  cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
  cv::cvtColor(bgr, bgra, cv::COLOR_BGR2BGRA);
  bgr.convertTo(wide, CV_16UC3, 257.3);
  const auto dir = scratchDir();
  const std::pair<std::string, std::vector<unsigned char>> files[] = {
      {"bgr.png", encoded(bgr, ".png")},
      {"gray.png", encoded(gray, ".png")},
      {"bgra.png", encoded(bgra, ".png")},
      {"16bit.png", encoded(wide, ".png")},
      {"bgr.jpg", encoded(bgr, ".jpg")},
      {"gray.jpg", encoded(gray, ".jpg")},
      {"progressive.jpg", encoded(bgr, ".jpg", {cv::IMWRITE_JPEG_PROGRESSIVE, 1})}};
  for (const auto& file : files) {
    const std::string& name = file.first;  // not a structured binding: clang 14 cannot capture one
    const std::vector<unsigned char>& bytes = file.second;
    CAPTURE(name);
    writeBytes(dir / name, bytes, bytes.size());
    const cv::Mat mine = image::readPhoto(dir / name), theirs = cv::imdecode(bytes, cv::IMREAD_COLOR);
    REQUIRE(mine.type() == CV_8UC3);
    REQUIRE(mine.size() == theirs.size());
    CHECK(cv::norm(mine, theirs, cv::NORM_INF) == 0);
  }
  // An EXIF APP1 segment right after SOI with orientation 6 (the camera was turned clockwise).
  auto jpg = encoded(bgr, ".jpg");
  const std::vector<unsigned char> app1{0xFF, 0xE1, 0,    34,   'E', 'x', 'i', 'f', 0, 0, 'I', 'I', 42, 0, 8, 0, 0, 0,
                                        1,    0,    0x12, 0x01, 3,   0,   1,   0,   0, 0, 6,   0,   0,  0, 0, 0, 0, 0};
  jpg.insert(jpg.begin() + 2, app1.begin(), app1.end());
  writeBytes(dir / "turned.jpg", jpg, jpg.size());
  const cv::Mat turned = image::readPhoto(dir / "turned.jpg");
  CHECK(turned.size() == cv::Size(120, 160));
  CHECK(cv::norm(turned, cv::imdecode(jpg, cv::IMREAD_COLOR), cv::NORM_INF) == 0);
  std::filesystem::remove_all(dir);
}

TEST_CASE("photo file: a BMP or PNM shorter than its header declares is an error, and nothing reaches stderr") {
  const auto dir = scratchDir();
  const cv::Mat bgr(100, 200, CV_8UC3, cv::Scalar(30, 60, 90)), gray(100, 200, CV_8UC1, cv::Scalar(70));
  const auto bmp = encoded(bgr, ".bmp"), pgm = encoded(gray, ".pgm"), ppm = encoded(bgr, ".ppm");
  writeBytes(dir / "cut.bmp", bmp, bmp.size() / 2);
  writeBytes(dir / "cut.pgm", pgm, pgm.size() - 1);
  writeBytes(dir / "cut.ppm", ppm, 40);
  const std::string ascii = "P2\n20 10\n255\n1 2 3\n";
  writeBytes(dir / "ascii.pgm", {ascii.begin(), ascii.end()}, ascii.size());
  StderrCapture err;
  CHECK(errorOf(dir / "cut.bmp") == (dir / "cut.bmp").string() + ": truncated BMP file (" +
                                        std::to_string(bmp.size() / 2) + " of " + std::to_string(bmp.size()) +
                                        " bytes)");
  CHECK(errorOf(dir / "cut.pgm") == (dir / "cut.pgm").string() + ": truncated PNM file (" +
                                        std::to_string(pgm.size() - 1) + " of " + std::to_string(pgm.size()) +
                                        " bytes)");
  CHECK(errorOf(dir / "cut.ppm").find(": truncated PNM file (40 of ") != std::string::npos);
  CHECK(errorOf(dir / "ascii.pgm") == (dir / "ascii.pgm").string() + ": truncated PNM file (3 of 200 samples)");
  // Complete files still read.
  writeBytes(dir / "whole.bmp", bmp, bmp.size());
  writeBytes(dir / "whole.pgm", pgm, pgm.size());
  CHECK(image::readPhoto(dir / "whole.bmp").size() == cv::Size(200, 100));
  CHECK(image::readPhoto(dir / "whole.pgm").size() == cv::Size(200, 100));
  CHECK(err.text().empty());
  std::filesystem::remove_all(dir);
}
