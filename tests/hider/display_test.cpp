// Displays: what they write, read back through OpenImageIO.

#include "hider/display.h"

#include <gtest/gtest.h>
#include <Imath/half.h>
#include <OpenImageIO/imageio.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <atomic>
#include <filesystem>
#include <limits>
#include <map>
#include <stdexcept>
#include <thread>

#include "hider/hider.h"
#include "hider/image_file.h"
#include "hider/sampler.h"
#include "tests/hider/image_files.h"
#include "tests/hider/test_scenes.h"

namespace {

namespace fs = std::filesystem;

using hidertest::Entries;
using hidertest::Read;
using hidertest::ReadImage;
using hidertest::ScopedDir;

// A scene with AOVs: a gradient plane; N = (x, y, 1), diffuse = (0.1, 0.2, 0.3), id = 7.
struct AovScene {
  hider::ShadedGridStorage plane;
  AovScene() {
    const float grey[3] = {0.5f, 0.25f, 0.125f}, one[3] = {1, 1, 1};
    plane = hidertest::Rectangle(-4, -4, 44, 36, 3.0f, 12, 10, grey, one);
    const std::size_t n = plane.x.size();
    float* normal = plane.AddAov("N", 3);
    float* diffuse = plane.AddAov("diffuse", 3);
    float* id = plane.AddAov("id", 1);
    for (std::size_t k = 0; k < n; ++k) {
      normal[k] = plane.x[k];
      normal[n + k] = plane.y[k];
      normal[2 * n + k] = 1.0f;
      diffuse[k] = 0.1f;
      diffuse[n + k] = 0.2f;
      diffuse[2 * n + k] = 0.3f;
      id[k] = 7.0f;
    }
  }
};

hider::FrameOptions AovOptions() {
  hider::FrameOptions o;
  o.xResolution = 40;
  o.yResolution = 32;
  o.xSamples = o.ySamples = 2;
  o.filter = {"gaussian", 2, 2};
  o.bucketSize = 16;
  o.aovs = {{"N", "normal"}, {"diffuse", "color"}, {"id", "float"}};
  return o;
}


/// Bucket k of the frame as a resolved block: channel c < 4 of pixel
/// (x, y) is value(x, y, c), the rest 0.
template <class Value>
hider::PixelBlock BlockOf(const hider::Frame& frame, int k, Value value) {
  hider::PixelBlock block;
  block.rect = frame.BucketPixels(k % frame.BucketsX(), k / frame.BucketsX());
  block.channels = frame.ChannelCount();
  block.data.assign(std::size_t(block.rect.Width()) * std::size_t(block.rect.Height()) * std::size_t(block.channels),
                    0.0f);
  for (int y = block.rect.y0; y < block.rect.y1; ++y)
    for (int x = block.rect.x0; x < block.rect.x1; ++x)
      for (int c = 0; c < 4; ++c) block.At(x, y, c) = value(x, y, c);
  return block;
}

TEST(ExrDisplay, ChannelsAovsHalfAndFloat) {
  const ScopedDir scoped("exr_channels");
  const fs::path& dir = scoped.path;
  AovScene scene;
  const hider::FrameOptions opt = AovOptions();
  std::vector<hider::DisplaySpec> displays(4);
  displays[0] = {(dir / "beauty.exr").string(), "openexr", "rgba", false};
  displays[1] = {(dir / "depth.exr").string(), "exr", "rgbaz", true};
  displays[2] = {(dir / "normal.exr").string(), "openexr", "N", true};
  displays[3] = {(dir / "multi.exr").string(), "openexr", "rgba,N,diffuse,id", false};
  {
    hider::Hider h(opt, displays);
    const hider::ShadedGrid grid = scene.plane.View();
    EXPECT_EQ(h.Render([&](hider::Bucket& b) { b.Insert(grid); }), 3 * 2);
  }
  EXPECT_EQ(Entries(dir), (std::vector<std::string>{"beauty.exr", "depth.exr", "multi.exr", "normal.exr"}));
  const hider::Frame frame(opt);
  const auto expected = hidertest::RenderImage(frame, {scene.plane.View()});
  auto value = [&](int x, int y, int c) { return hidertest::PixelOf(frame, expected, x, y, c); };
  auto asHalf = [](float v) { return float(half(v)); };

  const ReadImage beauty = Read(displays[0].name);
  EXPECT_EQ(beauty.spec.format, OIIO::TypeDesc::HALF);
  EXPECT_EQ(beauty.spec.tile_width, 16);
  EXPECT_EQ(beauty.spec.tile_height, 16);
  EXPECT_EQ(beauty.spec.nchannels, 4);
  const ReadImage depth = Read(displays[1].name);
  EXPECT_EQ(depth.spec.nchannels, 5);
  EXPECT_EQ(depth.spec.format, OIIO::TypeDesc::FLOAT);
  const ReadImage normal = Read(displays[2].name);
  EXPECT_EQ(normal.spec.nchannels, 3);
  const ReadImage multi = Read(displays[3].name);
  EXPECT_EQ(multi.spec.nchannels, 4 + 3 + 3 + 1);
  for (const char* name : {"R", "G", "B", "A", "N.x", "N.y", "N.z", "diffuse.r", "diffuse.g", "diffuse.b", "id"})
    EXPECT_GE(multi.Channel(name), 0) << name;
  for (int y = 0; y < 32; y += 3) {
    for (int x = 0; x < 40; x += 3) {
      EXPECT_EQ(beauty.At(x, y, "R"), asHalf(value(x, y, hider::kChanR)));
      EXPECT_EQ(beauty.At(x, y, "A"), asHalf(value(x, y, hider::kChanA)));
      EXPECT_EQ(depth.At(x, y, "G"), value(x, y, hider::kChanG));
      EXPECT_EQ(depth.At(x, y, "Z"), value(x, y, hider::kChanZ));
      EXPECT_NEAR(depth.At(x, y, "Z"), 3.0f, 1e-6f);
      EXPECT_EQ(normal.At(x, y, "N.x"), value(x, y, frame.AovOffset(0)));
      EXPECT_EQ(normal.At(x, y, "N.y"), value(x, y, frame.AovOffset(0) + 1));
      // The filtered N of a linear field is near the pixel centre (jittered samples).
      EXPECT_NEAR(normal.At(x, y, "N.x"), float(x) + 0.5f, 0.15f);
      EXPECT_EQ(multi.At(x, y, "diffuse.g"), asHalf(0.2f));
      EXPECT_EQ(multi.At(x, y, "id"), 7.0f);
      EXPECT_EQ(multi.At(x, y, "B"), asHalf(0.125f));
    }
  }
}

TEST(ExrDisplay, DepthOnlyAndRgbModes) {
  const ScopedDir scoped("exr_modes");
  const fs::path& dir = scoped.path;
  hider::FrameOptions opt = AovOptions();
  opt.aovs.clear();
  const float grey[3] = {0.5f, 0.5f, 0.5f}, one[3] = {1, 1, 1};
  auto near = hidertest::Rectangle(-4, -4, 20, 36, 2.5f, 4, 4, grey, one);  // left half only
  const std::string zPath = (dir / "z.exr").string(), rgbPath = (dir / "rgb.exr").string();
  {
    hider::Hider h(opt, {{zPath, "openexr", "z"}, {rgbPath, "openexr", "rgb"}});
    const hider::ShadedGrid grid = near.View();
    h.Render([&](hider::Bucket& b) { b.Insert(grid); });
  }
  const ReadImage z = Read(zPath);
  ASSERT_EQ(z.spec.nchannels, 1);
  EXPECT_EQ(z.spec.channelnames[0], "Z");
  EXPECT_EQ(z.spec.format, OIIO::TypeDesc::FLOAT);  // depth stays float in a half file
  EXPECT_EQ(z.At(5, 5, "Z"), 2.5f);
  EXPECT_EQ(z.At(35, 5, "Z"), std::numeric_limits<float>::infinity());  // nothing there
  const ReadImage rgb = Read(rgbPath);
  ASSERT_EQ(rgb.spec.nchannels, 3);
  EXPECT_EQ(rgb.spec.format, OIIO::TypeDesc::HALF);
  EXPECT_EQ(rgb.At(5, 5, "G"), 0.5f);
  EXPECT_EQ(rgb.At(35, 5, "G"), 0.0f);
}

TEST(ExrDisplay, CropWindowSetsTheDataWindow) {
  const ScopedDir scoped("exr_crop");
  const fs::path& dir = scoped.path;
  AovScene scene;
  hider::FrameOptions opt = AovOptions();
  opt.cropXMin = 0.3f;
  opt.cropXMax = 0.8f;
  opt.cropYMin = 0.2f;
  opt.cropYMax = 0.9f;
  opt.bucketSize = 8;
  const hider::PixelRect crop = hider::CropWindowPixels(40, 32, 0.3f, 0.8f, 0.2f, 0.9f);
  const std::string path = (dir / "crop.exr").string();
  {
    hider::Hider h(opt, {{path, "openexr", "rgba", true}});
    const hider::ShadedGrid grid = scene.plane.View();
    h.Render([&](hider::Bucket& b) { b.Insert(grid); });
  }
  const ReadImage img = Read(path);
  EXPECT_EQ(img.spec.x, crop.x0);
  EXPECT_EQ(img.spec.y, crop.y0);
  EXPECT_EQ(img.spec.width, crop.Width());
  EXPECT_EQ(img.spec.height, crop.Height());
  EXPECT_EQ(img.spec.full_x, 0);
  EXPECT_EQ(img.spec.full_y, 0);
  EXPECT_EQ(img.spec.full_width, 40);
  EXPECT_EQ(img.spec.full_height, 32);
  EXPECT_EQ(img.spec.tile_width, 8);
  // The cropped pixels are the same as those of the full render.
  hider::FrameOptions fullOpt = AovOptions();
  const hider::Frame full(fullOpt);
  const auto expected = hidertest::RenderImage(full, {scene.plane.View()});
  for (int y = crop.y0; y < crop.y1; ++y)
    for (int x = crop.x0; x < crop.x1; ++x)
      ASSERT_EQ(img.At(x, y, "R"), hidertest::PixelOf(full, expected, x, y, hider::kChanR));
}

TEST(ExrDisplay, InterruptedRenderLeavesAValidFileWithFinishedBuckets) {
  const ScopedDir scoped("exr_cancel");
  const fs::path& dir = scoped.path;
  hider::FrameOptions opt = AovOptions();
  opt.aovs.clear();
  opt.bucketSize = 8;  // 5 x 4 buckets
  const float white[3] = {1, 1, 1}, one[3] = {1, 1, 1};
  auto plane = hidertest::Rectangle(-4, -4, 44, 36, 1.0f, 4, 4, white, one);
  const std::string path = (dir / "partial.exr").string();
  std::atomic<bool> cancel{false};
  std::atomic<int> started{0};
  int delivered = 0;
  {
    hider::Hider h(opt, {{path, "openexr", "rgba", false}});
    const hider::ShadedGrid grid = plane.View();
    delivered = h.Render(
        [&](hider::Bucket& b) {
          b.Insert(grid);
          if (++started >= 3) cancel = true;
        },
        &cancel);
  }
  EXPECT_GE(delivered, 3);
  EXPECT_LT(delivered, 20);
  EXPECT_EQ(Entries(dir), std::vector<std::string>{"partial.exr"});
  const ReadImage img = Read(path);
  ASSERT_EQ(img.spec.width, 40);
  // Each bucket is either finished (alpha 1 everywhere) or empty (0).
  int finished = 0;
  for (int by = 0; by < 4; ++by) {
    for (int bx = 0; bx < 5; ++bx) {
      const float a = img.At(bx * 8, by * 8, "A");
      EXPECT_TRUE(a == 1.0f || a == 0.0f);
      for (int y = by * 8; y < by * 8 + 8; ++y)
        for (int x = bx * 8; x < bx * 8 + 8; ++x) ASSERT_EQ(img.At(x, y, "A"), a);
      finished += a == 1.0f ? 1 : 0;
    }
  }
  EXPECT_EQ(finished, delivered);
}

TEST(Display, BlocksDeliveredFromSeveralThreadsAllReachEveryFile) {
  // Four threads hand over the 40 buckets of a 64 x 40 frame at once, each
  // bucket a value of its own: a block that arrives while another thread
  // writes is queued for it, and none is lost or written twice.
  const ScopedDir scoped("threads");
  const fs::path& dir = scoped.path;
  hider::FrameOptions opt = AovOptions();
  opt.aovs.clear();
  opt.xResolution = 64;
  opt.yResolution = 40;
  opt.bucketSize = 8;
  std::vector<hider::DisplaySpec> displays(3);
  displays[0] = {(dir / "out.exr").string(), "openexr", "rgba", true};
  displays[1] = {(dir / "out.tif").string(), "tiff", "rgba"};
  displays[2] = {(dir / "out.png").string(), "png", "rgba"};
  hider::Hider h(opt, displays);
  h.Open();
  const hider::Frame& frame = h.GetFrame();
  const int buckets = frame.BucketsX() * frame.BucketsY();
  ASSERT_EQ(buckets, 40);
  // Four 8-bit codes apart; the 8-bit files are dithered by up to one code.
  auto value = [](int bucket) { return float(bucket + 1) / 64.0f; };
  std::atomic<int> nextBucket{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&] {
      for (int b = nextBucket++; b < buckets; b = nextBucket++)
        h.Write(BlockOf(frame, b, [&](int, int, int c) {
          return c == hider::kChanR ? value(b) : c == hider::kChanA ? 1.0f : 0.0f;
        }));
    });
  for (std::thread& t : threads) t.join();
  h.Close();
  for (const hider::DisplaySpec& d : displays) {
    const ReadImage img = Read(d.name);
    ASSERT_EQ(img.spec.width, 64) << d.name;
    ASSERT_EQ(img.spec.height, 40) << d.name;
    for (int y = 0; y < 40; ++y)
      for (int x = 0; x < 64; ++x) {
        const int bucket = (y / 8) * frame.BucketsX() + x / 8;
        ASSERT_NEAR(img.At(x, y, "R"), value(bucket), 1.01f / 255.0f) << d.name << " at " << x << "," << y;
        ASSERT_EQ(img.At(x, y, "A"), 1.0f) << d.name << " at " << x << "," << y;
      }
  }
}

