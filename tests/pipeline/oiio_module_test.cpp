// OpenImageIO is loaded only when a render needs it (oiio/loader.h): a
// render that writes OpenEXR, TIFF or PNG and reads no map leaves it
// unmapped (the TIFF and PNG it writes, read back with libtiff and libpng,
// hold the codes of the quantize formula and the crop origin); the first
// texture lookup of a map file loads it, and the lookup returns the map's
// texels. This binary links no OpenImageIO of its own, and everything runs
// in one test because loading cannot be undone within a process.

#include <gtest/gtest.h>
#include <png.h>
#include <tiffio.h>

#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "oiio/loader.h"
#include "tests/pipeline/render_rib.h"

namespace {

using pipelinetest::Render;
using pipelinetest::RenderOptions;

// Whether a file whose name contains `name` is mapped into this process.
bool Mapped(const std::string& name) {
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line))
    if (line.find(name) != std::string::npos) return true;
  return false;
}

// A binary PPM of one colour (8-bit codes), written without OpenImageIO.
void WritePpm(const std::string& path, int w, int h, const unsigned char rgb[3]) {
  std::ofstream out(path, std::ios::binary);
  out << "P6\n" << w << " " << h << "\n255\n";
  for (int i = 0; i < w * h; ++i) out.write(reinterpret_cast<const char*>(rgb), 3);
}

std::string Scene(const std::string& display, const std::string& map) {
  std::ostringstream rib;
  rib << display << "Format 16 16 1\nProjection \"orthographic\"\nPixelSamples 2 2\nWorldBegin\n"
      << "Surface \"lookup\" \"string map\" [\"" << map << "\"]\n"
      << "Translate 0 0 5\nPatch \"bilinear\" \"P\" [-2 -2 0  2 -2 0  -2 2 0  2 2 0]\nWorldEnd\n";
  return rib.str();
}

// An 8-bit TIFF read with libtiff: its codes, origin and full size.
struct TiffCodes {
  std::vector<unsigned char> codes;
  uint32_t width = 0, height = 0, fullWidth = 0, fullHeight = 0;
  uint16_t channels = 0, bits = 0, extraCount = 0, extra = 0;
  float x = -1, y = -1;
};

TiffCodes ReadTiff(const std::string& path) {
  TiffCodes t;
  TIFF* tif = TIFFOpen(path.c_str(), "r");
  EXPECT_TRUE(tif) << path;
  if (!tif) return t;
  TIFFGetField(tif, TIFFTAG_IMAGEWIDTH, &t.width);
  TIFFGetField(tif, TIFFTAG_IMAGELENGTH, &t.height);
  TIFFGetField(tif, TIFFTAG_SAMPLESPERPIXEL, &t.channels);
  TIFFGetField(tif, TIFFTAG_BITSPERSAMPLE, &t.bits);
  TIFFGetField(tif, TIFFTAG_XPOSITION, &t.x);
  TIFFGetField(tif, TIFFTAG_YPOSITION, &t.y);
  TIFFGetField(tif, TIFFTAG_PIXAR_IMAGEFULLWIDTH, &t.fullWidth);
  TIFFGetField(tif, TIFFTAG_PIXAR_IMAGEFULLLENGTH, &t.fullHeight);
  uint16_t* extra = nullptr;
  if (TIFFGetField(tif, TIFFTAG_EXTRASAMPLES, &t.extraCount, &extra) && t.extraCount) t.extra = extra[0];
  const tmsize_t row = TIFFScanlineSize(tif);
  t.codes.resize(std::size_t(row) * t.height);
  for (uint32_t y = 0; y < t.height; ++y) TIFFReadScanline(tif, t.codes.data() + std::size_t(row) * y, y);
  TIFFClose(tif);
  return t;
}

// An 8-bit PNG read with libpng: its codes and oFFs origin.
struct PngCodes {
  std::vector<unsigned char> codes;
  png_uint_32 width = 0, height = 0;
  int channels = 0, bits = 0;
  png_int_32 x = -1, y = -1;
};

PngCodes ReadPng(const std::string& path) {
  PngCodes p;
  std::FILE* file = std::fopen(path.c_str(), "rb");
  EXPECT_TRUE(file) << path;
  if (!file) return p;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    ADD_FAILURE() << path << ": libpng error";
  } else {
    png_init_io(png, file);
    png_read_info(png, info);
    p.width = png_get_image_width(png, info);
    p.height = png_get_image_height(png, info);
    p.channels = png_get_channels(png, info);
    p.bits = png_get_bit_depth(png, info);
    int unit = 0;
    png_get_oFFs(png, info, &p.x, &p.y, &unit);
    const std::size_t row = png_get_rowbytes(png, info);
    p.codes.resize(row * p.height);
    for (png_uint_32 y = 0; y < p.height; ++y) png_read_row(png, p.codes.data() + row * y, nullptr);
  }
  png_destroy_read_struct(&png, &info, nullptr);
  std::fclose(file);
  return p;
}

