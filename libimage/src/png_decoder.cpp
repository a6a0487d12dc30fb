#include <csetjmp>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include <png.h>

#include "photo_decoders.h"

namespace repose::image::detail {

namespace {

// libpng reads from memory through this; its warnings are counted here, never printed.
struct Source {
  std::span<const unsigned char> data;
  std::size_t at = 0;
  int warnings = 0;
};

[[noreturn]] void onError(png_structp png, png_const_charp) {
  png_longjmp(png, 1);
}

void onWarning(png_structp png, png_const_charp) {
  ++static_cast<Source*>(png_get_error_ptr(png))->warnings;
}

void readBytes(png_structp png, png_bytep out, png_size_t n) {
  auto* s = static_cast<Source*>(png_get_io_ptr(png));
  if (n > s->data.size() - s->at) png_error(png, "truncated");
  std::memcpy(out, s->data.data() + s->at, n);
  s->at += n;
}

// The stages that call into libpng, each with its own landing point for an error. A longjmp skips
// destructors, so they hold nothing that has one.
bool readHeader(png_structp png, png_infop info) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_info(png, info);
  // OpenCV's transforms for IMREAD_COLOR (grfmt_png.cpp), so the pixels are the ones cv::imread gives.
  const int depth = png_get_bit_depth(png, info), type = png_get_color_type(png, info);
  if (depth == 16) png_set_strip_16(png);
  png_set_strip_alpha(png);
  if (type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if ((type & PNG_COLOR_MASK_COLOR) == 0 && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (type & PNG_COLOR_MASK_COLOR)
    png_set_bgr(png);
  else
    png_set_gray_to_rgb(png);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  return true;
}

bool readImage(png_structp png, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  return true;
}

bool readEnd(png_structp png) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_end(png, nullptr);
  return true;
}

struct Reader {
  Source source;
  png_structp png = nullptr;
  png_infop info = nullptr;
  explicit Reader(std::span<const unsigned char> data) : source{data} {
    png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &source, onError, onWarning);
    if (png) info = png_create_info_struct(png);
    if (!png || !info) throw std::runtime_error("cannot decode the PNG data: out of memory");
    png_set_read_fn(png, &source, readBytes);
  }
  ~Reader() { png_destroy_read_struct(&png, info ? &info : nullptr, nullptr); }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;
};

}  // namespace

Photo decodePng(std::span<const unsigned char> data) {
  Reader r(data);
  const std::string failed = "cannot decode the PNG data: it is damaged or uses a feature the decoder lacks";
  if (!readHeader(r.png, r.info)) throw std::runtime_error(failed);
  Photo photo;
  photo.image.create(static_cast<int>(png_get_image_height(r.png, r.info)),
                     static_cast<int>(png_get_image_width(r.png, r.info)), CV_8UC3);
  std::vector<png_bytep> rows(static_cast<std::size_t>(photo.image.rows));
  for (int y = 0; y < photo.image.rows; ++y) rows[static_cast<std::size_t>(y)] = photo.image.ptr(y);
  if (!readImage(r.png, rows.data())) throw std::runtime_error(failed);
  // After the pixels only chunks of metadata follow: damage there leaves the picture whole.
  if (!readEnd(r.png)) ++r.source.warnings;
  if (r.source.warnings > 0)
    photo.warnings.push_back("damaged PNG data: " + std::to_string(r.source.warnings) +
                             (r.source.warnings == 1 ? " chunk" : " chunks") +
                             " of the file could not be read or are not standard; the picture itself decoded");
  return photo;
}

}  // namespace repose::image::detail
