// Extreme numbers in a scene (1e38, NaN, huge counts) are bad input: every
// count or size is bounded with a warning that names the request, and no
// finite input makes bounding, splitting or hiding run without end.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "tests/pipeline/render_rib.h"

namespace {

using pipelinetest::RenderedImage;

TEST(ExtremeNumbers, OptionsAndShadingRateAreBoundedWithAWarningAtTheirLine) {
  // PixelSamples 1e38 crashed the renderer; a filter 1000 pixels wide ran
  // for minutes on a 64 x 48 image.
  const std::string rib =
      "Format 8 8 1\n"
      "PixelSamples 1e38 1e38\n"
      "PixelFilter \"box\" 1e38 1e38\n"
      "Option \"limits\" \"bucketsize\" [1000000000 1000000000]\n"
      "Option \"limits\" \"gridsize\" [2000000000]\n"
      "Projection \"perspective\" \"fov\" [40]\n"
      "WorldBegin\nShadingRate 1e-38\nSurface \"constant\"\nTranslate 0 0 5\nSphere 1 -1 1 360\nWorldEnd\n";
  const RenderedImage image = pipelinetest::Render(rib);
  EXPECT_EQ(image.errors, 0) << image.FirstLine();
  EXPECT_EQ(image.renders, 1);
  EXPECT_EQ(image.Mentions("test.rib:2: warning: PixelSamples 1e+38 is out of range; using 64"), 2);
  EXPECT_EQ(image.Mentions("test.rib:3: warning: PixelFilter width 1e+38 is out of range; using 16"), 2);
  EXPECT_EQ(image.Mentions("test.rib:4: warning: Option \"limits\" \"bucketsize\" 1e+09 is out of range; using 1024"),
            2);
  EXPECT_EQ(image.Mentions("test.rib:5: warning: Option \"limits\" \"gridsize\" 2e+09 is out of range"), 1);
  EXPECT_EQ(image.Mentions("test.rib:8: warning: ShadingRate 1e-38 is out of range; using 0.00390625"), 1);
  // The sphere (radius 1 at depth 5, fov 40: 1.37 pixels across 8) is there.
  EXPECT_GT(image.AlphaSum(), 0.5);
  // A root dices at most 64 images' worth of micropolygons at its shading rate.
  EXPECT_LE(image.stats.micropolygons, uint64_t(64 * 8 * 8 * 256) * 2);
}

TEST(ExtremeNumbers, AHugeDisplacementBoundEndsEyeSplittingWithinItsBudget) {
  // A bound of 1e38 keeps every part spanning the eye plane whatever the
  // halving: splitting stops at its budget and the sphere still renders.
  const std::string rib =
      "Format 32 32 1\nPixelSamples 2 2\nPixelFilter \"box\" 1 1\nProjection \"perspective\" \"fov\" [40]\n"
      "WorldBegin\nSurface \"constant\"\nAttribute \"displacementbound\" \"sphere\" [1e38]\n"
      "Translate 0 0 5\nSphere 1 -1 1 360\nWorldEnd\n";
  const RenderedImage image = pipelinetest::Render(rib);
  EXPECT_EQ(image.errors, 0) << image.FirstLine();
  EXPECT_LE(image.stats.eyeSplits, 1024u);
  // The silhouette: radius tan(asin(1/5)) / tan(20 degrees) * 16 pixels.
  const double radius = std::tan(std::asin(0.2)) / std::tan(20.0 * M_PI / 180.0) * 16.0;
  auto inside = [&](double x, double y) { return std::hypot(x - 16.0, y - 16.0) < radius; };
  EXPECT_EQ(pipelinetest::HolesInside(image, 1.0, inside), 0);
  EXPECT_EQ(pipelinetest::SpillsOutside(image, 1.0, inside), 0);
}

/// The example bicubic patch (scenes/bench_displaced_patch.rib) with one
/// control point moved to z = 99999999999: it rendered for more than 100 s.
std::string SpikedPatch(int width, int height) {
  return "Format " + std::to_string(width) + " " + std::to_string(height) +
         " 1\nPixelSamples 2 2\nShadingRate 1\nProjection \"perspective\" \"fov\" [45]\n"
         "Translate 0 0 4\nRotate -30 1 0 0\nWorldBegin\n"
         "Attribute \"displacementbound\" \"float sphere\" [0.1] \"string coordinatesystem\" [\"shader\"]\n"
         "Displacement \"bumpy\" \"Km\" [0.08]\nSurface \"matte\"\n"
         "Patch \"bicubic\" \"P\" [-2 -2 0.3  -0.7 -2 -0.2  0.7 -2 0.4  2 -2 0  -2 -0.7 -0.3  -0.7 -0.7 0.6  "
         "0.7 -0.7 -0.4  2 -0.7 0.2  -2 0.7 0.1  -0.7 0.7 -0.5  0.7 0.7 99999999999  2 0.7 -0.1  "
         "-2 2 0  -0.7 2 0.3  0.7 2 -0.3  2 2 0.2]\nWorldEnd\n";
}

TEST(ExtremeNumbers, AControlPointFarBehindMakesNoHugeMicropolygons) {
  // What the hider pays is the raster area of each micropolygon's bound (on
  // screen): summed over the render, it stays a small multiple of the
  // image. Under-diced pieces (their root's 8 x 8 test grid missed how the
  // surface bends on screen) were micropolygons hundreds of pixels long.
  const int w = 160, h = 120;
  const double focal = (w / 2.0) / std::tan(22.5 * M_PI / 180.0);
  double boundArea = 0.0;
  pipelinetest::RenderOptions how;
  how.onGrid = [&](const reyes::Grid& g) {
    const size_t n = size_t(g.VertexCount());
    auto raster = [&](int k, double* x, double* y) {
      const double z = g.P[2 * n + size_t(k)];
      if (!(z > 1e-4)) return false;
      *x = w / 2.0 + focal * g.P[size_t(k)] / z;
      *y = h / 2.0 - focal * g.P[n + size_t(k)] / z;
      return std::isfinite(*x + *y);
    };
    for (int j = 0; j < g.nv; ++j)
      for (int i = 0; i < g.nu; ++i) {
        double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300, x = 0.0, y = 0.0;
        bool ok = true;
        for (int k : {g.Index(i, j), g.Index(i + 1, j), g.Index(i, j + 1), g.Index(i + 1, j + 1)}) {
          ok = ok && raster(k, &x, &y);
          x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
        }
        if (!ok) continue;
        const double cw = std::min(x1, double(w)) - std::max(x0, 0.0), ch = std::min(y1, double(h)) - std::max(y0, 0.0);
        if (cw > 0.0 && ch > 0.0) boundArea += cw * ch;
      }
  };
  const RenderedImage image = pipelinetest::Render(SpikedPatch(w, h), how);
  EXPECT_EQ(image.errors, 0) << image.FirstLine();
  EXPECT_EQ(image.renders, 1);
  EXPECT_LT(boundArea, 64.0 * w * h) << boundArea / (w * h) << " images";
  EXPECT_LE(image.stats.micropolygons, uint64_t(64 * w * h) * 2);
}

TEST(ExtremeNumbers, APlanPastItsBudgetStopsHalvingWhenItsPiecesFitAGrid) {
  // The spiked patch seen orthographically (fuzz_render found it with the
  // Projection request broken, RISpec's default): the spike runs along the
  // view, and every piece near it, however small, asks for the flatness of
  // a chord 1e11 long seen side on, capped at the longest edge a measure
  // believes. Each half then asked as much as the whole, and the plan was
  // halved to its 65536 pieces (82 s under the sanitizers) to be diced at
  // its budget's scale anyway. At that scale a piece fits a grid once the
  // plan has budget / gridsize of them: the budget here is 64 images of
  // 32 x 24 micropolygons, 49152, in grids of 256, so about 192 pieces; at
  // most twice the budget over kMinUnevenSplit (64) even if every piece
  // were halved for its uneven rate.
  std::string rib = SpikedPatch(32, 24);
  const size_t at = rib.find("Projection");
  rib.replace(at, rib.find('\n', at) - at, "Projection \"orthographic\"");
  const RenderedImage image = pipelinetest::Render(rib);
  EXPECT_EQ(image.errors, 0) << image.FirstLine();
  EXPECT_EQ(image.renders, 1);
  EXPECT_LE(image.stats.splits, 2u * 49152u / 64u);
  EXPECT_GT(image.AlphaSum(), 0.0);
  EXPECT_LE(image.stats.micropolygons, uint64_t(64 * 32 * 24) * 2);
}

TEST(ExtremeNumbers, TextureLookupCountsAndWidthsAreBoundedWithAWarning) {
  // shadow() with "samples" [1e38] ran for many seconds per grid.
  const std::string dir = pipelinetest::ShaderDir(
      "extreme_lookup", {{"manysamples.sl",
                          "surface manysamples() {\n"
                          "  Ci = 1 - shadow(\"nosuchmap.shd\", P, \"samples\", 1e38, \"width\", -3, \"blur\", 1e9);\n"
                          "}\n"}});
  pipelinetest::RenderOptions how;
  how.shaderPath = dir;
  const RenderedImage image = pipelinetest::Render(
      "Format 16 16 1\nProjection \"perspective\" \"fov\" [40]\nWorldBegin\nSurface \"manysamples\"\n"
      "Translate 0 0 5\nSphere 1 -1 1 360\nWorldEnd\n",
      how);
  EXPECT_EQ(image.Mentions("texture lookup parameter \"samples\" 1e+38 is out of range [1, 1024]; using 1024"), 1);
  EXPECT_EQ(image.Mentions("texture lookup parameter \"width\" -3 is out of range [0, 1024]; using 0"), 1);
  EXPECT_EQ(image.Mentions("texture lookup parameter \"blur\" 1e+09 is out of range [0, 1]; using 1"), 1);
}

}  // namespace
