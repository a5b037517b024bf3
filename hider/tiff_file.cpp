// TIFF files through libtiff (image_file.h says what is written).

#include <tiffio.h>

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <memory>
#include <mutex>
#include <vector>

#include "hider/image_file.h"

namespace hider {
namespace {

// libtiff reports through handlers; these keep the first error of one file
// (and drop warnings) instead of printing to stderr.
int KeepError(TIFF*, void* userData, const char* module, const char* format, va_list args) {
  auto* error = static_cast<std::string*>(userData);
  if (error->empty()) {
    char text[512];
    std::vsnprintf(text, sizeof text, format, args);
    *error = module && *module ? std::string(module) + ": " + text : std::string(text);
  }
  return 1;
}

int DropWarning(TIFF*, void*, const char*, const char*, va_list) {
  return 1;
}

// The Pixar matrix tags, for a libtiff that does not know them (libtiff
// has known them for long; this keeps the file right if one does not).
void EnsureMatrixTags(TIFF* tif) {
  static const TIFFFieldInfo kMatrixTags[] = {
      {TIFFTAG_PIXAR_MATRIX_WORLDTOSCREEN, 16, 16, TIFF_FLOAT, FIELD_CUSTOM, 1, 0,
       const_cast<char*>("MatrixWorldToScreen")},
      {TIFFTAG_PIXAR_MATRIX_WORLDTOCAMERA, 16, 16, TIFF_FLOAT, FIELD_CUSTOM, 1, 0,
       const_cast<char*>("MatrixWorldToCamera")},
  };
  if (!TIFFFindField(tif, TIFFTAG_PIXAR_MATRIX_WORLDTOCAMERA, TIFF_ANY) ||
      !TIFFFindField(tif, TIFFTAG_PIXAR_MATRIX_WORLDTOSCREEN, TIFF_ANY))
    TIFFMergeFieldInfo(tif, kMatrixTags, 2);
}

std::string Now() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  ::localtime_r(&now, &local);
  char text[64];
  std::snprintf(text, sizeof text, "%04d:%02d:%02d %02d:%02d:%02d", local.tm_year + 1900,
                local.tm_mon + 1, local.tm_mday, local.tm_hour, local.tm_min, local.tm_sec);
  return text;
}

// The tags of image (everything but the pixels); false when libtiff refuses one.
bool SetTags(TIFF* tif, const ImageFile& image) {
  const int bits = image.pixel == ImageFile::Pixel::UInt8    ? 8
                   : image.pixel == ImageFile::Pixel::UInt16 ? 16
                                                             : 32;
  const bool isFloat = image.pixel == ImageFile::Pixel::Float;
  bool ok = TIFFSetField(tif, TIFFTAG_IMAGEWIDTH, uint32_t(image.width)) &&
            TIFFSetField(tif, TIFFTAG_IMAGELENGTH, uint32_t(image.height));
  if (image.fullWidth != image.width || image.fullHeight != image.height)
    ok = ok && TIFFSetField(tif, TIFFTAG_PIXAR_IMAGEFULLWIDTH, uint32_t(image.fullWidth)) &&
         TIFFSetField(tif, TIFFTAG_PIXAR_IMAGEFULLLENGTH, uint32_t(image.fullHeight));
  ok = ok && TIFFSetField(tif, TIFFTAG_ROWSPERSTRIP, uint32_t(TiffWriter::kRowsPerStrip)) &&
       TIFFSetField(tif, TIFFTAG_SAMPLESPERPIXEL, uint16_t(image.channels)) &&
       TIFFSetField(tif, TIFFTAG_ORIENTATION, uint16_t(ORIENTATION_TOPLEFT)) &&
       TIFFSetField(tif, TIFFTAG_BITSPERSAMPLE, uint16_t(bits)) &&
       TIFFSetField(tif, TIFFTAG_SAMPLEFORMAT,
                    uint16_t(isFloat ? SAMPLEFORMAT_IEEEFP : SAMPLEFORMAT_UINT)) &&
       TIFFSetField(tif, TIFFTAG_COMPRESSION, uint16_t(COMPRESSION_ADOBE_DEFLATE)) &&
       TIFFSetField(tif, TIFFTAG_PREDICTOR,
                    uint16_t(isFloat ? PREDICTOR_FLOATINGPOINT : PREDICTOR_HORIZONTAL)) &&
       // Deflate's fastest level: a render's image compresses about as well
       // (the predictor does most of the work) at a fraction of the time.
       TIFFSetField(tif, TIFFTAG_ZIPQUALITY, 1);
  const bool rgb = image.channels >= 3;
  ok = ok && TIFFSetField(tif, TIFFTAG_PHOTOMETRIC,
                          uint16_t(rgb ? PHOTOMETRIC_RGB : PHOTOMETRIC_MINISBLACK));
  const int colourChannels = rgb ? 3 : 1;
  if ((image.alphaChannel >= 0 || image.channels > 3) && image.channels > colourChannels) {
    std::vector<uint16_t> extra(std::size_t(image.channels - colourChannels),
                                uint16_t(EXTRASAMPLE_UNSPECIFIED));
    for (std::size_t c = 0; c < extra.size(); ++c)
      if (image.alphaChannel == int(c) + colourChannels) extra[c] = EXTRASAMPLE_ASSOCALPHA;
    ok = ok && TIFFSetField(tif, TIFFTAG_EXTRASAMPLES, uint16_t(extra.size()), extra.data());
  }
  ok = ok && TIFFSetField(tif, TIFFTAG_PLANARCONFIG, uint16_t(PLANARCONFIG_CONTIG)) &&
       TIFFSetField(tif, TIFFTAG_DATETIME, Now().c_str());
  if (image.x || image.y)  // TIFF holds no negative origin
    ok = ok && TIFFSetField(tif, TIFFTAG_XPOSITION, double(std::max(0, image.x))) &&
         TIFFSetField(tif, TIFFTAG_YPOSITION, double(std::max(0, image.y)));
  if (image.worldToCamera && image.worldToScreen) {
    EnsureMatrixTags(tif);
    ok = ok && TIFFSetField(tif, TIFFTAG_PIXAR_MATRIX_WORLDTOCAMERA, image.worldToCamera) &&
         TIFFSetField(tif, TIFFTAG_PIXAR_MATRIX_WORLDTOSCREEN, image.worldToScreen);
  }
  return ok;
}

// A file in memory, for encoding one strip on its own (TiffWriter::EncodeStrip).
struct MemoryFile {
  std::vector<unsigned char> bytes;
  std::size_t at = 0;
};

tmsize_t MemoryRead(thandle_t handle, void* data, tmsize_t size) {
  auto* f = static_cast<MemoryFile*>(handle);
  const std::size_t n = f->at < f->bytes.size() ? std::min(std::size_t(size), f->bytes.size() - f->at) : 0;
  if (n) std::memcpy(data, f->bytes.data() + f->at, n);
  f->at += n;
  return tmsize_t(n);
}

tmsize_t MemoryWrite(thandle_t handle, void* data, tmsize_t size) {
  auto* f = static_cast<MemoryFile*>(handle);
  if (size < 0) return -1;
  if (f->at + std::size_t(size) > f->bytes.size()) f->bytes.resize(f->at + std::size_t(size));
  if (size) std::memcpy(f->bytes.data() + f->at, data, std::size_t(size));
  f->at += std::size_t(size);
  return size;
}

toff_t MemorySeek(thandle_t handle, toff_t offset, int whence) {
  auto* f = static_cast<MemoryFile*>(handle);
  const std::size_t base = whence == SEEK_CUR ? f->at : whence == SEEK_END ? f->bytes.size() : 0;
  f->at = base + std::size_t(offset);
  return toff_t(f->at);
}

int MemoryClose(thandle_t) {
  return 0;
}

toff_t MemorySize(thandle_t handle) {
  return toff_t(static_cast<MemoryFile*>(handle)->bytes.size());
}

int MemoryMap(thandle_t, void**, toff_t*) {
  return 0;
}

void MemoryUnmap(thandle_t, void*, toff_t) {}

}  // namespace

