#include <cctype>
#include <cstdint>
#include <optional>
#include <span>

#include "repose/image/photo_file.h"

// The size an image file declares, from the few bytes of its header that hold it, so that a
// 20000 × 20000 picture is refused before a decoder allocates 1.2 GB for it.
namespace repose::image {

namespace {

using Bytes = std::span<const unsigned char>;

std::uint32_t be16(Bytes d, std::size_t at) {
  return static_cast<std::uint32_t>(d[at]) << 8 | d[at + 1];
}
std::uint32_t be32(Bytes d, std::size_t at) {
  return be16(d, at) << 16 | be16(d, at + 2);
}
std::uint32_t le16(Bytes d, std::size_t at) {
  return static_cast<std::uint32_t>(d[at + 1]) << 8 | d[at];
}
std::uint32_t le32(Bytes d, std::size_t at) {
  return le16(d, at + 2) << 16 | le16(d, at);
}
std::uint32_t le24(Bytes d, std::size_t at) {
  return static_cast<std::uint32_t>(d[at + 2]) << 16 | le16(d, at);
}

std::optional<cv::Size> size(std::int64_t w, std::int64_t h) {
  // Larger than any int: still a size to refuse, so it saturates instead of wrapping.
  const auto clamp = [](std::int64_t v) { return static_cast<int>(std::min<std::int64_t>(v, 0x7fffffff)); };
  return cv::Size(clamp(w), clamp(h));
}

std::optional<cv::Size> png(Bytes d) {
  // Signature, then the IHDR chunk: length, "IHDR", width, height.
  if (d.size() < 24) return {};
  return size(be32(d, 16), be32(d, 20));
}

std::optional<cv::Size> jpeg(Bytes d) {
  // Markers from SOI on, each FF xx with a 16-bit length (fill bytes FF may precede one), to the
  // first start-of-frame: SOF0–SOF15 but DHT (C4), JPG (C8) and DAC (CC).
  std::size_t at = 2;
  while (at + 4 <= d.size()) {
    if (d[at] != 0xFF) return {};
    const unsigned marker = d[at + 1];
    if (marker == 0xFF) {
      ++at;
      continue;
    }
    if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD8)) {  // no length
      at += 2;
      continue;
    }
    if (marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC) {
      if (at + 9 > d.size()) return {};
      return size(be16(d, at + 7), be16(d, at + 5));
    }
    at += 2 + be16(d, at + 2);
  }
  return {};
}

std::optional<cv::Size> bmp(Bytes d) {
  if (d.size() < 26) return {};
  if (le32(d, 14) == 12) return size(le16(d, 18), le16(d, 20));  // OS/2 core header
  // A negative height is a top-down image.
  const auto height = static_cast<std::int32_t>(le32(d, 22));
  return size(static_cast<std::int32_t>(le32(d, 18)), height < 0 ? -static_cast<std::int64_t>(height) : height);
}

std::optional<cv::Size> tiff(Bytes d) {
  if (d.size() < 8) return {};
  const bool little = d[0] == 'I';
  const auto u16 = [&](std::size_t at) { return little ? le16(d, at) : be16(d, at); };
  const auto u32 = [&](std::size_t at) { return little ? le32(d, at) : be32(d, at); };
  const std::size_t ifd = u32(4);
  if (ifd + 2 > d.size()) return {};
  std::optional<std::uint32_t> width, height;
  for (std::size_t i = 0, n = u16(ifd); i < n; ++i) {
    const std::size_t entry = ifd + 2 + 12 * i;
    if (entry + 12 > d.size()) return {};
    const auto tag = u16(entry), type = u16(entry + 2);
    // SHORT (3) or LONG (4), one value, held in the entry itself.
    const std::uint32_t value = type == 3 ? u16(entry + 8) : u32(entry + 8);
    if (tag == 256) width = value;
    if (tag == 257) height = value;
  }
  if (!width || !height) return {};
  return size(*width, *height);
}

std::optional<cv::Size> pnm(Bytes d) {
  // "P5 <width> <height> ...": whitespace-separated ASCII, '#' comments to the end of the line.
  std::size_t at = 2;
  std::int64_t numbers[2];
  for (auto& n : numbers) {
    while (at < d.size() && (std::isspace(d[at]) || d[at] == '#')) {
      if (d[at] == '#')
        while (at < d.size() && d[at] != '\n') ++at;
      else
        ++at;
    }
    if (at >= d.size() || !std::isdigit(d[at])) return {};
    n = 0;
    for (; at < d.size() && std::isdigit(d[at]); ++at) n = std::min<std::int64_t>(n * 10 + (d[at] - '0'), 1LL << 40);
  }
  return size(numbers[0], numbers[1]);
}

std::optional<cv::Size> webp(Bytes d) {
  if (d.size() < 30) return {};
  const auto chunk = [&](const char* id) { return std::equal(id, id + 4, d.begin() + 12); };
  if (chunk("VP8X")) return size(le24(d, 24) + 1, le24(d, 27) + 1);
  if (chunk("VP8L")) {  // 14-bit width − 1 and height − 1 after the signature byte 0x2F
    const std::uint32_t bits = le32(d, 21);
    return size((bits & 0x3FFF) + 1, ((bits >> 14) & 0x3FFF) + 1);
  }
  if (chunk("VP8 ")) return size(le16(d, 26) & 0x3FFF, le16(d, 28) & 0x3FFF);
  return {};
}

bool startsWith(Bytes d, std::initializer_list<unsigned char> magic) {
  return d.size() >= magic.size() && std::equal(magic.begin(), magic.end(), d.begin());
}

}  // namespace

std::optional<cv::Size> photoHeaderSize(Bytes d) {
  if (startsWith(d, {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A})) return png(d);
  if (startsWith(d, {0xFF, 0xD8})) return jpeg(d);
  if (startsWith(d, {'B', 'M'})) return bmp(d);
  if (startsWith(d, {'I', 'I', 0x2A, 0}) || startsWith(d, {'M', 'M', 0, 0x2A})) return tiff(d);
  if (d.size() > 2 && d[0] == 'P' && d[1] >= '1' && d[1] <= '6') return pnm(d);
  if (startsWith(d, {'R', 'I', 'F', 'F'}) && d.size() >= 12 && std::equal(d.begin() + 8, d.begin() + 12, "WEBP"))
    return webp(d);
  return {};
}

}  // namespace repose::image