TEST(Display, AbandonedWriteLeavesNoFileUnderTheFinalName) {
  const ScopedDir scoped("abandon");
  const fs::path& dir = scoped.path;
  hider::FrameOptions opt = AovOptions();
  opt.aovs.clear();
  const float white[3] = {1, 1, 1}, one[3] = {1, 1, 1};
  auto plane = hidertest::Rectangle(-4, -4, 44, 36, 1.0f, 4, 4, white, one);
  const hider::ShadedGrid grid = plane.View();
  for (const char* type : {"openexr", "tiff", "png"}) {
    const std::string path = (dir / (std::string("out.") + type)).string();
    {
      hider::Hider h(opt, {{path, type, "rgba"}});
      h.Open();
      hider::Bucket b(h.GetFrame());
      b.Reset(0, 0);
      b.Insert(grid);
      h.Deliver(b);
      EXPECT_FALSE(fs::exists(path)) << type << ": final name exists before Close";
      h.Abort();
    }
    EXPECT_TRUE(Entries(dir).empty()) << type;
    // An exception thrown while filling a bucket also abandons the output.
    {
      hider::Hider h(opt, {{path, type, "rgba"}});
      EXPECT_THROW(h.Render([&](hider::Bucket&) { throw std::runtime_error("pipeline failed"); }),
                   std::runtime_error);
    }
    EXPECT_TRUE(Entries(dir).empty()) << type;
    // A Hider destroyed while open (say by an exception) leaves nothing either.
    {
      hider::Hider h(opt, {{path, type, "rgba"}});
      h.Open();
    }
    EXPECT_TRUE(Entries(dir).empty()) << type;
  }
  // A display in a directory that does not exist fails at Open, cleanly.
  hider::Hider bad(opt, {{(dir / "missing" / "x.exr").string(), "openexr", "rgba"}});
  EXPECT_THROW(bad.Open(), std::runtime_error);
  EXPECT_TRUE(Entries(dir).empty());
}

