#include <cctype>
#include <cstdint>
#include <string>

#include "photo_decoders.h"

// OpenCV's BMP and PNM decoders throw on a file shorter than its header declares, and OpenCV
// prints the exception to std::cerr; the sizes are plain arithmetic on the header, so the file is
// checked first.
namespace repose::image::detail {

namespace {

std::uint32_t le(std::span<const unsigned char> d, std::size_t at, int bytes) {
  std::uint32_t v = 0;
  for (int i = bytes - 1; i >= 0; --i) v = v << 8 | d[at + static_cast<std::size_t>(i)];
  return v;
}

std::string shortBy(const char* format, std::uint64_t have, std::uint64_t need, const char* unit) {
  return std::string("truncated ") + format + " file (" + std::to_string(have) + " of " + std::to_string(need) + " " +
         unit + ")";
}

std::optional<std::string> bmp(std::span<const unsigned char> d) {
  // Uncompressed (BI_RGB 0 or BI_BITFIELDS 3) Windows bitmaps: rows padded to 4 bytes.
  if (d.size() < 34 || le(d, 14, 4) < 40) return {};
  const std::uint32_t compression = le(d, 30, 4);
  if (compression != 0 && compression != 3) return {};
  const std::int64_t width = static_cast<std::int32_t>(le(d, 18, 4));
  std::int64_t height = static_cast<std::int32_t>(le(d, 22, 4));
  if (height < 0) height = -height;
  const std::int64_t bits = le(d, 28, 2);
  const std::uint64_t need = le(d, 10, 4) + static_cast<std::uint64_t>((width * bits + 31) / 32 * 4 * height);
  if (width <= 0 || bits <= 0 || d.size() >= need) return {};
  return shortBy("BMP", d.size(), need, "bytes");
}

std::optional<std::string> pnm(std::span<const unsigned char> d) {
  // "P<n> width height [maxval]" and one whitespace byte, then the samples: binary for P4–P6,
  // decimal numbers for P2 and P3 (P1's bits may run together: not checked).
  const char kind = static_cast<char>(d[1]);
  if (kind == '1') return {};
  std::size_t at = 2;
  std::uint64_t header[3] = {0, 0, 1};
  const int fields = kind == '4' ? 2 : 3;
  for (int f = 0; f < fields; ++f) {
    while (at < d.size() && (std::isspace(d[at]) || d[at] == '#'))
      if (d[at] == '#')
        while (at < d.size() && d[at] != '\n') ++at;
      else
        ++at;
    if (at >= d.size() || !std::isdigit(d[at])) return {};
    for (header[f] = 0; at < d.size() && std::isdigit(d[at]); ++at)
      header[f] = std::min<std::uint64_t>(header[f] * 10 + (d[at] - '0'), 1ULL << 40);
  }
  const std::uint64_t width = header[0], height = header[1], maxval = header[2];
  const std::uint64_t channels = kind == '3' || kind == '6' ? 3 : 1, bytes = maxval > 255 ? 2 : 1;
  if (kind >= '4') {
    const std::uint64_t need = at + 1 + (kind == '4' ? (width + 7) / 8 * height : width * height * channels * bytes);
    if (d.size() >= need) return {};
    return shortBy("PNM", d.size(), need, "bytes");
  }
  const std::uint64_t need = width * height * channels;
  std::uint64_t samples = 0;
  for (bool inNumber = false; at < d.size() && samples < need; ++at) {
    const bool digit = std::isdigit(d[at]) != 0;
    samples += digit && !inNumber;
    inNumber = digit;
  }
  if (samples >= need) return {};
  return shortBy("PNM", samples, need, "samples");
}

}  // namespace

std::optional<std::string> truncation(std::span<const unsigned char> d) {
  if (d.size() > 2 && d[0] == 'B' && d[1] == 'M') return bmp(d);
  if (d.size() > 2 && d[0] == 'P' && d[1] >= '1' && d[1] <= '6') return pnm(d);
  return {};
}

}  // namespace repose::image::detail
