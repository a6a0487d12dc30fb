#include <algorithm>
#include <csetjmp>
#include <cstdio>
#include <stdexcept>
#include <string>

// jpeglib.h needs FILE and size_t declared first.
#include <jerror.h>
#include <jpeglib.h>

#include "photo_decoders.h"

namespace repose::image::detail {

namespace {

// libjpeg reports through this manager: warnings are counted (the first one's code kept) and
// never printed; an error jumps back to the stage that called into libjpeg.
struct ErrorManager {
  jpeg_error_mgr base;  // first member: libjpeg holds a jpeg_error_mgr*
  std::jmp_buf jump;
  int warnings = 0;
  int firstWarning = 0;
};

[[noreturn]] void onError(j_common_ptr c) {
  std::longjmp(reinterpret_cast<ErrorManager*>(c->err)->jump, 1);
}

void onMessage(j_common_ptr c, int level) {
  if (level >= 0) return;  // trace messages
  auto* e = reinterpret_cast<ErrorManager*>(c->err);
  if (e->warnings++ == 0) e->firstWarning = c->err->msg_code;
}

void silent(j_common_ptr) {}

// What a warning means for the picture, in the words of a user.
std::string describe(int code) {
  switch (code) {
    case JWRN_EXTRANEOUS_DATA:
      return "stray bytes before a marker";
    case JWRN_HIT_MARKER:
      return "a data segment that ends early";
    case JWRN_HUFF_BAD_CODE:
      return "an invalid code in the compressed data";
    case JWRN_JPEG_EOF:
      return "the file ending inside the picture";
    case JWRN_MUST_RESYNC:
      return "a lost restart marker";
    case JWRN_BOGUS_ICC:
      return "a damaged colour profile";
    default:
      return "a damaged or unusual header or segment";
  }
}

// The stages that call into libjpeg, each with its own landing point for an error. A longjmp
// skips destructors, so they hold nothing that has one.
bool startDecoding(jpeg_decompress_struct& cinfo, ErrorManager& err, std::span<const unsigned char> data,
                   int& orientation) {
  if (setjmp(err.jump)) return false;
  jpeg_create_decompress(&cinfo);
  jpeg_mem_src(&cinfo, data.data(), static_cast<unsigned long>(data.size()));
  jpeg_save_markers(&cinfo, JPEG_APP0 + 1, 0xFFFF);
  jpeg_read_header(&cinfo, TRUE);
  // Saved markers live in the image's memory pool: read before jpeg_finish_decompress frees it.
  for (auto* m = cinfo.marker_list; m != nullptr; m = m->next)
    if (m->marker == JPEG_APP0 + 1) {
      orientation = exifOrientation({m->data, m->data_length});
      break;
    }
  // As OpenCV's decoder: BGR straight from libjpeg-turbo; CMYK converted afterwards.
  const bool cmyk = cinfo.jpeg_color_space == JCS_CMYK || cinfo.jpeg_color_space == JCS_YCCK;
  cinfo.out_color_space = cmyk ? JCS_CMYK : JCS_EXT_BGR;
  jpeg_start_decompress(&cinfo);
  return true;
}

bool readRows(jpeg_decompress_struct& cinfo, ErrorManager& err, unsigned char* pixels, std::size_t step) {
  if (setjmp(err.jump)) return false;
  while (cinfo.output_scanline < cinfo.output_height) {
    JSAMPROW row = pixels + step * cinfo.output_scanline;
    jpeg_read_scanlines(&cinfo, &row, 1);
  }
  jpeg_finish_decompress(&cinfo);
  return true;
}

// OpenCV's CMYK to BGR (Adobe's inverted CMYK, as libjpeg delivers it).
cv::Mat bgrFromCmyk(const cv::Mat& cmyk) {
  cv::Mat bgr(cmyk.size(), CV_8UC3);
  for (int y = 0; y < cmyk.rows; ++y) {
    const auto* in = cmyk.ptr<cv::Vec4b>(y);
    auto* out = bgr.ptr<cv::Vec3b>(y);
    for (int x = 0; x < cmyk.cols; ++x) {
      const int k = in[x][3];
      for (int c = 0; c < 3; ++c) out[x][2 - c] = static_cast<uchar>(k - ((255 - in[x][c]) * k >> 8));
    }
  }
  return bgr;
}

// Zeros decode as valid entropy-coded data, so a wiped block of the file passes libjpeg without
// a warning. 64 zero bytes are 512 zero bits: with any Huffman table whose shortest codes are
// not all zeros that is a run of identical coefficients no camera writes.
constexpr std::size_t kWipedRun = 64;

// The longest run of zero bytes after the first start-of-scan marker (headers may hold zeros).
std::size_t longestZeroRun(std::span<const unsigned char> data) {
  const unsigned char sos[] = {0xFF, 0xDA};
  const auto scan = std::search(data.begin(), data.end(), std::begin(sos), std::end(sos));
  std::size_t longest = 0, run = 0;
  for (auto it = scan; it != data.end(); ++it) {
    run = *it == 0 ? run + 1 : 0;
    longest = std::max(longest, run);
  }
  return longest;
}

struct Decompressor {
  jpeg_decompress_struct cinfo{};
  ErrorManager err{};
  Decompressor() {
    cinfo.err = jpeg_std_error(&err.base);
    err.base.error_exit = onError;
    err.base.emit_message = onMessage;
    err.base.output_message = silent;
  }
  ~Decompressor() { jpeg_destroy_decompress(&cinfo); }
  Decompressor(const Decompressor&) = delete;
  Decompressor& operator=(const Decompressor&) = delete;
};

}  // namespace

Photo decodeJpeg(std::span<const unsigned char> data) {
  Decompressor d;
  const std::string failed = "cannot decode the JPEG data: it is damaged or uses a feature the decoder lacks";
  int orientation = 1;
  if (!startDecoding(d.cinfo, d.err, data, orientation)) throw std::runtime_error(failed);
  cv::Mat pixels(static_cast<int>(d.cinfo.output_height), static_cast<int>(d.cinfo.output_width),
                 CV_8UC(d.cinfo.output_components));
  if (!readRows(d.cinfo, d.err, pixels.data, pixels.step)) throw std::runtime_error(failed);
  Photo photo;
  photo.image = pixels.channels() == 4 ? bgrFromCmyk(pixels) : pixels;
  applyExifOrientation(photo.image, orientation);
  if (d.err.warnings > 0)
    photo.warnings.push_back("damaged JPEG data: the decoder read past " + std::to_string(d.err.warnings) +
                             (d.err.warnings == 1 ? " fault" : " faults") +
                             " (the first: " + describe(d.err.firstWarning) + "); part of the picture may be wrong");
  if (const std::size_t run = longestZeroRun(data); run >= kWipedRun)
    photo.warnings.push_back("damaged JPEG data: " + std::to_string(run) +
                             " zero bytes in a row inside the compressed picture (a block of the file was wiped); "
                             "part of the picture may be wrong");
  return photo;
}

}  // namespace repose::image::detail
