// OpenImageIO is loaded only when a render needs it (oiio/loader.h): a
// render that writes OpenEXR and reads no map leaves it unmapped; the first
// texture lookup of a map file loads it, and the lookup returns the map's
// texels. This binary links no OpenImageIO of its own, and everything runs
// in one test because loading cannot be undone within a process.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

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
