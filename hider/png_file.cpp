// PNG files through libpng (image_file.h says what is written).

#include <png.h>

#include <algorithm>
#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <vector>

#include "hider/image_file.h"

namespace hider {
namespace {

// Where libpng's error handler leaves its message before it jumps back.
struct PngError {
  char text[256] = "";
};

[[noreturn]] void OnPngError(png_structp png, png_const_charp message) {
  auto* error = static_cast<PngError*>(png_get_error_ptr(png));
  std::snprintf(error->text, sizeof error->text, "%s", message ? message : "libpng error");
  png_longjmp(png, 1);
}

void OnPngWarning(png_structp, png_const_charp) {}

// The encoding part, holding nothing that needs destroying across the
// longjmp of a libpng error: the rows are ready, big-endian when 16-bit.
bool Encode(std::FILE* file, const ImageFile& image, int bits, png_bytep* rows, PngError* error) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, error, OnPngError, OnPngWarning);
  if (!png) {
    std::snprintf(error->text, sizeof error->text, "cannot create the PNG writer");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    std::snprintf(error->text, sizeof error->text, "cannot create the PNG writer");
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  static const int kColourTypes[] = {PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA,
                                     PNG_COLOR_TYPE_RGB, PNG_COLOR_TYPE_RGB_ALPHA};
  png_init_io(png, file);
  png_set_compression_level(png, 6);
  png_set_IHDR(png, info, png_uint_32(image.width), png_uint_32(image.height), bits,
               kColourTypes[image.channels - 1], PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_oFFs(png, info, png_int_32(image.x), png_int_32(image.y), PNG_OFFSET_PIXEL);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

// PNG colour is un-premultiplied: colour * max / alpha, in integers.
template <typename T>
void Unpremultiply(std::vector<T>& values, int channels, int alpha) {
  const unsigned max = (1u << (8 * sizeof(T))) - 1;
  for (std::size_t p = 0; p < values.size(); p += std::size_t(channels)) {
    const unsigned a = values[p + std::size_t(alpha)];
    if (!a) continue;
    for (int c = 0; c < channels; ++c)
      if (c != alpha)
        values[p + std::size_t(c)] =
            T(std::min(max, unsigned(values[p + std::size_t(c)]) * max / a));
  }
}

}  // namespace

bool WritePng(const std::string& path, const ImageFile& image, std::string* error) {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  if (image.channels < 1 || image.channels > 4)
    return fail("PNG holds 1 to 4 channels, not " + std::to_string(image.channels));
  const std::size_t count =
      std::size_t(image.width) * std::size_t(image.height) * std::size_t(image.channels);
  // The samples as PNG stores them: 8-bit (float clamped and rounded) or
  // 16-bit big-endian.
  std::vector<unsigned char> bytes;
  std::vector<unsigned short> shorts;
  if (image.pixel == ImageFile::Pixel::UInt16) {
    const auto* in = static_cast<const unsigned short*>(image.pixels);
    shorts.assign(in, in + count);
  } else if (image.pixel == ImageFile::Pixel::UInt8) {
    const auto* in = static_cast<const unsigned char*>(image.pixels);
    bytes.assign(in, in + count);
  } else {
    const auto* in = static_cast<const float*>(image.pixels);
    bytes.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
      const float v = in[i] * 255.0f + 0.5f;  // NaN fails both tests: 0
      bytes[i] = (unsigned char)(v >= 255.0f ? 255 : v > 0.0f ? int(v) : 0);
    }
  }
  const int alpha = image.channels == 2 ? 1 : image.channels == 4 ? 3 : -1;
  if (alpha >= 0) {
    if (!shorts.empty()) Unpremultiply(shorts, image.channels, alpha);
    if (!bytes.empty()) Unpremultiply(bytes, image.channels, alpha);
  }
  for (unsigned short& v : shorts) v = (unsigned short)((v >> 8) | (v << 8));
  const int bits = shorts.empty() ? 8 : 16;
  unsigned char* data =
      shorts.empty() ? bytes.data() : reinterpret_cast<unsigned char*>(shorts.data());
  const std::size_t rowBytes =
      std::size_t(image.width) * std::size_t(image.channels) * std::size_t(bits / 8);
  std::vector<png_bytep> rows(std::size_t(image.height));
  for (std::size_t y = 0; y < rows.size(); ++y) rows[y] = data + y * rowBytes;

  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) return fail("cannot open " + path + ": " + std::strerror(errno));
  PngError pngError;
  bool ok = Encode(file, image, bits, rows.data(), &pngError);
  ok = std::fclose(file) == 0 && ok;
  if (!ok) return fail(pngError.text[0] ? pngError.text : "cannot write " + path);
  return true;
}

}  // namespace hider
