// Whole-pipeline tests: RIB text through Context and the pipeline into an
// in-memory image, checked against closed forms.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "tests/pipeline/render_rib.h"

namespace {

using Image = pipelinetest::RenderedImage;

/// Renders every world block of `rib` with `threads` workers (last one kept),
/// expecting no error and one frame.
Image Render(const std::string& rib, int threads = 2) {
  Image image = pipelinetest::RenderRib(rib, threads);
  EXPECT_EQ(image.errors, 0) << (image.lines.empty() ? "" : image.lines.front());
  EXPECT_EQ(image.renders, 1);
  return image;
}

const double kPi = 3.14159265358979323846;

// A perspective camera at the origin looking down +z.
std::string Header(int size, const std::string& extra = "") {
  return "Format " + std::to_string(size) + " " + std::to_string(size) +
         " 1\nPixelSamples 4 4\nPixelFilter \"box\" 1 1\nProjection \"perspective\" \"fov\" [40]\n" +
         extra;
}

TEST(Pipeline, IdenticalPixelsForOneTwoAndEightThreads) {
  std::string rib = Header(96, "Option \"limits\" \"bucketsize\" [8 8] \"gridsize\" [32]\n") +
                    "WorldBegin\n"
                    "Translate 0 0 6\n"
                    "AttributeBegin Color [1 0 0] Translate -1 0 0 Sphere 1 -1 1 360 AttributeEnd\n"
                    "AttributeBegin Color [0 1 0] Opacity [0.5 0.5 0.5] Translate 0.8 0.3 -1 Sphere 0.8 -0.8 0.8 360 AttributeEnd\n"
                    "AttributeBegin Rotate 60 1 0 0 Torus 1.2 0.3 0 360 360 AttributeEnd\n"
                    "Patch \"bilinear\" \"P\" [-3 -2 2  3 -2 2  -3 -1 -2  3 -1 -2]\n"
                    "WorldEnd\n";
  Image one = Render(rib, 1), two = Render(rib, 2), eight = Render(rib, 8);
  ASSERT_EQ(one.rgba.size(), two.rgba.size());
  ASSERT_EQ(one.rgba.size(), eight.rgba.size());
  EXPECT_GT(one.AlphaSum(), 100.0);
  EXPECT_EQ(0, std::memcmp(one.rgba.data(), two.rgba.data(), one.rgba.size() * sizeof(float)));
  EXPECT_EQ(0, std::memcmp(one.rgba.data(), eight.rgba.data(), one.rgba.size() * sizeof(float)));
  EXPECT_EQ(one.stats.micropolygons, eight.stats.micropolygons);
  EXPECT_EQ(one.stats.grids, eight.stats.grids);
}

TEST(Pipeline, PrimitiveCrossingTheEyePlaneTerminatesAndShowsItsVisiblePart) {
  // A ground plane y = -1 from z = -10 (behind the eye) to z = 10, fov 90.
  std::string rib =
      "Format 64 64 1\nPixelSamples 2 2\nPixelFilter \"box\" 1 1\nProjection \"perspective\" \"fov\" [90]\n"
      "WorldBegin\nSurface \"constant\"\n"
      "Patch \"bilinear\" \"P\" [-10 -1 -10  10 -1 -10  -10 -1 10  10 -1 10]\nWorldEnd\n";
  Image image = Render(rib);
  EXPECT_GT(image.stats.eyeSplits, 0u);
  // The far edge z = 10 projects to screen y = -0.1 (raster row 35.2): below
  // it (and within |x| <= 10/z of the axis) the ground is seen.
  for (int y = 38; y < 64; ++y)
    for (int x = 8; x < 56; ++x) ASSERT_EQ(image.Alpha(x, y), 1.0f) << x << "," << y;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 64; ++x) ASSERT_EQ(image.Alpha(x, y), 0.0f) << x << "," << y;
}

