#pragma once
// Whole-image files written in one go: TIFF through libtiff and PNG through
// libpng, for the buffered displays (display.h). They write what the
// OpenImageIO writers they replace wrote (OpenImageIO 2.4's TIFF and PNG
// output), so that OpenImageIO, MakeShadow and other readers see the same
// files:
//
// TIFF  data window as the image (width x height), its origin in XPOSITION/
//       YPOSITION (whole pixels, no resolution tag; written only when not 0,0),
//       the full size in PIXAR_IMAGEFULLWIDTH/LENGTH when it differs; RGB
//       photometric with 3 channels or more, else min-is-black; the samples
//       past the first 3 (or 1) are EXTRASAMPLES, the alpha one associated,
//       the others unspecified; deflate with the horizontal (integer) or
//       floating-point predictor, 32 rows per strip, top-left orientation;
//       the matrices, when given, in PIXAR_MATRIX_WORLDTOCAMERA/WORLDTOSCREEN
//       (OpenImageIO's "worldtocamera" and "worldtoscreen").
// PNG   1 to 4 channels (grey, grey+alpha, RGB, RGBA), 8 or 16 bits; float
//       pixels are written as 8 bits (clamped to [0,1], rounded); the colour
//       of a pixel with alpha (the 2nd or 4th channel) is un-premultiplied as
//       PNG requires; the origin in an oFFs chunk; no full size.

#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace hider {

/// An image to write: interleaved pixels of the data window, rows top down.
struct ImageFile {
  enum class Pixel { Float, UInt8, UInt16 } pixel = Pixel::Float;
  int width = 0, height = 0;          ///< the pixels given
  int x = 0, y = 0;                   ///< where they sit in the image (data window origin)
  int fullWidth = 0, fullHeight = 0;  ///< the image (display window, at 0,0)
  int channels = 0;
  int alphaChannel = -1;         ///< the channel that is alpha (TIFF), or -1
  const void* pixels = nullptr;  ///< width * height * channels values of type `pixel`
  /// Both or neither: world to camera and world to screen, 16 floats each (TIFF).
  const float* worldToCamera = nullptr;
  const float* worldToScreen = nullptr;
};

/// Writes image as a TIFF file at path; false with *error set (the library's
/// reason) when it cannot. A failed write may leave a partial file.
bool WriteTiff(const std::string& path, const ImageFile& image, std::string* error);

/// A TIFF written a strip at a time, in any order, as its rows become ready
/// (a display that receives the image bucket by bucket compresses each strip
/// while the rest renders). The same file WriteTiff writes once every strip
/// is in. Use: Open(path, header) (its pixels unused); WriteStrip(s, rows)
/// for each strip s < Strips(), rows holding its RowsOf(s) rows; Close().
/// The destructor closes a file left open (without finishing it).
class TiffWriter {
 public:
  static constexpr int kRowsPerStrip = 32;
  TiffWriter();
  TiffWriter(const TiffWriter&) = delete;
  TiffWriter& operator=(const TiffWriter&) = delete;
  ~TiffWriter();
  /// Creates the file and sets its tags; false with *error set when it cannot.
  bool Open(const std::string& path, const ImageFile& header, std::string* error);
  /// The number of strips, and the rows of strip s.
  int Strips() const { return (height_ + kRowsPerStrip - 1) / kRowsPerStrip; }
  int RowsOf(int s) const;
  /// Bytes of one row (width x channels values of the header's type).
  std::size_t RowBytes() const { return rowBytes_; }
  /// Encodes strip s from rows (RowsOf(s) x RowBytes() bytes; not changed)
  /// and writes it: EncodeStrip, then WriteEncoded.
  bool WriteStrip(int s, const void* rows, std::string* error);
  /// The same in two steps, so that strips are compressed in parallel:
  /// EncodeStrip makes strip s's bytes from rows into *out (any thread,
  /// several at once, while the file is open; rows not changed);
  /// WriteEncoded writes them as strip s (one thread at a time). Each
  /// EncodeStrip takes an idle encoder (a one-strip file in memory with
  /// its codec's state and buffers) and gives it back: a file's strips
  /// reuse the memory of as many encoders as ran at once.
  bool EncodeStrip(int s, const void* rows, std::vector<unsigned char>* out, std::string* error) const;
  bool WriteEncoded(int s, const std::vector<unsigned char>& bytes, std::string* error);
  /// Finishes the file; false with *error set when it cannot.
  bool Close(std::string* error);

 private:
  struct StripEncoder;  // tiff_file.cpp
  bool Fail(const char* what, std::string* error);
  struct tiff* tif_ = nullptr;
  mutable std::mutex encodersMutex_;
  mutable std::vector<std::unique_ptr<StripEncoder>> encoders_;  // idle, for the next strips
  std::string reason_;  // the library's first error (its handler writes it)
  int height_ = 0;
  std::size_t rowBytes_ = 0;
  ImageFile header_;  // the tags, for EncodeStrip
};

/// Writes image as a PNG file at path; false with *error set when it cannot
/// (more than 4 channels, or the library's reason).
bool WritePng(const std::string& path, const ImageFile& image, std::string* error);

}  // namespace hider