TEST(OiioModule, LoadedOnlyByARenderThatReadsAMap) {
  ASSERT_FALSE(reyes_oiio::IsLoaded());
  ASSERT_FALSE(Mapped("libOpenImageIO")) << "this test binary must not link OpenImageIO";

  RenderOptions how;
  how.shaderPath = pipelinetest::ShaderDir(
      "oiio_module_shaders",
      {{"lookup.sl", "surface lookup(string map = \"\") { Ci = color texture(map, s, t); Oi = 1; }\n"}});
  how.writeDisplays = true;
  const std::string dir = ::testing::TempDir();

  // An OpenEXR display and a lookup of a map that does not exist: rendered,
  // written, warned about, and OpenImageIO is still not mapped.
  const std::string exr = dir + "/oiio_module.exr";
  std::filesystem::remove(exr);
  pipelinetest::RenderedImage plain =
      Render(Scene("Display \"" + exr + "\" \"openexr\" \"rgba\"\n", dir + "/no-such-map.tx"), how);
  EXPECT_EQ(plain.errors, 0) << plain.FirstLine();
  EXPECT_EQ(plain.Mentions("cannot read texture"), 1) << plain.FirstLine();
  EXPECT_TRUE(std::filesystem::is_regular_file(exr));
  EXPECT_FALSE(reyes_oiio::IsLoaded());
  EXPECT_FALSE(Mapped("libOpenImageIO"));
  EXPECT_FALSE(Mapped("libreyes_oiio"));

  // TIFF and PNG displays (libtiff, libpng) of a constant colour in a crop
  // window: OpenImageIO is still not mapped, and the files hold the codes
  // floor(255 v + 1/2) (no dither) of the data window at its origin.
  const std::string tiff = dir + "/oiio_module.tif", png = dir + "/oiio_module.png";
  std::filesystem::remove(tiff);
  std::filesystem::remove(png);
  const std::string flat = "Display \"" + tiff + "\" \"tiff\" \"rgba\"\nDisplay \"+" + png +
                           "\" \"png\" \"rgba\"\nQuantize \"rgba\" 255 0 255 0\n"
                           "Format 16 16 1\nCropWindow 0.25 0.75 0.5 1\nProjection \"orthographic\"\n"
                           "WorldBegin\nColor [0.5 0.25 0.125]\nSurface \"constant\"\nTranslate 0 0 5\n"
                           "Patch \"bilinear\" \"P\" [-2 -2 0  2 -2 0  -2 2 0  2 2 0]\nWorldEnd\n";
  pipelinetest::RenderedImage ldr = Render(flat, how);
  EXPECT_EQ(ldr.errors, 0) << ldr.FirstLine();
  EXPECT_FALSE(reyes_oiio::IsLoaded());
  EXPECT_FALSE(Mapped("libOpenImageIO"));
  EXPECT_FALSE(Mapped("libreyes_oiio"));
  const unsigned char expected[4] = {128, 64, 32, 255};  // 127.5, 63.75, 31.875, 255 rounded
  const TiffCodes t = ReadTiff(tiff);
  EXPECT_EQ(t.width, 8u);
  EXPECT_EQ(t.height, 8u);
  EXPECT_EQ(t.channels, 4);
  EXPECT_EQ(t.bits, 8);
  EXPECT_EQ(t.x, 4.0f);
  EXPECT_EQ(t.y, 8.0f);
  EXPECT_EQ(t.fullWidth, 16u);
  EXPECT_EQ(t.fullHeight, 16u);
  EXPECT_EQ(t.extraCount, 1);
  EXPECT_EQ(t.extra, EXTRASAMPLE_ASSOCALPHA);
  ASSERT_EQ(t.codes.size(), 8u * 8u * 4u);
  for (std::size_t i = 0; i < t.codes.size(); ++i) ASSERT_EQ(t.codes[i], expected[i % 4]) << "TIFF value " << i;
  const PngCodes p = ReadPng(png);
  EXPECT_EQ(p.width, 8u);
  EXPECT_EQ(p.height, 8u);
  EXPECT_EQ(p.channels, 4);
  EXPECT_EQ(p.bits, 8);
  EXPECT_EQ(p.x, 4);
  EXPECT_EQ(p.y, 8);
  ASSERT_EQ(p.codes.size(), 8u * 8u * 4u);
  for (std::size_t i = 0; i < p.codes.size(); ++i) ASSERT_EQ(p.codes[i], expected[i % 4]) << "PNG value " << i;

  // A lookup of a map file loads the module, and the lookup reads the map:
  // a constant map gives its colour everywhere.
  const unsigned char rgb[3] = {51, 102, 204};
  const std::string map = dir + "/oiio_module_flat.ppm";
  WritePpm(map, 8, 8, rgb);
  pipelinetest::RenderedImage textured = Render(Scene("", map), how);
  EXPECT_EQ(textured.errors, 0) << textured.FirstLine();
  EXPECT_EQ(textured.Mentions("cannot read texture"), 0) << textured.FirstLine();
  ASSERT_EQ(textured.width, 16);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(textured.At(8, 8, c), rgb[c] / 255.0f, 1e-3f) << "channel " << c;
  EXPECT_TRUE(reyes_oiio::IsLoaded());
  EXPECT_TRUE(Mapped("libreyes_oiio"));
  EXPECT_TRUE(Mapped("libOpenImageIO"));
}

}  // namespace