TEST(Pipeline, PrimitiveBehindTheCameraIsCulled) {
  Image image = Render(Header(32) + "WorldBegin\nTranslate 0 0 -5\nSphere 1 -1 1 360\nWorldEnd\n");
  EXPECT_EQ(image.stats.primitives, 1u);
  EXPECT_GE(image.stats.culled, 1u);
  EXPECT_EQ(image.stats.grids, 0u);
  EXPECT_EQ(image.AlphaSum(), 0.0);
}

TEST(Pipeline, ClippingPlaneKeepsWhatLiesBehindIt) {
  Image image = Render(Header(32) + "ClippingPlane 0 0 6 0 0 1\nWorldBegin\nTranslate 0 0 5\n"
                                    "Sphere 0.5 -0.5 0.5 360\nWorldEnd\n");
  EXPECT_GT(image.stats.grids, 0u);
}

TEST(Pipeline, PrimitiveOutsideTheFrustumIsCulled) {
  Image image = Render(Header(32) + "WorldBegin\nTranslate 8 0 5\nSphere 1 -1 1 360\nWorldEnd\n");
  EXPECT_EQ(image.stats.grids, 0u);
  EXPECT_GE(image.stats.culled, 1u);
}

TEST(Pipeline, ClippingPlaneCullsWhatLiesOnItsSide) {
  Image image = Render(Header(32) + "ClippingPlane 0 0 4 0 0 1\nWorldBegin\nTranslate 0 0 5\n"
                                    "Sphere 0.5 -0.5 0.5 360\nWorldEnd\n");
  EXPECT_EQ(image.stats.grids, 0u);
}

TEST(Pipeline, SphereCoverageMatchesItsProjectedDisk) {
  // Sphere of radius r at distance d: its silhouette is a circle of angular
  // radius asin(r/d), i.e. tan(asin(r/d)) / tan(fov/2) half-heights.
  const int size = 128;
  const double r = 1.0, d = 5.0, fov = 40.0;
  Image image = Render(Header(size) + "WorldBegin\nSurface \"constant\"\nTranslate 0 0 5\n"
                                      "Sphere 1 -1 1 360\nWorldEnd\n");
  double angular = std::asin(r / d);
  double radiusPx = std::tan(angular) / std::tan(fov / 2 * kPi / 180) * size / 2;
  double expected = kPi * radiusPx * radiusPx;
  EXPECT_NEAR(image.AlphaSum(), expected, 0.005 * expected);
}

TEST(Pipeline, OrthographicDiskCoverageMatchesItsArea) {
  // Orthographic, screen window [-1,1]^2 over 100 pixels: radius 0.6 = 30 px.
  Image image = Render(
      "Format 100 100 1\nPixelSamples 4 4\nPixelFilter \"box\" 1 1\nProjection \"orthographic\"\n"
      "WorldBegin\nSurface \"constant\"\nTranslate 0 0 3\nReverseOrientation\nDisk 0 0.6 360\nWorldEnd\n");
  double expected = kPi * 30.0 * 30.0;
  EXPECT_NEAR(image.AlphaSum(), expected, 0.005 * expected);
}

using pipelinetest::HolesInside;

// Small grids and a fine shading rate make many grid boundaries.
const std::string kCrackOptions =
    "Format 128 128 1\nPixelSamples 4 4\nPixelFilter \"box\" 1 1\nProjection \"orthographic\"\n"
    "Option \"limits\" \"gridsize\" [16]\nShadingRate 0.5\nWorldBegin\nSurface \"constant\"\n";

TEST(Pipeline, NoCracksInASphere) {
  // Orthographic [-1,1]^2 over 128 pixels: radius 0.8 = 51.2 px; pole and seam toward the eye.
  Image image = Render(kCrackOptions + "Translate 0 0 3\nRotate 30 1 1 0\nSphere 0.8 -0.8 0.8 360\nWorldEnd\n");
  EXPECT_GT(image.stats.grids, 20u);
  int holes = HolesInside(image, 1.0, [](double x, double y) {
    return std::hypot(x - 64, y - 64) < 51.2;
  });
  EXPECT_EQ(holes, 0);
}

