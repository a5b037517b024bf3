// Sub-pixel primitives and tiny shading rates: coverage stays right on
// average, and the work (micropolygons, grids) stays what the shading rate
// asks for.

#include <gtest/gtest.h>

#include <random>

#include "tests/stability/stability_util.h"

namespace {

using namespace stability;

TEST(StabilitySubpixel, TenThousandTinySpheresCoverTheirProjectedDisks) {
  // Orthographic 128 x 128: 100 x 100 cells of 1.28 px, one sphere of
  // radius 0.1 px in each at a random position (fixed seed) kept 0.1 px
  // inside its cell, so no two overlap and the covered area is the sum of
  // the disks: 10000 pi 0.01 = 314.16 px^2.
  const int size = 128, cells = 100;
  const double cellPx = double(size) / cells, radiusPx = 0.1, pxToScreen = 2.0 / size;
  std::mt19937 random(12345);
  std::uniform_real_distribution<double> within(radiusPx, cellPx - radiusPx);
  std::string rib = OrthoHeader(size) + "WorldBegin\nSurface \"constant\"\n";
  const std::string r = std::to_string(radiusPx * pxToScreen);
  for (int j = 0; j < cells; ++j)
    for (int i = 0; i < cells; ++i) {
      const double x = i * cellPx + within(random), y = j * cellPx + within(random);
      rib += "TransformBegin Translate " + std::to_string(ScreenX(x, size)) + " " + std::to_string(ScreenY(y, size)) +
             " 5 Sphere " + r + " -" + r + " " + r + " 360 TransformEnd\n";
    }
  rib += "WorldEnd\n";
  RenderedImage image = RenderRib(rib);
  ASSERT_EQ(image.errors, 0) << (image.lines.empty() ? "" : image.lines.front());
  EXPECT_EQ(image.stats.primitives, 10000u);
  const double expected = cells * cells * kPi * radiusPx * radiusPx;
  // Each disk holds 0.5 of the 16 samples a pixel on average; summed over
  // 10000 disks the count's standard deviation is about sqrt(5000) = 71 of
  // 5027 samples (1.4%) for independent samples, less for stratified ones:
  // 5% is more than three deviations.
  EXPECT_NEAR(image.AlphaSum(), expected, 0.05 * expected);
}

TEST(StabilitySubpixel, TinyShadingRateOnASmallSphereIsCorrectAndBounded) {
  // A sphere of radius 3 px (orthographic 32 x 32) at ShadingRate 0.01:
  // micropolygons 0.1 px across. No micropolygon with sides of at most
  // 0.1 px covers more than 0.01 px^2, so the two halves' projected area,
  // 2 pi r^2, takes at least 2 pi r^2 / 0.01 of them. Seen orthographically
  // no edge is longer on screen than on the surface, so micropolygons
  // 0.1 px square on the surface (4 pi r^2 / 0.01 of them) are enough: the
  // dicer, rounding each grid's counts up, stays within 1.5 times that.
  const int size = 32;
  const double radiusPx = 3.0, side = 0.1;
  const std::string r = std::to_string(radiusPx * 2.0 / size);
  // The counts below are of the whole closed sphere: occlusion culling,
  // which never dices its back half, is off.
  pipelinetest::RenderOptions how;
  how.occlusionCulling = false;
  RenderedImage image = pipelinetest::Render(OrthoHeader(size, "ShadingRate 0.01\n") + "WorldBegin\nSurface \"constant\"\n"
                               "Translate 0 0 5\nSphere " + r + " -" + r + " " + r + " 360\nWorldEnd\n", how);
  ASSERT_EQ(image.errors, 0) << (image.lines.empty() ? "" : image.lines.front());
  const double projected = 2 * kPi * radiusPx * radiusPx / (side * side);
  const double surface = 4 * kPi * radiusPx * radiusPx / (side * side);
  EXPECT_GE(double(image.stats.micropolygons), projected);
  EXPECT_LE(double(image.stats.micropolygons), 1.5 * surface);
  // Grids hold at most "gridsize" (256) micropolygons and halving keeps
  // them above a quarter of it.
  EXPECT_GE(double(image.stats.grids) * 256.0, double(image.stats.micropolygons));
  EXPECT_LE(double(image.stats.grids) * 64.0, double(image.stats.micropolygons));
  const double expected = kPi * radiusPx * radiusPx;
  EXPECT_NEAR(image.AlphaSum(), expected, 0.02 * expected);
  EXPECT_EQ(HolesInside(image, 1.0, [&](double x, double y) {
              return std::hypot(x - size / 2.0, y - size / 2.0) < radiusPx;
            }),
            0);
}

TEST(StabilitySubpixel, LongThinMicropolygonsOfAHairlineStrip) {
  // A diagonal strip 0.25 px wide and 1.6 sqrt 2 screen units (144.8 px)
  // long, orthographic 128 x 128, ShadingRate 1: one micropolygon across
  // and each about a pixel long, so 4 times longer than wide.
  const int size = 128;
  const double widthPx = 0.25, lengthPx = 1.6 * std::sqrt(2.0) * size / 2.0;
  const double h = widthPx / 2.0 * 2.0 / size / std::sqrt(2.0);  // half-width offsets in x and y (screen)
  auto corner = [&](double x, double y) { return std::to_string(x) + " " + std::to_string(y) + " 5  "; };
  RenderedImage image = RenderRib(OrthoHeader(size) + "WorldBegin\nSurface \"constant\"\nPatch \"bilinear\" \"P\" [" +
                                  corner(-0.8 + h, -0.8 - h) + corner(0.8 + h, 0.8 - h) + corner(-0.8 - h, -0.8 + h) +
                                  corner(0.8 - h, 0.8 + h) + "]\nWorldEnd\n");
  ASSERT_EQ(image.errors, 0) << (image.lines.empty() ? "" : image.lines.front());
  const double expected = lengthPx * widthPx;
  // The boundary crosses ~290 pixels; 16 stratified samples a pixel: 5%.
  EXPECT_NEAR(image.AlphaSum(), expected, 0.05 * expected);
  // One micropolygon across, at most 4/3 of the length in pixels along.
  EXPECT_LE(double(image.stats.micropolygons), lengthPx * 4.0 / 3.0);
  EXPECT_GE(double(image.stats.micropolygons), lengthPx);
  // Every pixel on the diagonal's centre line is touched.
  int untouched = 0;
  for (int k = 16; k < 112; ++k) untouched += image.Alpha(k, size - 1 - k) == 0.0f;
  EXPECT_EQ(untouched, 0);
}

}  // namespace
