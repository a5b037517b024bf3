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

// scenes/default.rib, smaller, with its shader path made absolute, no
// display, and the given pixel filter.
std::string Scene(const std::string& filter) {
  std::ifstream in(std::string(REYES_SOURCE_DIR) + "/scenes/default.rib");
  std::ostringstream out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("Display ", 0) == 0) continue;
    if (line.rfind("Option \"searchpath\"", 0) == 0) {
      out << "Option \"searchpath\" \"shader\" [\"" << REYES_SOURCE_DIR << "/scenes/gallery/shaders:&\"]\n";
      continue;
    }
    if (line.rfind("Format ", 0) == 0) line = "Format " + std::to_string(kWidth) + " " + std::to_string(kHeight) + " 1";
    if (line.rfind("PixelFilter ", 0) == 0) line = "PixelFilter " + filter;
    out << line << "\n";
  }
  return out.str();
}

void ExpectTilesMatchTheWhole(const std::string& filter, int columns, int rows) {
  const std::string rib = Scene(filter);
  const RenderedImage whole = pipelinetest::RenderClean(rib);
  ASSERT_EQ(whole.width, kWidth);
  std::vector<int> covered(size_t(kWidth) * kHeight, 0);
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i) {
      RenderOptions how;
      how.overrideCrop = true;
      const float window[4] = {float(i) / float(columns), float(i + 1) / float(columns), float(j) / float(rows),
                               float(j + 1) / float(rows)};
      for (int k = 0; k < 4; ++k) how.cropWindow[k] = window[k];
      const RenderedImage tile = pipelinetest::RenderClean(rib, how);
      const hider::PixelRect r =
          hider::CropWindowPixels(kWidth, kHeight, window[0], window[1], window[2], window[3]);
      ASSERT_FALSE(r.Empty());
      int differ = 0;
      for (int y = r.y0; y < r.y1; ++y)
        for (int x = r.x0; x < r.x1; ++x) {
          ++covered[size_t(y) * kWidth + size_t(x)];
          const size_t k = size_t(y) * kWidth + size_t(x);
          if (std::memcmp(&tile.rgba[k * 4], &whole.rgba[k * 4], 4 * sizeof(float)) != 0 ||
              std::memcmp(&tile.depth[k], &whole.depth[k], sizeof(float)) != 0)
            ++differ;
        }
      EXPECT_EQ(differ, 0) << filter << ", tile " << i << "," << j << " of " << columns << "x" << rows;
    }
  for (int c : covered) ASSERT_EQ(c, 1) << "the tiles do not partition the image";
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

}  // namespace
