#include "repose/image/photo_file.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "photo_decoders.h"

namespace repose::image {

namespace {

enum class Format { png, jpeg, other };

bool startsWith(const std::vector<unsigned char>& d, std::initializer_list<unsigned char> magic) {
  return d.size() >= magic.size() && std::equal(magic.begin(), magic.end(), d.begin());
}

bool tailContains(const std::vector<unsigned char>& d, std::initializer_list<unsigned char> marker, std::size_t tail) {
  const auto from = d.size() > tail ? d.end() - static_cast<long>(tail) : d.begin();
  return std::search(from, d.end(), marker.begin(), marker.end()) != d.end();
}

// Refuses what the decoders would read as half a picture: a PNG must end with its IEND chunk and
// a JPEG with its end-of-image marker.
Format checkFormat(const std::vector<unsigned char>& d, const std::string& name) {
  if (startsWith(d, {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A})) {
    if (!tailContains(d, {'I', 'E', 'N', 'D'}, 16))
      throw std::runtime_error(name + ": truncated PNG file (no IEND chunk)");
    return Format::png;
  }
  if (startsWith(d, {0xFF, 0xD8, 0xFF})) {
    if (!tailContains(d, {0xFF, 0xD9}, 64))
      throw std::runtime_error(name + ": truncated JPEG file (no end-of-image marker)");
    return Format::jpeg;
  }
  if (!(startsWith(d, {'B', 'M'}) || startsWith(d, {'I', 'I', 0x2A, 0}) || startsWith(d, {'M', 'M', 0, 0x2A}) ||
        (d.size() > 12 && startsWith(d, {'R', 'I', 'F', 'F'}) && std::equal(d.begin() + 8, d.begin() + 12, "WEBP")) ||
        (d.size() > 2 && d[0] == 'P' && d[1] >= '1' && d[1] <= '6')))
    throw std::runtime_error(name + ": not an image file (format not recognised; PNG, JPEG, BMP, TIFF, PNM, WebP)");
  return Format::other;
}

// The pixel budget, from the size the header declares.
void checkSize(const std::vector<unsigned char>& d, const std::string& name) {
  const auto size = photoHeaderSize(d);
  if (!size) throw std::runtime_error(name + ": damaged image file (its header gives no picture size)");
  const std::int64_t pixels = std::int64_t{size->width} * size->height;
  if (size->width <= 0 || size->height <= 0)
    throw std::runtime_error(name + ": damaged image file (its header gives a size of " + std::to_string(size->width) +
                             " x " + std::to_string(size->height) + " px)");
  if (pixels > kMaxPhotoPixels) {
    char megapixels[32];
    std::snprintf(megapixels, sizeof megapixels, "%.0f", static_cast<double>(pixels) / 1e6);
    throw std::runtime_error(name + ": the image is " + std::to_string(size->width) + " x " +
                             std::to_string(size->height) + " px (" + megapixels + " MP), more than the " +
                             std::to_string(kMaxPhotoPixels / 1'000'000) +
                             " MP a photo may have (refused before decoding)");
  }
}

std::vector<unsigned char> readBytes(const std::filesystem::path& file, const std::string& name) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw std::runtime_error(name + ": no such file");
  if (std::filesystem::is_directory(file, ec)) throw std::runtime_error(name + ": is a directory");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(name + ": cannot open for reading");
  std::vector<unsigned char> data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw std::runtime_error(name + ": read error");
  if (data.empty()) throw std::runtime_error(name + ": empty file");
  return data;
}

}  // namespace

Photo loadPhoto(const std::filesystem::path& file) {
  const std::string name = file.string();
  const std::vector<unsigned char> data = readBytes(file, name);
  const Format format = checkFormat(data, name);
  checkSize(data, name);
  Photo photo;
  try {
    if (format == Format::png)
      photo = detail::decodePng(data);
    else if (format == Format::jpeg)
      photo = detail::decodeJpeg(data);
    else if (const auto reason = detail::truncation(data))
      throw std::runtime_error(*reason);
    else
      photo.image = cv::imdecode(data, cv::IMREAD_COLOR);
  } catch (const cv::Exception&) {
    throw std::runtime_error(name + ": cannot decode image (corrupt or unsupported)");
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(name + ": " + e.what());
  }
  if (photo.image.empty()) throw std::runtime_error(name + ": cannot decode image (corrupt or unsupported)");
  return photo;
}

cv::Mat readPhoto(const std::filesystem::path& file) {
  Photo photo = loadPhoto(file);
  if (!photo.warnings.empty()) throw std::runtime_error(file.string() + ": " + photo.warnings.front());
  return photo.image;
}

bool hasPhotoExtension(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const char* e : {".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff", ".pgm", ".ppm", ".pnm", ".webp"})
    if (ext == e) return true;
  return false;
}

}  // namespace repose::image