// A one-strip file in memory with the file's tags, which encodes strip
// after strip: libtiff's own predictor and codec make the bytes, which are
// the strip's bytes in the file. Each encoding rewrites the file's one strip
// (libtiff writes it again in place, or at the end of the file, which is
// cut back to its header first), so the codec's state, libtiff's buffers
// and the copy the predictor works on are allocated, and their pages
// touched, once per encoder rather than once per strip.
struct TiffWriter::StripEncoder {
  MemoryFile memory;
  struct tiff* tif = nullptr;
  int rows = 0;                     // the strip height its tags say
  std::size_t headerBytes = 0;      // the file before any strip
  std::string reason;               // libtiff's first error
  std::vector<unsigned char> copy;  // the rows, which the predictor changes in place
  StripEncoder() = default;
  StripEncoder(const StripEncoder&) = delete;
  StripEncoder& operator=(const StripEncoder&) = delete;
  ~StripEncoder() {
    if (tif) TIFFCleanup(tif);  // the strips' bytes were all it was for
  }
};

TiffWriter::TiffWriter() = default;

TiffWriter::~TiffWriter() {
  if (tif_) TIFFClose(tif_);
}

bool TiffWriter::Fail(const char* what, std::string* error) {
  if (error) *error = reason_.empty() ? std::string(what) : reason_;
  return false;
}

bool TiffWriter::Open(const std::string& path, const ImageFile& header, std::string* error) {
  reason_.clear();
  TIFFOpenOptions* options = TIFFOpenOptionsAlloc();
  TIFFOpenOptionsSetErrorHandlerExtR(options, KeepError, &reason_);
  TIFFOpenOptionsSetWarningHandlerExtR(options, DropWarning, nullptr);
  tif_ = TIFFOpenExt(path.c_str(), "w", options);
  TIFFOpenOptionsFree(options);
  if (!tif_) return Fail("cannot open the file", error);
  if (!SetTags(tif_, header)) return Fail("cannot write the file", error);
  const std::size_t bytesPerValue = header.pixel == ImageFile::Pixel::UInt8    ? 1
                                    : header.pixel == ImageFile::Pixel::UInt16 ? 2
                                                                               : 4;
  height_ = header.height;
  rowBytes_ = std::size_t(header.width) * std::size_t(header.channels) * bytesPerValue;
  header_ = header;
  header_.pixels = nullptr;
  header_.worldToCamera = header_.worldToScreen = nullptr;  // not needed to encode
  return true;
}