TEST(Display, UnknownTypeOrModeIsRejected) {
  hider::FrameOptions opt = AovOptions();
  EXPECT_THROW(hider::Hider(opt, {{"x.exr", "nosuchdriver", "rgba"}}), std::invalid_argument);
  EXPECT_THROW(hider::Hider(opt, {{"x.exr", "openexr", "rgba,notanaov"}}), std::invalid_argument);
  opt.filter.name = "nosuchfilter";
  EXPECT_THROW(hider::Hider(opt, {}), std::invalid_argument);
}

TEST(Display, TiffAndPngAreQuantizedWithExposure) {
  const ScopedDir scoped("ldr");
  const fs::path& dir = scoped.path;
  hider::FrameOptions opt = AovOptions();
  opt.aovs.clear();
  opt.filter = {"box", 1.0f, 1.0f};  // keeps the constant exact
  opt.gain = 2.0f;
  opt.gamma = 2.0f;
  // Colour 0.125 -> exposed (2 * 0.125)^(1/2) = 0.5 -> 8-bit 128, 16-bit 32768.
  const float colour[3] = {0.125f, 0.125f, 0.125f}, one[3] = {1, 1, 1};
  auto plane = hidertest::Rectangle(-4, -4, 44, 36, 1.0f, 4, 4, colour, one);
  const hider::ShadedGrid grid = plane.View();
  hider::DisplaySpec tiff{(dir / "a.tif").string(), "tiff", "rgba"};
  tiff.colorQuantize = {255, 0, 255, 0.0f};
  hider::DisplaySpec tiff16{(dir / "b.tif").string(), "file", "rgb"};
  tiff16.colorQuantize = {65535, 0, 65535, 0.0f};
  hider::DisplaySpec png{(dir / "c.png").string(), "png", "rgba"};
  png.colorQuantize = {255, 0, 255, 0.5f};
  hider::DisplaySpec fb{(dir / "view").string(), "framebuffer", "rgb"};
  fb.colorQuantize = {255, 0, 255, 0.0f};
  hider::DisplaySpec floatTiff{(dir / "d.tif").string(), "tiff", "rgbaz"};
  floatTiff.colorQuantize = {0, 0, 0, 0.0f};
  {
    hider::Hider h(opt, {tiff, tiff16, png, fb, floatTiff});
    testing::internal::CaptureStdout();
    h.Render([&](hider::Bucket& b) { b.Insert(grid); });
    const std::string out = testing::internal::GetCapturedStdout();
    EXPECT_NE(out.find((dir / "view.png").string()), std::string::npos) << out;
  }
  EXPECT_EQ(Entries(dir), (std::vector<std::string>{"a.tif", "b.tif", "c.png", "d.tif", "view.png"}));
  auto readCodes = [](const std::string& path, OIIO::TypeDesc type, OIIO::ImageSpec* spec) {
    auto in = OIIO::ImageInput::open(path);
    EXPECT_TRUE(in);
    *spec = in->spec();
    std::vector<unsigned short> codes(std::size_t(spec->width * spec->height * spec->nchannels));
    if (type == OIIO::TypeDesc::UINT8) {
      std::vector<unsigned char> bytes(codes.size());
      in->read_image(0, 0, 0, spec->nchannels, type, bytes.data());
      std::copy(bytes.begin(), bytes.end(), codes.begin());
    } else {
      in->read_image(0, 0, 0, spec->nchannels, type, codes.data());
    }
    return codes;
  };
  OIIO::ImageSpec spec;
  auto a = readCodes(tiff.name, OIIO::TypeDesc::UINT8, &spec);
  EXPECT_EQ(spec.format, OIIO::TypeDesc::UINT8);
  EXPECT_EQ(spec.nchannels, 4);
  for (std::size_t i = 0; i < a.size(); i += 4) {
    ASSERT_EQ(a[i], 128);
    ASSERT_EQ(a[i + 3], 255);
  }
  auto b = readCodes(tiff16.name, OIIO::TypeDesc::UINT16, &spec);
  EXPECT_EQ(spec.format, OIIO::TypeDesc::UINT16);
  for (unsigned short v : b) ASSERT_EQ(v, 32768);
  auto c = readCodes(png.name, OIIO::TypeDesc::UINT8, &spec);
  double sum = 0;
  for (std::size_t i = 0; i < c.size(); i += 4) {
    // 127.5 + dither in [-0.5, 0.5) rounds to 127 or 128.
    ASSERT_TRUE(c[i] == 127 || c[i] == 128) << c[i];
    sum += c[i];
  }
  EXPECT_NEAR(sum / double(c.size() / 4), 127.5, 0.1);
  auto v = readCodes(fb.name + ".png", OIIO::TypeDesc::UINT8, &spec);
  EXPECT_EQ(spec.nchannels, 3);
  for (unsigned short code : v) ASSERT_EQ(code, 128);
  const ReadImage d = Read(floatTiff.name);
  EXPECT_EQ(d.spec.format, OIIO::TypeDesc::FLOAT);
  EXPECT_EQ(d.spec.nchannels, 5);
  EXPECT_NEAR(d.At(5, 5, "R"), 0.5f, 1e-6f);
  // TIFF keeps no channel names: depth is the fifth channel.
  EXPECT_EQ(d.pixels[(5 * std::size_t(d.spec.width) + 5) * 5 + 4], 1.0f);
}

}  // namespace

