#include "hider/display.h"

#include <unistd.h>

#include <Imath/half.h>
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfTiledOutputFile.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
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

// Buffers the image and writes it at Close as a TIFF (libtiff) or a PNG
// (libpng), image_file.h.
class BufferedDisplay final : public Display {
 public:
  enum class Format { Tiff, Png };

  BufferedDisplay(const DisplaySpec& spec, Format format, std::string path, bool announce, bool depthMap = false)
      : spec_(spec), format_(format), path_(std::move(path)), announce_(announce), depthMap_(depthMap) {}

  void Open(const Frame& frame) override {
    channels_ = SelectChannels(frame, spec_.mode);
    crop_ = frame.CropPixels();
    xRes_ = frame.Options().xResolution;
    yRes_ = frame.Options().yResolution;
    if (crop_.Empty()) throw std::runtime_error("display " + spec_.name + ": empty crop window");
    image_.assign(std::size_t(crop_.Width()) * std::size_t(crop_.Height()) * channels_.size(), 0.0f);
    bool onlyDepth = true;
    for (const OutputChannel& ch : channels_) onlyDepth = onlyDepth && ch.depth;
    quantize_ = onlyDepth ? spec_.depthQuantize : spec_.colorQuantize;
    open_ = true;
  }

  void WriteBucket(const PixelBlock& block) override {
    if (!open_) return;
    const std::size_t nc = channels_.size();
    for (int y = std::max(block.rect.y0, crop_.y0); y < std::min(block.rect.y1, crop_.y1); ++y)
      for (int x = std::max(block.rect.x0, crop_.x0); x < std::min(block.rect.x1, crop_.x1); ++x)
        for (std::size_t c = 0; c < nc; ++c)
          image_[(std::size_t(y - crop_.y0) * std::size_t(crop_.Width()) + std::size_t(x - crop_.x0)) * nc + c] =
              block.At(x, y, channels_[c].source);
  }

  void Close() override {
    if (!open_) return;
    open_ = false;
    const int nc = int(channels_.size());
    ImageFile image;
    image.width = crop_.Width();
    image.height = crop_.Height();
    image.x = crop_.x0;
    image.y = crop_.y0;
    image.fullWidth = xRes_;
    image.fullHeight = yRes_;
    image.channels = nc;
    for (int c = 0; c < nc; ++c)
      if (channels_[std::size_t(c)].name == "A") image.alphaChannel = c;
    if (depthMap_) {
      image.worldToCamera = spec_.worldToCamera.data();
      image.worldToScreen = spec_.worldToScreen.data();
    }
    std::vector<unsigned char> bytes;
    std::vector<unsigned short> shorts;
    if (quantize_.IsFloat()) {
      image.pixel = ImageFile::Pixel::Float;
      image.pixels = image_.data();
    } else {
      const std::size_t count = image_.size();
      const int w = crop_.Width(), h = crop_.Height();
      // Per pixel its hash once, then each channel's code.
      auto codes = [&](auto* out, int top) {
        std::size_t i = 0;
        for (int y = 0; y < h; ++y)
          for (int x = 0; x < w; ++x) {
            const std::uint32_t pixelHash = HashPixelBase(crop_.x0 + x, crop_.y0 + y);
            for (int c = 0; c < nc; ++c, ++i) {
              const float dither = DitherOffsetOf(pixelHash, c, quantize_.ditherAmplitude);
              out[i] = static_cast<std::remove_pointer_t<decltype(out)>>(
                  std::clamp(QuantizeValue(image_[i], quantize_, dither), 0, top));
            }
          }
      };
      if (quantize_.IntegerBytes() == 1) {
        bytes.resize(count);
        codes(bytes.data(), 255);
        image.pixel = ImageFile::Pixel::UInt8;
        image.pixels = bytes.data();
      } else {
        shorts.resize(count);
        codes(shorts.data(), 65535);
        image.pixel = ImageFile::Pixel::UInt16;
        image.pixels = shorts.data();
      }
    }
    const std::string temp = TemporaryPathFor(path_);
    std::string error;
    const bool written = format_ == Format::Tiff ? WriteTiff(temp, image, &error) : WritePng(temp, image, &error);
    if (!written) {
      RemoveQuietly(temp);
      throw std::runtime_error("display " + path_ + ": " + error);
    }
    RenameOrThrow(temp, path_);
    if (announce_) std::printf("framebuffer display: wrote %s\n", path_.c_str());
  }

  void Abort() override {
    open_ = false;
    image_.clear();
  }

  const std::string& Path() const override { return path_; }

 private:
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
  std::vector<float> image_;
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
  const std::string type = Lower(spec.type);
  if (type == "openexr" || type == "exr") return std::make_unique<ExrDisplay>(spec);
  if (type == "tiff" || type == "file") return std::make_unique<BufferedDisplay>(spec, BufferedDisplay::Format::Tiff, spec.name, false);
  if (type == "png") return std::make_unique<BufferedDisplay>(spec, BufferedDisplay::Format::Png, spec.name, false);
  if (type == "framebuffer") {
    const std::string path = EndsWith(Lower(spec.name), ".png") ? spec.name : spec.name + ".png";
    return std::make_unique<BufferedDisplay>(spec, BufferedDisplay::Format::Png, path, true);
  }
  if (type == "zfile" || type == "shadow") {
    DisplaySpec depth = spec;
    depth.mode = "z";
    depth.depthQuantize = QuantizeSpec{0, 0, 0, 0.0f};
    return std::make_unique<BufferedDisplay>(depth, BufferedDisplay::Format::Tiff, spec.name, false, true);
  }
  throw std::invalid_argument("display: unknown type \"" + spec.type + "\"");
}

}  // namespace hider