TEST(Pipeline, NoCracksInATorus) {
  // Seen along its axis: the annulus between 0.5 - 0.25 and 0.5 + 0.25 (16 px to 48 px).
  Image image = Render(kCrackOptions + "Translate 0 0 3\nTorus 0.5 0.25 0 360 360\nWorldEnd\n");
  EXPECT_GT(image.stats.grids, 20u);
  int holes = HolesInside(image, 1.0, [](double x, double y) {
    double r = std::hypot(x - 64, y - 64);
    return r > 16.0 && r < 48.0;
  });
  EXPECT_EQ(holes, 0);
}

TEST(Pipeline, NoCracksInABicubicPatchMesh) {
  // 2 x 2 Bezier patches whose x and y control points are evenly spaced over
  // [-0.75, 0.75]: the silhouette is that square (pixels 16 to 112), the
  // heights wave in z.
  std::string points;
  for (int j = 0; j < 7; ++j)
    for (int i = 0; i < 7; ++i) {
      double x = -0.75 + 0.25 * i, y = -0.75 + 0.25 * j;
      double z = 0.6 * std::sin(1.7 * i) * std::cos(2.3 * j);
      points += std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(z) + " ";
    }
  Image image = Render(kCrackOptions + "Translate 0 0 3\nRotate 0 1 0 0\nPatchMesh \"bicubic\" 7 \"nonperiodic\" 7 \"nonperiodic\" \"P\" [" +
                       points + "]\nWorldEnd\n");
  EXPECT_GT(image.stats.grids, 20u);
  int holes = HolesInside(image, 1.0, [](double x, double y) {
    return x > 16.0 && x < 112.0 && y > 16.0 && y < 112.0;
  });
  EXPECT_EQ(holes, 0);
}

TEST(Pipeline, OneSidedPrimitivesFacingAwayAreCulled) {
  // A Disk's outside normal points along +z, away from a camera looking down +z.
  std::string disk = "Translate 0 0 5\nDisk 0 1 360\nWorldEnd\n";
  Image away = Render(Header(32) + "WorldBegin\nSides 1\n" + disk);
  Image toward = Render(Header(32) + "WorldBegin\nSides 1\nReverseOrientation\n" + disk);
  Image twoSided = Render(Header(32) + "WorldBegin\nSides 2\n" + disk);
  EXPECT_EQ(away.AlphaSum(), 0.0);
  EXPECT_GT(toward.AlphaSum(), 100.0);
  EXPECT_EQ(toward.AlphaSum(), twoSided.AlphaSum());
}

TEST(Pipeline, OneSidedCullsTheBackfacingMicropolygonsOfAMixedGrid) {
  // One grid holds the whole sphere; with its normals reversed only the far
  // half faces the eye, so the centre pixel sees depth 5 + 1, not 5 - 1.
  std::string rib = Header(32, "Option \"limits\" \"gridsize\" [100000]\nShadingRate 4\n") +
                    "WorldBegin\nSides 1\nReverseOrientation\nTranslate 0 0 5\nSphere 1 -1 1 360\nWorldEnd\n";
  Image image = Render(rib);
  EXPECT_EQ(image.stats.grids, 1u);
  EXPECT_NEAR(image.depth[16 * 32 + 16], 6.0, 0.05);
  EXPECT_EQ(image.Alpha(16, 16), 1.0f);
}

TEST(Pipeline, MatteOccludesWithoutColourOrAlpha) {
  Image image = Render(Header(32) + "WorldBegin\nSurface \"constant\"\n"
                                    "AttributeBegin Matte 1 Translate 0 0 4 Sphere 0.5 -0.5 0.5 360 AttributeEnd\n"
                                    "Translate 0 0 6\nPatch \"bilinear\" \"P\" [-5 -5 0 5 -5 0 -5 5 0 5 5 0]\nWorldEnd\n");
  EXPECT_EQ(image.Alpha(16, 16), 0.0f);
  EXPECT_EQ(image.Red(16, 16), 0.0f);
  EXPECT_EQ(image.Alpha(1, 1), 1.0f);
}

}  // namespace
