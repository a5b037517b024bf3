// Tiles of a render (a crop window each, as a farm renders a frame) hold
// exactly the pixels of the whole render: the same samples, the same
// filter footprint at their borders, the same dicing. Checked bit for bit
// on scenes/default.rib (patches, quadrics, a true displacement, four
// lights) for three pixel filters and 1x1, 2x2 and 3x2 tilings, and the
// tiles' pixel rectangles partition the image.

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "hider/frame.h"
#include "render_rib.h"

namespace {

using pipelinetest::RenderedImage;
using pipelinetest::RenderOptions;

constexpr int kWidth = 200, kHeight = 150;

// A scene of the repository with its shader path made absolute, no display,
// and, where given, another resolution, pixel filter and bucket size.
std::string Scene(const std::string& file, const std::string& filter, int width, int height, int bucket = 0) {
  std::ifstream in(std::string(REYES_SOURCE_DIR) + "/" + file);
  std::ostringstream out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("Display ", 0) == 0) continue;
    if (line.rfind("Option \"searchpath\"", 0) == 0) {
      out << "Option \"searchpath\" \"shader\" [\"" << REYES_SOURCE_DIR << "/scenes/gallery/shaders:&\"]\n";
      continue;
    }
    if (line.rfind("Format ", 0) == 0) {
      line = "Format " + std::to_string(width) + " " + std::to_string(height) + " 1";
      if (bucket > 0) line += "\nOption \"limits\" \"bucketsize\" [" + std::to_string(bucket) + " " + std::to_string(bucket) + "]";
    }
    if (line.rfind("PixelFilter ", 0) == 0 && !filter.empty()) line = "PixelFilter " + filter;
    out << line << "\n";
  }
  return out.str();
}

// scenes/default.rib, smaller, with the given pixel filter.
std::string Scene(const std::string& filter) { return Scene("scenes/default.rib", filter, kWidth, kHeight); }

// The pixels of a and b in the rectangle r that differ in any bit.
int Differing(const RenderedImage& a, const RenderedImage& b, const hider::PixelRect& r, int width) {
  int differ = 0;
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x) {
      const size_t k = size_t(y) * size_t(width) + size_t(x);
      if (std::memcmp(&a.rgba[k * 4], &b.rgba[k * 4], 4 * sizeof(float)) != 0 ||
          std::memcmp(&a.depth[k], &b.depth[k], sizeof(float)) != 0)
        ++differ;
    }
  return differ;
}

// Renders rib (w x h) as C x R tiles and expects each tile to hold the
// pixels of `whole` bit for bit, and the tiles to partition the image.
void ExpectTilesMatch(const std::string& rib, const RenderedImage& whole, int w, int h, int columns, int rows,
                      const std::string& label) {
  ASSERT_EQ(whole.width, w);
  std::vector<int> covered(size_t(w) * size_t(h), 0);
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i) {
      RenderOptions how;
      how.overrideCrop = true;
      const float window[4] = {float(i) / float(columns), float(i + 1) / float(columns), float(j) / float(rows),
                               float(j + 1) / float(rows)};
      for (int k = 0; k < 4; ++k) how.cropWindow[k] = window[k];
      const RenderedImage tile = pipelinetest::RenderClean(rib, how);
      const hider::PixelRect r = hider::CropWindowPixels(w, h, window[0], window[1], window[2], window[3]);
      ASSERT_FALSE(r.Empty());
      for (int y = r.y0; y < r.y1; ++y)
        for (int x = r.x0; x < r.x1; ++x) ++covered[size_t(y) * size_t(w) + size_t(x)];
      EXPECT_EQ(Differing(tile, whole, r, w), 0)
          << label << ", tile " << i << "," << j << " of " << columns << "x" << rows;
    }
  for (int c : covered) ASSERT_EQ(c, 1) << "the tiles do not partition the image";
}

void ExpectTilesMatchTheWhole(const std::string& filter, int columns, int rows) {
  const std::string rib = Scene(filter);
  ExpectTilesMatch(rib, pipelinetest::RenderClean(rib), kWidth, kHeight, columns, rows, filter);
}

// Scene `file` at w x h (bucket size `bucket`, 0: the default) in C x R
// tiles against its whole render.
void ExpectSceneTilesMatchTheWhole(const std::string& file, int w, int h, int bucket, int columns, int rows) {
  const std::string rib = Scene(file, "", w, h, bucket);
  ExpectTilesMatch(rib, pipelinetest::RenderClean(rib), w, h, columns, rows, file);
}

TEST(Tiles, BoxFilterTilesAreTheWholeRenderBitForBit) { ExpectTilesMatchTheWhole("\"box\" 1 1", 3, 2); }

TEST(Tiles, GaussianFilterTilesAreTheWholeRenderBitForBit) {
  ExpectTilesMatchTheWhole("\"gaussian\" 2 2", 1, 1);
  ExpectTilesMatchTheWhole("\"gaussian\" 2 2", 2, 2);
  ExpectTilesMatchTheWhole("\"gaussian\" 2 2", 3, 2);
}

TEST(Tiles, CatmullRomFilterTilesAreTheWholeRenderBitForBit) {
  ExpectTilesMatchTheWhole("\"catmull-rom\" 3 3", 3, 2);
}

// The teapot's 32 patches meet along seams where two grids give a sample
// exactly the same depth; which one wins used to follow the order the grids
// reached the bucket, which the bucket size and the crop change (4 pixels
// differed by 1.6e-6 at 640x480 between 16 and 32 pixel buckets). The tie
// now follows the points' values: every bucket size and tile agrees.
TEST(Tiles, SeamTiesDoNotDependOnBucketSizeOrTiles) {
  const int w = 640, h = 480;
  const RenderedImage b32 = pipelinetest::RenderClean(Scene("scenes/bench/teapot.rib", "", w, h, 32));
  const RenderedImage b16 = pipelinetest::RenderClean(Scene("scenes/bench/teapot.rib", "", w, h, 16));
  ASSERT_EQ(b32.width, w);
  EXPECT_EQ(Differing(b16, b32, {0, 0, w, h}, w), 0);
  ExpectTilesMatch(Scene("scenes/bench/teapot.rib", "", w, h), b32, w, h, 2, 1, "teapot");
}

// Curves: long hairs are halved along their length by the buckets they
// span, counted in the whole image's bucket grid, so a tile cuts them as
// the whole render does (16-pixel buckets: most hairs span several).
TEST(Tiles, CurvesTilesAreTheWholeRenderBitForBit) {
  ExpectSceneTilesMatchTheWhole("scenes/hair.rib", 320, 240, 16, 3, 2);
}

// Motion blur (a moving sphere, a turning bar, deformation): the
// per-sample path's times and bins are the same in a tile.
TEST(Tiles, MotionBlurTilesAreTheWholeRenderBitForBit) {
  ExpectSceneTilesMatchTheWhole("scenes/bench/motion.rib", 160, 120, 0, 2, 2);
}

}  // namespace