namespace {

// The TIFF and PNG displays (libtiff, libpng) keep the crop window's origin
// and the full size as OpenImageIO reads them back: TIFF both, PNG the
// origin only (PNG has no full size).
TEST(Display, TiffAndPngKeepTheCropOriginForOpenImageIO) {
  const ScopedDir scoped("ldr_crop");
  const fs::path& dir = scoped.path;
  AovScene scene;
  hider::FrameOptions opt = AovOptions();
  opt.aovs.clear();
  opt.cropXMin = 0.3f;
  opt.cropXMax = 0.8f;
  opt.cropYMin = 0.2f;
  opt.cropYMax = 0.9f;
  const hider::PixelRect crop = hider::CropWindowPixels(40, 32, 0.3f, 0.8f, 0.2f, 0.9f);
  ASSERT_GT(crop.x0, 0);
  ASSERT_GT(crop.y0, 0);
  hider::DisplaySpec tiff{(dir / "crop.tif").string(), "tiff", "rgba"};
  tiff.colorQuantize = {0, 0, 0, 0.0f};
  hider::DisplaySpec tiff16{(dir / "crop16.tif").string(), "tiff", "rgb"};
  tiff16.colorQuantize = {65535, 0, 65535, 0.0f};
  hider::DisplaySpec png{(dir / "crop.png").string(), "png", "rgba"};
  png.colorQuantize = {255, 0, 255, 0.0f};
  {
    hider::Hider h(opt, {tiff, tiff16, png});
    const hider::ShadedGrid grid = scene.plane.View();
    h.Render([&](hider::Bucket& b) { b.Insert(grid); });
  }
  hider::FrameOptions fullOpt = opt;
  fullOpt.cropXMin = fullOpt.cropYMin = 0.0f;
  fullOpt.cropXMax = fullOpt.cropYMax = 1.0f;
  const hider::Frame full(fullOpt);
  const auto expected = hidertest::RenderImage(full, {scene.plane.View()});
  for (const std::string& path : {tiff.name, tiff16.name}) {
    const ReadImage img = Read(path);
    EXPECT_EQ(img.spec.x, crop.x0) << path;
    EXPECT_EQ(img.spec.y, crop.y0) << path;
    EXPECT_EQ(img.spec.width, crop.Width()) << path;
    EXPECT_EQ(img.spec.height, crop.Height()) << path;
    EXPECT_EQ(img.spec.full_x, 0) << path;
    EXPECT_EQ(img.spec.full_y, 0) << path;
    EXPECT_EQ(img.spec.full_width, 40) << path;
    EXPECT_EQ(img.spec.full_height, 32) << path;
  }
  const ReadImage f = Read(tiff.name);
  EXPECT_EQ(f.spec.format, OIIO::TypeDesc::FLOAT);
  EXPECT_EQ(f.spec.alpha_channel, 3);
  EXPECT_EQ(f.spec.get_int_attribute("oiio:UnassociatedAlpha", 0), 0);
  const ReadImage s = Read(tiff16.name);
  EXPECT_EQ(s.spec.format, OIIO::TypeDesc::UINT16);
  for (int y = crop.y0; y < crop.y1; ++y)
    for (int x = crop.x0; x < crop.x1; ++x) {
      const float r = hidertest::PixelOf(full, expected, x, y, hider::kChanR);
      ASSERT_EQ(f.At(x, y, "R"), r) << x << "," << y;
      const float code = std::floor(std::clamp(r, 0.0f, 1.0f) * 65535.0f + 0.5f);
      ASSERT_EQ(std::lround(s.At(x, y, "R") * 65535.0f), long(code)) << x << "," << y;
    }
  const ReadImage p = Read(png.name);
  EXPECT_EQ(p.spec.x, crop.x0);
  EXPECT_EQ(p.spec.y, crop.y0);
  EXPECT_EQ(p.spec.width, crop.Width());
  EXPECT_EQ(p.spec.height, crop.Height());
  EXPECT_EQ(p.spec.format, OIIO::TypeDesc::UINT8);
}

// A depth map ("zfile") is one float channel of camera-space depth that
// OpenImageIO reads with its two matrices; a float PNG is written 8-bit.
TEST(Display, DepthMapHoldsItsMatricesAndFloatPngIsEightBit) {
  const ScopedDir scoped("zfile");
  const fs::path& dir = scoped.path;
  hider::FrameOptions opt = AovOptions();
  opt.aovs.clear();
  opt.filter = {"box", 1.0f, 1.0f};
  const float colour[3] = {0.25f, 0.5f, 2.0f}, one[3] = {1, 1, 1};
  auto plane = hidertest::Rectangle(-4, -4, 44, 36, 3.0f, 4, 4, colour, one);
  const hider::ShadedGrid grid = plane.View();
  hider::DisplaySpec z{(dir / "depth.z").string(), "zfile", "rgba"};
  for (int i = 0; i < 16; ++i) {
    z.worldToCamera[std::size_t(i)] = float(i) + 0.5f;
    z.worldToScreen[std::size_t(i)] = -float(i) * 0.25f;
  }
  hider::DisplaySpec png{(dir / "float.png").string(), "png", "rgb"};
  png.colorQuantize = {0, 0, 0, 0.0f};
  {
    hider::Hider h(opt, {z, png});
    h.Render([&](hider::Bucket& b) { b.Insert(grid); });
  }
  auto in = OIIO::ImageInput::open(z.name);
  ASSERT_TRUE(in) << OIIO::geterror();
  const OIIO::ImageSpec& spec = in->spec();
  EXPECT_EQ(spec.nchannels, 1);
  EXPECT_EQ(spec.format, OIIO::TypeDesc::FLOAT);
  for (const char* name : {"worldtocamera", "worldtoscreen"}) {
    const OIIO::ParamValue* m = spec.find_attribute(name, OIIO::TypeMatrix);
    ASSERT_TRUE(m) << name;
    const float* v = static_cast<const float*>(m->data());
    for (int i = 0; i < 16; ++i)
      EXPECT_EQ(v[i], std::string(name) == "worldtocamera" ? z.worldToCamera[std::size_t(i)]
                                                             : z.worldToScreen[std::size_t(i)])
          << name << " " << i;
  }
  in->close();
  const ReadImage d = Read(z.name);
  EXPECT_EQ(d.pixels[(5 * std::size_t(d.spec.width) + 5)], 3.0f);
  const ReadImage p = Read(png.name);
  EXPECT_EQ(p.spec.format, OIIO::TypeDesc::UINT8);
  // 0.25 -> 64 (63.75 rounded), 0.5 -> 128, 2 clamped -> 255.
  EXPECT_EQ(std::lround(p.At(5, 5, "R") * 255.0f), 64);
  EXPECT_EQ(std::lround(p.At(5, 5, "G") * 255.0f), 128);
  EXPECT_EQ(std::lround(p.At(5, 5, "B") * 255.0f), 255);
}

}  // namespace

