#include "hider/display.h"
#include "hider/display_types.h"

#include <unistd.h>

#include <Imath/half.h>
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfTiledOutputFile.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <type_traits>

#include "hider/image_file.h"

namespace hider {
namespace {

std::string Lower(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
  return out;
}

bool EndsWith(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

void RemoveQuietly(const std::string& path) {
  std::error_code ec;
  std::filesystem::remove(path, ec);
}

void RenameOrThrow(const std::string& from, const std::string& to) {
  std::error_code ec;
  std::filesystem::rename(from, to, ec);
  if (ec) {
    RemoveQuietly(from);
    throw std::runtime_error("display: cannot rename " + from + " to " + to + ": " + ec.message());
  }
}

// ---------------------------------------------------------------- OpenEXR

class ExrDisplay final : public Display {
 public:
  explicit ExrDisplay(const DisplaySpec& spec) : spec_(spec) {}
  ~ExrDisplay() override {
    if (file_) Abort();
  }

  void Open(const Frame& frame) override {
    channels_ = SelectChannels(frame, spec_.mode);
    channelTypes_.clear();
    crop_ = frame.CropPixels();
    if (crop_.Empty()) throw std::runtime_error("display " + spec_.name + ": empty crop window");
    tileSize_ = frame.Options().bucketSize;
    const FrameOptions& opt = frame.Options();
    Imath::Box2i displayWindow(Imath::V2i(0, 0), Imath::V2i(opt.xResolution - 1, opt.yResolution - 1));
    Imath::Box2i dataWindow(Imath::V2i(crop_.x0, crop_.y0), Imath::V2i(crop_.x1 - 1, crop_.y1 - 1));
    Imf::Header header(displayWindow, dataWindow);
    header.compression() = Imf::ZIP_COMPRESSION;
    // zlib's fastest level: a tile is compressed while its bucket's thread
    // waits, and the fastest level costs a few per cent of file size.
    header.zipCompressionLevel() = 1;
    header.lineOrder() = Imf::RANDOM_Y;
    header.setTileDescription(Imf::TileDescription(unsigned(tileSize_), unsigned(tileSize_), Imf::ONE_LEVEL));
    for (const OutputChannel& ch : channels_) {
      const Imf::PixelType type = (ch.depth || spec_.floatPixels) ? Imf::FLOAT : Imf::HALF;
      header.channels().insert(ch.name, Imf::Channel(type));
      channelTypes_.push_back(type);
    }
    tempPath_ = TemporaryPathFor(spec_.name);
    try {
      file_ = std::make_unique<Imf::TiledOutputFile>(tempPath_.c_str(), header);
    } catch (const std::exception& e) {
      RemoveQuietly(tempPath_);
      throw std::runtime_error("display " + spec_.name + ": " + e.what());
    }
    tilesX_ = file_->numXTiles(0);
    tilesY_ = file_->numYTiles(0);
    written_.assign(std::size_t(tilesX_) * std::size_t(tilesY_), 0);
  }

  void WriteBucket(const PixelBlock& block) override {
    if (!file_) return;
    const int tx = (block.rect.x0 - crop_.x0) / tileSize_, ty = (block.rect.y0 - crop_.y0) / tileSize_;
    if (tx < 0 || ty < 0 || tx >= tilesX_ || ty >= tilesY_) return;
    const std::size_t done = std::size_t(ty) * std::size_t(tilesX_) + std::size_t(tx);
    if (written_[done]) return;
    WriteTile(tx, ty, &block);
    written_[done] = 1;
  }

  void Close() override {
    if (!file_) return;
    try {
      // Tiles never delivered (an interrupted render) are written empty so
      // that the file is complete.
      for (int ty = 0; ty < tilesY_; ++ty)
        for (int tx = 0; tx < tilesX_; ++tx)
          if (!written_[std::size_t(ty) * std::size_t(tilesX_) + std::size_t(tx)]) WriteTile(tx, ty, nullptr);
      file_.reset();
    } catch (const std::exception& e) {
      file_.reset();
      RemoveQuietly(tempPath_);
      throw std::runtime_error("display " + spec_.name + ": " + e.what());
    }
    RenameOrThrow(tempPath_, spec_.name);
  }

  void Abort() override {
    try {
      file_.reset();
    } catch (...) {
    }
    file_.reset();
    RemoveQuietly(tempPath_);
  }

  const std::string& Path() const override { return spec_.name; }

 private:
  // Writes tile (tx, ty) from block (zeros when block is null). Tiled
  // output needs frame-buffer types equal to the file's, so half channels
  // are converted here.
  void WriteTile(int tx, int ty, const PixelBlock* block) {
    const Imath::Box2i box = file_->dataWindowForTile(tx, ty);
    const int w = box.max.x - box.min.x + 1, h = box.max.y - box.min.y + 1;
    const std::size_t nc = channels_.size();
    const std::size_t count = std::size_t(w) * std::size_t(h) * nc;
    floatBuffer_.assign(count, 0.0f);
    halfBuffer_.assign(count, half(0.0f));
    for (std::size_t c = 0; c < nc; ++c) {
      const bool isHalf = channelTypes_[c] == Imf::HALF;
      for (int y = 0; y < h && block; ++y)
        for (int x = 0; x < w; ++x) {
          const std::size_t i = (std::size_t(y) * std::size_t(w) + std::size_t(x)) * nc + c;
          const float v = block->At(box.min.x + x, box.min.y + y, channels_[c].source);
          if (isHalf)
            halfBuffer_[i] = half(v);
          else
            floatBuffer_[i] = v;
        }
    }
    Imf::FrameBuffer fb;
    for (std::size_t c = 0; c < nc; ++c) {
      const bool isHalf = channelTypes_[c] == Imf::HALF;
      const void* base = isHalf ? static_cast<const void*>(halfBuffer_.data() + c)
                                : static_cast<const void*>(floatBuffer_.data() + c);
      const std::size_t size = isHalf ? sizeof(half) : sizeof(float);
      fb.insert(channels_[c].name, Imf::Slice::Make(channelTypes_[c], base, box.min, w, h, nc * size,
                                                    nc * size * std::size_t(w)));
    }
    file_->setFrameBuffer(fb);
    file_->writeTile(tx, ty);
  }

  DisplaySpec spec_;
  std::vector<OutputChannel> channels_;
  PixelRect crop_;
  int tileSize_ = 16, tilesX_ = 0, tilesY_ = 0;
  std::string tempPath_;
  std::unique_ptr<Imf::TiledOutputFile> file_;
  std::vector<unsigned char> written_;
  std::vector<Imf::PixelType> channelTypes_;
  std::vector<float> floatBuffer_;
  std::vector<half> halfBuffer_;
};

// ------------------------------------------------------- TIFF and PNG

// Buffers the image and writes it as a TIFF (libtiff) or a PNG (libpng),
// image_file.h. A TIFF is written strip by strip as each strip's pixels are
// all in (the compression overlaps the render instead of following it), a
// PNG at Close. A TIFF holds only the strips some bucket has reached and
// that are not yet written, each in a buffer reused from a written one (no
// whole-image buffer to clear and fault in); pixels no bucket wrote are 0.
// Buckets may come from several threads at once (ConcurrentWrites): their
// pixels are copied under a lock, and the thread whose bucket completes a
// strip quantizes and compresses it outside it (strips in parallel), then
// writes its bytes under the file's lock.
class BufferedDisplay final : public Display {
 public:
  enum class Format { Tiff, Png };

  BufferedDisplay(const DisplaySpec& spec, Format format, std::string path, bool announce, bool depthMap = false)
      : spec_(spec), format_(format), path_(std::move(path)), announce_(announce), depthMap_(depthMap) {}

  ~BufferedDisplay() override {
    if (tiff_) Abort();
  }

  void Open(const Frame& frame) override {
    channels_ = SelectChannels(frame, spec_.mode);
    crop_ = frame.CropPixels();
    xRes_ = frame.Options().xResolution;
    yRes_ = frame.Options().yResolution;
    if (crop_.Empty()) throw std::runtime_error("display " + spec_.name + ": empty crop window");
    if (format_ == Format::Png)
      image_.assign(std::size_t(crop_.Width()) * std::size_t(crop_.Height()) * channels_.size(), 0.0f);
    bool onlyDepth = true;
    for (const OutputChannel& ch : channels_) onlyDepth = onlyDepth && ch.depth;
    quantize_ = onlyDepth ? spec_.depthQuantize : spec_.colorQuantize;
    if (format_ == Format::Tiff) {
      temp_ = TemporaryPathFor(path_);
      tiff_ = std::make_unique<TiffWriter>();
      std::string error;
      if (!tiff_->Open(temp_, Header(), &error)) {
        tiff_.reset();
        RemoveQuietly(temp_);
        throw std::runtime_error("display " + path_ + ": " + error);
      }
      written_.assign(std::size_t(crop_.Width()) * std::size_t(crop_.Height()), 0);
      stripFilled_.assign(std::size_t(tiff_->Strips()), 0);
      stripDone_.assign(std::size_t(tiff_->Strips()), 0);
      strips_.clear();
      strips_.resize(std::size_t(tiff_->Strips()));
    }
    open_ = true;
  }

  bool ConcurrentWrites() const override { return true; }

  void WriteBucket(const PixelBlock& block) override {
    std::vector<int> complete;  // strips this bucket completed
    {
      std::lock_guard<std::mutex> lock(mutex_);
      CopyBucket(block, &complete);
    }
    for (const int s : complete) EncodeStrip(s);
  }

  void Close() override {
    if (!open_) return;
    open_ = false;
    std::string error;
    if (tiff_) {
      // Strips some pixel of which never came (none, in a finished render).
      for (int s = 0; s < tiff_->Strips(); ++s)
        if (!stripDone_[std::size_t(s)]) {
          stripDone_[std::size_t(s)] = 1;
          EncodeStrip(s);
        }
      const bool closed = tiff_->Close(&error);
      tiff_.reset();
      if (!closed) {
        RemoveQuietly(temp_);
        throw std::runtime_error("display " + path_ + ": " + error);
      }
      RenameOrThrow(temp_, path_);
    } else {
      Codes codes;
      ImageFile image = Header();
      image.pixels = Pixels(image_.data(), 0, crop_.Height(), codes);
      const std::string temp = TemporaryPathFor(path_);
      if (!WritePng(temp, image, &error)) {
        RemoveQuietly(temp);
        throw std::runtime_error("display " + path_ + ": " + error);
      }
      RenameOrThrow(temp, path_);
    }
    if (announce_) std::printf("framebuffer display: wrote %s\n", path_.c_str());
  }

  void Abort() override {
    open_ = false;
    image_.clear();
    strips_.clear();
    freeStrips_.clear();
    if (tiff_) {
      tiff_.reset();  // closes the file unfinished
      RemoveQuietly(temp_);
    }
  }

  const std::string& Path() const override { return path_; }

 private:
  // The bucket's pixels into the image (PNG) or their strips (TIFF), under
  // mutex_; the TIFF strips it completes are marked done and listed.
  void CopyBucket(const PixelBlock& block, std::vector<int>* complete) {
    if (!open_) return;
    const std::size_t nc = channels_.size();
    const int y0 = std::max(block.rect.y0, crop_.y0), y1 = std::min(block.rect.y1, crop_.y1);
    const int x0 = std::max(block.rect.x0, crop_.x0), x1 = std::min(block.rect.x1, crop_.x1);
    const std::size_t w = std::size_t(crop_.Width());
    for (int y = y0; y < y1; ++y) {
      // The row's floats: in the image (PNG) or in its strip's buffer (TIFF).
      float* row = tiff_ ? StripRow(y - crop_.y0) : image_.data() + std::size_t(y - crop_.y0) * w * nc;
      for (int x = x0; x < x1; ++x) {
        const std::size_t pixel = std::size_t(y - crop_.y0) * w + std::size_t(x - crop_.x0);
        float* dst = row + std::size_t(x - crop_.x0) * nc;
        for (std::size_t c = 0; c < nc; ++c) dst[c] = block.At(x, y, channels_[c].source);
        if (tiff_ && !written_[pixel]) {
          written_[pixel] = 1;
          ++stripFilled_[std::size_t((y - crop_.y0) / TiffWriter::kRowsPerStrip)];
        }
      }
    }
    if (!tiff_ || y0 >= y1 || x0 >= x1) return;
    for (int s = (y0 - crop_.y0) / TiffWriter::kRowsPerStrip; s <= (y1 - 1 - crop_.y0) / TiffWriter::kRowsPerStrip; ++s)
      if (!stripDone_[std::size_t(s)] &&
          stripFilled_[std::size_t(s)] == std::size_t(tiff_->RowsOf(s)) * std::size_t(crop_.Width())) {
        stripDone_[std::size_t(s)] = 1;
        complete->push_back(s);
      }
  }

  // The file's description: everything but the pixels.
  ImageFile Header() const {
    ImageFile image;
    image.width = crop_.Width();
    image.height = crop_.Height();
    image.x = crop_.x0;
    image.y = crop_.y0;
    image.fullWidth = xRes_;
    image.fullHeight = yRes_;
    image.channels = int(channels_.size());
    for (std::size_t c = 0; c < channels_.size(); ++c)
      if (channels_[c].name == "A") image.alphaChannel = int(c);
    if (depthMap_) {
      image.worldToCamera = spec_.worldToCamera.data();
      image.worldToScreen = spec_.worldToScreen.data();
    }
    image.pixel = quantize_.IsFloat()                 ? ImageFile::Pixel::Float
                  : quantize_.IntegerBytes() == 1     ? ImageFile::Pixel::UInt8
                                                      : ImageFile::Pixel::UInt16;
    return image;
  }

  // Rows [r0, r1) of the image, whose floats are at rows, as the file
  // stores them: the floats themselves, or their integer codes (Quantize,
  // dithered per pixel) written into codes.
  struct Codes {
    std::vector<unsigned char> bytes;
    std::vector<unsigned short> shorts;
  };
  const void* Pixels(const float* rows, int r0, int r1, Codes& codes) const {
    const int nc = int(channels_.size()), w = crop_.Width();
    if (quantize_.IsFloat()) return rows;
    const std::size_t count = std::size_t(r1 - r0) * std::size_t(w) * std::size_t(nc);
    // Per pixel its hash once, then each channel's code.
    auto quantize = [&](auto* out, int top) {
      std::size_t i = 0;
      for (int y = r0; y < r1; ++y)
        for (int x = 0; x < w; ++x) {
          const std::uint32_t pixelHash = HashPixelBase(crop_.x0 + x, crop_.y0 + y);
          float dither4[4];
          if (nc <= 4) DitherOffsetsOf4(pixelHash, quantize_.ditherAmplitude, dither4);
          for (int c = 0; c < nc; ++c, ++i) {
            const float dither = nc <= 4 ? dither4[c] : DitherOffsetOf(pixelHash, c, quantize_.ditherAmplitude);
            out[i] = static_cast<std::remove_pointer_t<decltype(out)>>(
                std::clamp(QuantizeValue(rows[i], quantize_, dither), 0, top));
          }
        }
    };
    if (quantize_.IntegerBytes() == 1) {
      codes.bytes.resize(count);
      quantize(codes.bytes.data(), 255);
      return codes.bytes.data();
    }
    codes.shorts.resize(count);
    quantize(codes.shorts.data(), 65535);
    return codes.shorts.data();
  }

  // Row r of the crop (TIFF): in its strip's buffer, taken when the strip
  // is first reached (under mutex_).
  float* StripRow(int r) {
    const int s = r / TiffWriter::kRowsPerStrip;
    std::vector<float>& strip = strips_[std::size_t(s)];
    const std::size_t rowFloats = std::size_t(crop_.Width()) * channels_.size();
    if (strip.empty()) {
      if (!freeStrips_.empty()) {
        strip.swap(freeStrips_.back());
        freeStrips_.pop_back();
      } else {
        strip.assign(rowFloats * std::size_t(TiffWriter::kRowsPerStrip), 0.0f);
      }
    }
    return strip.data() + std::size_t(r - s * TiffWriter::kRowsPerStrip) * rowFloats;
  }

  // Quantizes, compresses and writes strip s, marked done: no other thread
  // touches its buffer now. Outside mutex_ but to take the buffer and give
  // it back; the file's write under fileMutex_.
  void EncodeStrip(int s) {
    const int r0 = s * TiffWriter::kRowsPerStrip, r1 = r0 + tiff_->RowsOf(s);
    const std::size_t w = std::size_t(crop_.Width()), nc = channels_.size();
    std::vector<float> strip;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      StripRow(r0);  // a buffer for a strip no bucket reached (Close)
      strip.swap(strips_[std::size_t(s)]);
      // A reused buffer holds an earlier strip's pixels: those no bucket
      // wrote here (none, in a finished render) are cleared.
      if (stripFilled_[std::size_t(s)] != std::size_t(r1 - r0) * w)
        for (std::size_t p = std::size_t(r0) * w; p < std::size_t(r1) * w; ++p)
          if (!written_[p]) std::fill_n(strip.data() + (p - std::size_t(r0) * w) * nc, nc, 0.0f);
    }
    std::string error;
    Codes codes;
    std::vector<unsigned char> bytes;
    bool ok = tiff_->EncodeStrip(s, Pixels(strip.data(), r0, r1, codes), &bytes, &error);
    if (ok) {
      std::lock_guard<std::mutex> lock(fileMutex_);
      ok = tiff_->WriteEncoded(s, bytes, &error);
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      freeStrips_.push_back(std::move(strip));
    }
    if (!ok) throw std::runtime_error("display " + path_ + ": " + error);
  }

  DisplaySpec spec_;
  Format format_;
  std::string path_;
  bool announce_;
  bool depthMap_;
  bool open_ = false;
  std::vector<OutputChannel> channels_;
  PixelRect crop_;
  int xRes_ = 0, yRes_ = 0;
  QuantizeSpec quantize_;
  std::vector<float> image_;  // PNG: the whole crop
  // TIFF: the file being written, and per pixel / per strip what is in.
  std::string temp_;
  std::unique_ptr<TiffWriter> tiff_;
  std::vector<std::uint8_t> written_;
  std::vector<std::size_t> stripFilled_;
  std::vector<std::uint8_t> stripDone_;
  std::vector<std::vector<float>> strips_;      // per strip its rows' floats, while reached and not written
  std::vector<std::vector<float>> freeStrips_;  // buffers of written strips, for reuse
  std::mutex mutex_;      // guards the pixels' buffers and what is in (WriteBucket from several threads)
  std::mutex fileMutex_;  // guards the file's writes
};

}  // namespace

std::string TemporaryPathFor(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path p(path);
  const std::string base = p.filename().string();
  const std::string name = "." + base + ".partial-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  return (p.parent_path() / name).string();
}

std::vector<OutputChannel> SelectChannels(const Frame& frame, std::string_view mode) {
  std::vector<OutputChannel> out;
  const std::vector<AovChannel>& aovs = frame.Options().aovs;
  std::size_t start = 0;
  while (start <= mode.size()) {
    std::size_t end = mode.find(',', start);
    if (end == std::string_view::npos) end = mode.size();
    std::string item(mode.substr(start, end - start));
    while (!item.empty() && item.front() == ' ') item.erase(item.begin());
    while (!item.empty() && item.back() == ' ') item.pop_back();
    start = end + 1;
    if (item.empty()) continue;
    const std::string lower = Lower(item);
    static const std::string_view kLetterModes[] = {"rgb", "rgba", "rgbz", "rgbaz", "a", "z", "az"};
    bool letters = false;
    for (std::string_view m : kLetterModes) letters = letters || lower == m;
    if (letters) {
      for (char c : lower) {
        switch (c) {
          case 'r': out.push_back({"R", kChanR, false}); break;
          case 'g': out.push_back({"G", kChanG, false}); break;
          case 'b': out.push_back({"B", kChanB, false}); break;
          case 'a': out.push_back({"A", kChanA, false}); break;
          case 'z': out.push_back({"Z", kChanZ, true}); break;
          default: break;
        }
      }
      continue;
    }
    bool found = false;
    for (std::size_t a = 0; a < aovs.size(); ++a) {
      if (aovs[a].name != item) continue;
      found = true;
      const int offset = frame.AovOffset(int(a));
      if (aovs[a].Components() == 1) {
        out.push_back({item, offset, false});
      } else {
        const char* suffix = aovs[a].type == "color" ? "rgb" : "xyz";
        for (int c = 0; c < 3; ++c) out.push_back({item + "." + suffix[c], offset + c, false});
      }
      break;
    }
    if (!found) throw std::invalid_argument("display mode: unknown channel \"" + item + "\"");
  }
  if (out.empty()) throw std::invalid_argument("display mode: no channels in \"" + std::string(mode) + "\"");
  return out;
}

std::unique_ptr<Display> CreateDisplay(const DisplaySpec& spec) {
  const std::optional<DisplayFormat> format = FindDisplayType(Lower(spec.type));
  if (format) {
    switch (*format) {
      case DisplayFormat::Exr: return std::make_unique<ExrDisplay>(spec);
      case DisplayFormat::Tiff:
        return std::make_unique<BufferedDisplay>(spec, BufferedDisplay::Format::Tiff, spec.name, false);
      case DisplayFormat::Png:
        return std::make_unique<BufferedDisplay>(spec, BufferedDisplay::Format::Png, spec.name, false);
      case DisplayFormat::Framebuffer: {
        const std::string path = EndsWith(Lower(spec.name), ".png") ? spec.name : spec.name + ".png";
        return std::make_unique<BufferedDisplay>(spec, BufferedDisplay::Format::Png, path, true);
      }
      case DisplayFormat::DepthMap: {
        DisplaySpec depth = spec;
        depth.mode = "z";
        depth.depthQuantize = QuantizeSpec{0, 0, 0, 0.0f};
        return std::make_unique<BufferedDisplay>(depth, BufferedDisplay::Format::Tiff, spec.name, false, true);
      }
    }
  }
  throw std::invalid_argument("display: unknown type \"" + spec.type + "\"");
}

}  // namespace hider