int TiffWriter::RowsOf(int s) const {
  return std::max(0, std::min(kRowsPerStrip, height_ - s * kRowsPerStrip));
}

bool TiffWriter::WriteStrip(int s, const void* rows, std::string* error) {
  std::vector<unsigned char> bytes;
  return EncodeStrip(s, rows, &bytes, error) && WriteEncoded(s, bytes, error);
}

bool TiffWriter::EncodeStrip(int s, const void* rows, std::vector<unsigned char>* out, std::string* error) const {
  if (!tif_ || s < 0 || s >= Strips()) {
    if (error) *error = "no such strip";
    return false;
  }
  const int height = RowsOf(s);
  std::unique_ptr<StripEncoder> encoder;
  auto failed = [&] {  // libtiff's reason, or ours
    if (error) *error = encoder->reason.empty() ? std::string("cannot encode the file") : encoder->reason;
    return false;
  };
  {
    std::lock_guard<std::mutex> lock(encodersMutex_);
    for (std::size_t k = 0; k < encoders_.size(); ++k)
      if (encoders_[k]->rows == height) {
        encoder = std::move(encoders_[k]);
        encoders_.erase(encoders_.begin() + std::ptrdiff_t(k));
        break;
      }
  }
  if (!encoder) {
    encoder = std::make_unique<StripEncoder>();
    encoder->rows = height;
    TIFFOpenOptions* options = TIFFOpenOptionsAlloc();
    TIFFOpenOptionsSetErrorHandlerExtR(options, KeepError, &encoder->reason);
    TIFFOpenOptionsSetWarningHandlerExtR(options, DropWarning, nullptr);
    encoder->tif = TIFFClientOpenExt("strip", "w", &encoder->memory, MemoryRead, MemoryWrite, MemorySeek,
                                     MemoryClose, MemorySize, MemoryMap, MemoryUnmap, options);
    TIFFOpenOptionsFree(options);
    ImageFile one = header_;
    one.height = height;
    one.fullWidth = one.width;
    one.fullHeight = one.height;
    one.x = one.y = 0;
    if (!encoder->tif || !SetTags(encoder->tif, one)) return failed();
    encoder->headerBytes = encoder->memory.bytes.size();
  }
  MemoryFile& memory = encoder->memory;
  memory.bytes.resize(encoder->headerBytes);  // the last strip's bytes are taken
  memory.at = memory.bytes.size();
  const auto* bytes = static_cast<const unsigned char*>(rows);
  encoder->copy.assign(bytes, bytes + std::size_t(height) * rowBytes_);
  TIFF* tif = encoder->tif;
  bool ok = TIFFWriteEncodedStrip(tif, 0, encoder->copy.data(), tmsize_t(encoder->copy.size())) >= 0;
  if (ok) {
    const uint64_t offset = TIFFGetStrileOffset(tif, 0), count = TIFFGetStrileByteCount(tif, 0);
    ok = offset <= memory.bytes.size() && count <= memory.bytes.size() - offset;
    if (ok)
      out->assign(memory.bytes.begin() + std::ptrdiff_t(offset),
                  memory.bytes.begin() + std::ptrdiff_t(offset + count));
  }
  if (!ok) return failed();  // (a failed encoder is not reused)
  std::lock_guard<std::mutex> lock(encodersMutex_);
  encoders_.push_back(std::move(encoder));
  return true;
}

bool TiffWriter::WriteEncoded(int s, const std::vector<unsigned char>& bytes, std::string* error) {
  if (!tif_ || s < 0 || s >= Strips()) return Fail("no such strip", error);
  if (TIFFWriteRawStrip(tif_, uint32_t(s), const_cast<unsigned char*>(bytes.data()), tmsize_t(bytes.size())) < 0)
    return Fail("cannot write the file", error);
  return true;
}

bool TiffWriter::Close(std::string* error) {
  if (!tif_) return Fail("not open", error);
  {
    std::lock_guard<std::mutex> lock(encodersMutex_);
    encoders_.clear();
  }
  const bool ok = TIFFFlush(tif_) != 0;
  TIFFClose(tif_);
  tif_ = nullptr;
  return ok ? true : Fail("cannot write the file", error);
}

bool WriteTiff(const std::string& path, const ImageFile& image, std::string* error) {
  TiffWriter writer;
  if (!writer.Open(path, image, error)) return false;
  const auto* pixels = static_cast<const unsigned char*>(image.pixels);
  for (int s = 0; s < writer.Strips(); ++s)
    if (!writer.WriteStrip(s, pixels + std::size_t(s) * TiffWriter::kRowsPerStrip * writer.RowBytes(), error))
      return false;
  return writer.Close(error);
}

}  // namespace hider