namespace {

// The TIFF display writes each 32-row strip as soon as all its pixels are
// in, whatever order the buckets come in: buckets delivered last to first
// into a 48x100 crop of a 64x120 image (four strips, the last short) give
// back every pixel exactly (float) and its code (16-bit), and the strips
// are on disk before Close (the partial file grows). A strip a bucket never
// reached is written at Close, black.
TEST(Display, TiffStripsAreWrittenAsTheyFillInAnyBucketOrder) {
  const ScopedDir scoped("tiff_strips");
  const fs::path& dir = scoped.path;
  hider::FrameOptions opt;
  opt.xResolution = 64;
  opt.yResolution = 120;
  opt.cropXMin = 0.125f;
  opt.cropXMax = 0.875f;
  opt.cropYMin = 1.0f / 12.0f;
  opt.cropYMax = 1.0f;
  opt.bucketSize = 16;
  const hider::Frame frame(opt);
  const hider::PixelRect crop = frame.CropPixels();
  ASSERT_EQ(crop.Width(), 48);
  ASSERT_EQ(crop.Height(), 110);
  auto value = [](int x, int y, int c) { return 0.001f * float(x) + 0.01f * float(y % 50) + 0.1f * float(c); };
  for (const bool leaveOneOut : {false, true}) {
    SCOPED_TRACE(leaveOneOut ? "one bucket missing" : "every bucket");
    hider::DisplaySpec f{(dir / "f.tif").string(), "tiff", "rgba"};
    f.colorQuantize = {0, 0, 0, 0.0f};
    hider::DisplaySpec s{(dir / "s.tif").string(), "tiff", "rgba"};
    s.colorQuantize = {65535, 0, 65535, 0.0f};
    auto floatDisplay = hider::CreateDisplay(f), shortDisplay = hider::CreateDisplay(s);
    floatDisplay->Open(frame);
    shortDisplay->Open(frame);
    std::uintmax_t sizeBefore = 0;
    for (const auto& e : fs::directory_iterator(dir)) sizeBefore += fs::file_size(e.path());
    const int count = frame.BucketsX() * frame.BucketsY();
    const int missing = leaveOneOut ? 0 : -1;  // bucket 0: the first strip's
    for (int k = count - 1; k >= 0; --k) {
      if (k == missing) continue;
      const hider::PixelBlock block = BlockOf(frame, k, value);
      floatDisplay->WriteBucket(block);
      shortDisplay->WriteBucket(block);
    }
    std::uintmax_t sizeAfter = 0;
    for (const auto& e : fs::directory_iterator(dir)) sizeAfter += fs::file_size(e.path());
    EXPECT_GT(sizeAfter, sizeBefore + 4000u) << "no strip was written before Close";
    floatDisplay->Close();
    shortDisplay->Close();
    const ReadImage a = Read(f.name), b = Read(s.name);
    ASSERT_EQ(a.spec.width, 48);
    ASSERT_EQ(a.spec.height, 110);
    const hider::PixelRect gone = frame.BucketPixels(0, 0);
    for (int y = crop.y0; y < crop.y1; ++y)
      for (int x = crop.x0; x < crop.x1; ++x)
        for (int c = 0; c < 4; ++c) {
          const bool black = leaveOneOut && x >= gone.x0 && x < gone.x1 && y >= gone.y0 && y < gone.y1;
          const float v = black ? 0.0f : value(x, y, c);
          const char* name[4] = {"R", "G", "B", "A"};
          ASSERT_EQ(a.At(x, y, name[c]), v) << x << "," << y << "," << c;
          // Quantize's code (RI 3.2 4.1.4): round(one * v), clamped, in double.
          const long code = std::lround(std::clamp(std::floor(65535.0 * double(v) + 0.5), 0.0, 65535.0));
          ASSERT_EQ(std::lround(b.At(x, y, name[c]) * 65535.0f), code) << x << "," << y << "," << c;
        }
    fs::remove(f.name);
    fs::remove(s.name);
  }
}

// A TIFF display takes buckets from several threads at once
// (ConcurrentWrites): each compresses the strips its buckets complete, in
// parallel. Eight threads hand over the 32 buckets of a 128 x 256 float
// image (eight strips) at once, and every pixel reads back exactly, as it
// does from the same buckets written one at a time.
TEST(Display, TiffStripsCompressInParallelFromSeveralThreads) {
  const ScopedDir scoped("tiff_parallel");
  const fs::path& dir = scoped.path;
  hider::FrameOptions opt;
  opt.xResolution = 128;
  opt.yResolution = 256;
  opt.bucketSize = 32;
  const hider::Frame frame(opt);
  const int buckets = frame.BucketsX() * frame.BucketsY();
  ASSERT_EQ(buckets, 32);
  auto value = [](int x, int y, int c) { return 0.001f * float(x) + 0.003f * float(y) + 0.25f * float(c); };
  hider::DisplaySpec many{(dir / "many.tif").string(), "tiff", "rgba"};
  many.colorQuantize = {0, 0, 0, 0.0f};
  hider::DisplaySpec one{(dir / "one.tif").string(), "tiff", "rgba"};
  one.colorQuantize = {0, 0, 0, 0.0f};
  auto parallel = hider::CreateDisplay(many), serial = hider::CreateDisplay(one);
  EXPECT_TRUE(parallel->ConcurrentWrites());
  parallel->Open(frame);
  serial->Open(frame);
  std::atomic<int> next{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 8; ++t)
    threads.emplace_back([&] {
      for (int b = next++; b < buckets; b = next++) parallel->WriteBucket(BlockOf(frame, b, value));
    });
  for (int b = 0; b < buckets; ++b) serial->WriteBucket(BlockOf(frame, b, value));
  for (std::thread& t : threads) t.join();
  parallel->Close();
  serial->Close();
  const ReadImage a = Read(many.name), b = Read(one.name);
  ASSERT_EQ(a.spec.width, 128);
  ASSERT_EQ(a.spec.height, 256);
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  const char* name[4] = {"R", "G", "B", "A"};
  for (int y = 0; y < 256; ++y)
    for (int x = 0; x < 128; ++x)
      for (int c = 0; c < 4; ++c) {
        ASSERT_EQ(a.At(x, y, name[c]), value(x, y, c)) << x << "," << y << "," << c;
        ASSERT_EQ(b.At(x, y, name[c]), value(x, y, c)) << x << "," << y << "," << c;
      }
}

// A TiffWriter reuses its strip encoders: one encodes strip after strip,
// each time rewriting its one-strip file in memory, in place when the new
// strip compresses to no more than the last and at the end when to more.
// Strips of zeros (a few bytes) and of noise (about their raw size), in
// both orders, and a short last strip (70 rows: 32, 32 and 6) read back
// exactly.
TEST(Display, TiffStripEncodersAreReusedWhateverTheStripsCompressTo) {
  const ScopedDir scoped("tiff_encoders");
  const int width = 40, height = 70, channels = 4;
  auto noise = [](int x, int y, int c) {
    return hider::UnitFloat(hider::HashPixel(x, y, std::uint32_t(c), 7)) * 1000.0f - 500.0f;
  };
  for (int order = 0; order < 2; ++order) {
    // order 0: zeros, then noise; order 1: noise, then zeros.
    auto value = [&](int x, int y, int c) {
      const bool noisy = (y / hider::TiffWriter::kRowsPerStrip == 1) == (order == 0);
      return noisy ? noise(x, y, c) : 0.0f;
    };
    hider::ImageFile header;
    header.width = header.fullWidth = width;
    header.height = header.fullHeight = height;
    header.channels = channels;
    header.alphaChannel = 3;
    const std::string path = (scoped.path / ("order" + std::to_string(order) + ".tif")).string();
    hider::TiffWriter writer;
    std::string error;
    ASSERT_TRUE(writer.Open(path, header, &error)) << error;
    ASSERT_EQ(writer.Strips(), 3);
    ASSERT_EQ(writer.RowsOf(2), 6);
    std::vector<std::vector<unsigned char>> encoded(3);
    // Strip 0, then 1 (the same encoder: both 32 rows), then the short one.
    for (int s = 0; s < 3; ++s) {
      std::vector<float> rows;
      for (int y = s * 32; y < s * 32 + writer.RowsOf(s); ++y)
        for (int x = 0; x < width; ++x)
          for (int c = 0; c < channels; ++c) rows.push_back(value(x, y, c));
      ASSERT_TRUE(writer.EncodeStrip(s, rows.data(), &encoded[std::size_t(s)], &error)) << error;
    }
    const std::size_t zeros = encoded[order == 0 ? 0 : 1].size(), noisy = encoded[order == 0 ? 1 : 0].size();
    EXPECT_LT(zeros * 10, noisy);  // the two paths of a rewrite were both taken
    for (int s = 2; s >= 0; --s) ASSERT_TRUE(writer.WriteEncoded(s, encoded[std::size_t(s)], &error)) << error;
    ASSERT_TRUE(writer.Close(&error)) << error;
    const ReadImage image = Read(path);
    ASSERT_EQ(image.spec.width, width);
    ASSERT_EQ(image.spec.height, height);
    const char* name[4] = {"R", "G", "B", "A"};
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x)
        for (int c = 0; c < channels; ++c)
          ASSERT_EQ(image.At(x, y, name[c]), value(x, y, c)) << order << ": " << x << "," << y << "," << c;
  }
}

}  // namespace
