// Whole-pipeline tests: RIB text through Context and the pipeline into an
// in-memory image, checked against closed forms.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <array>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "reyes/options.h"
#include "tests/pipeline/render_rib.h"

namespace {

using Image = pipelinetest::RenderedImage;
using pipelinetest::HolesInside;

/// Renders rib with `threads` workers; the scene must render without errors, once.
Image Render(const std::string& rib, int threads = 2) {
  pipelinetest::RenderOptions how;
  how.threads = threads;
  return pipelinetest::RenderClean(rib, how);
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

// The roots a geometry step meets one after another (here every primitive
// of the scene, at bucket 0) are planned in parallel. Each plan is its
// root's alone: twelve spheres apart on screen, of different sizes and
// tilts, split and dice exactly what the twelve rendered one by one do,
// summed, on any number of threads.
TEST(Pipeline, RootsPlannedTogetherDiceAsEachAlone) {
  const std::string header = Header(128, "Option \"limits\" \"bucketsize\" [16 16]\n") + "WorldBegin\nTranslate 0 0 9\n";
  auto sphere = [](int i) {
    const double x = -3.0 + 2.0 * (i % 4), y = -2.0 + 2.0 * (i / 4), r = 0.35 + 0.05 * i;
    return "AttributeBegin Translate " + std::to_string(x) + " " + std::to_string(y) + " 0 Rotate " +
           std::to_string(17 * i) + " 1 1 0 Sphere " + std::to_string(r) + " -" + std::to_string(r) + " " +
           std::to_string(r) + " 360 AttributeEnd\n";
  };
  std::string all = header;
  uint64_t splits = 0, grids = 0, micropolygons = 0;
  for (int i = 0; i < 12; ++i) {
    all += sphere(i);
    const Image alone = Render(header + sphere(i) + "WorldEnd\n", 1);
    EXPECT_GT(alone.stats.splits, 0u) << i;  // each is planned into several leaves
    splits += alone.stats.splits;
    grids += alone.stats.grids;
    micropolygons += alone.stats.micropolygons;
  }
  all += "WorldEnd\n";
  for (int threads : {1, 2, 4}) {
    const Image together = Render(all, threads);
    EXPECT_EQ(together.stats.splits, splits) << threads;
    EXPECT_EQ(together.stats.grids, grids) << threads;
    EXPECT_EQ(together.stats.micropolygons, micropolygons) << threads;
  }
}

TEST(Pipeline, ASingleBucketHoldsOneBatchOfGridsAtATime) {
  // One 16 x 16 bucket: its hide step dices its pieces two at a time (a
  // batch shaded in parallel), samples them and lets them go (no later
  // bucket needs them), so two grids at a time are held: at most twice
  // "gridsize" (16) micropolygons, though 256 are diced in all.
  Image image = Render("Format 16 16 1\nPixelSamples 2 2\nPixelFilter \"box\" 1 1\nProjection \"orthographic\"\n"
                       "Option \"limits\" \"gridsize\" [16]\nWorldBegin\nTranslate 0 0 5\n"
                       "Patch \"bilinear\" \"P\" [-0.9 -0.9 0  0.9 -0.9 0  -0.9 0.9 0  0.9 0.9 0]\nWorldEnd\n");
  EXPECT_EQ(image.stats.bucketsTotal, 1u);
  EXPECT_GT(image.stats.grids, 4u);
  EXPECT_EQ(image.stats.micropolygons, 256u);  // 0.9 * 2 * 8 = 14.4 pixels a side: 16 x 16 micropolygons
  EXPECT_GT(image.stats.peakHeldMicropolygons, 0u);
  EXPECT_LE(image.stats.peakHeldMicropolygons, 2u * 16u);
}

TEST(Pipeline, MicropolygonsHeldFollowTheBucketsInFlightNotTheScene) {
  // 32 spheres stacked down a 32 x 1024 image, one per 32 x 32 block (2 x 2
  // buckets): 64 bucket rows. At most a few buckets are in flight (the
  // geometry step runs one row plus 2 * threads + 2 buckets ahead of the
  // oldest unhidden one, 8 buckets at most here, and a grid lives until the
  // last bucket it overlaps is hidden), so at any time only the spheres of
  // about 4 bucket rows are held: at most 4 of the 32, an eighth of the scene.
  std::string rib = "Format 32 1024 1\nPixelSamples 2 2\nPixelFilter \"box\" 1 1\nProjection \"orthographic\"\n"
                    "Option \"limits\" \"bucketsize\" [16 16]\n"
                    "ScreenWindow -1 1 -32 32\nShadingRate 0.25\nWorldBegin\nTranslate 0 0 5\n";
  for (int i = 0; i < 32; ++i)
    rib += "AttributeBegin Translate 0 " + std::to_string(31 - 2 * i) + " 0 Sphere 0.9 -0.9 0.9 360 AttributeEnd\n";
  rib += "WorldEnd\n";
  for (int threads : {1, 2}) {
    Image image = Render(rib, threads);
    EXPECT_EQ(image.stats.bucketsTotal, 128u);
    EXPECT_GT(image.stats.peakHeldMicropolygons, 0u);
    EXPECT_LE(image.stats.peakHeldMicropolygons * 8, image.stats.micropolygons) << threads << " threads";
  }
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

// Small grids and a fine shading rate make many grid boundaries.
const std::string kCrackOptions =
    "Format 128 128 1\nPixelSamples 4 4\nPixelFilter \"box\" 1 1\nProjection \"orthographic\"\n"
    "Option \"limits\" \"gridsize\" [16]\nShadingRate 0.5\nWorldBegin\nSurface \"constant\"\n";

TEST(Dicing, EachGridDicesAtTheRateItsOwnSizeOnScreenNeeds) {
  // A strip x in [-1, 1] of the plane y = -1 from z = 1 to z = 100, fov 90
  // over 256 x 256 pixels (128 pixels per unit of the screen window): it
  // projects to x' = x / z, y' = -1 / z, whose Jacobian is 1 / z^3, so its
  // area on screen is the integral of 2 / z^3 over [1, 100] = 1 - 1e-4
  // units, 16382 pixels, all inside the image. Near its near edge it is 256
  // pixels wide, at its far edge 2.6: one rate for all of it would dice
  // millions of micropolygons. No micropolygon of ShadingRate 1 covers more
  // than a pixel, so at least 16382 are needed; grids diced at their own
  // rates stay within twice that.
  const double area = (1.0 - 1e-4) * 128.0 * 128.0;
  Image image = Render("Format 256 256 1\nPixelSamples 4 4\nPixelFilter \"box\" 1 1\nProjection \"perspective\" \"fov\" [90]\n"
                       "ShadingRate 1\nWorldBegin\nSurface \"constant\"\n"
                       "Patch \"bilinear\" \"P\" [-1 -1 1  1 -1 1  -1 -1 100  1 -1 100]\nWorldEnd\n");
  EXPECT_GE(double(image.stats.micropolygons), area);
  EXPECT_LE(double(image.stats.micropolygons), 2.0 * area);
  EXPECT_NEAR(image.AlphaSum(), area, 0.01 * area);
  // Every grid holds at most the grid size (unset: kDefaultGridSize).
  EXPECT_LE(double(image.stats.micropolygons), double(reyes::kDefaultGridSize) * double(image.stats.grids));
}

TEST(Dicing, TheDicingRatioIsTheMicropolygonsOverTheAreaAndCostsNothingUnasked) {
  // The strip above: its raster area, 16382 pixels, in closed form. The
  // ratio --stats prints is the micropolygons over that area at ShadingRate
  // 1 (the grids' area is their polygons', a little inside the curved
  // strip's: within 1%). Not asked for (reyes without --stats), no grid's
  // area is measured and the ratio reads 0; the image is the same.
  const double area = (1.0 - 1e-4) * 128.0 * 128.0;
  const std::string rib =
      "Format 256 256 1\nPixelSamples 2 2\nPixelFilter \"box\" 1 1\nProjection \"perspective\" \"fov\" [90]\n"
      "ShadingRate 1\nWorldBegin\nSurface \"constant\"\n"
      "Patch \"bilinear\" \"P\" [-1 -1 1  1 -1 1  -1 -1 100  1 -1 100]\nWorldEnd\n";
  pipelinetest::RenderOptions how;
  const Image measured = pipelinetest::RenderClean(rib, how);
  EXPECT_NEAR(measured.stats.DicingRatio(), double(measured.stats.micropolygons) / area,
              0.01 * double(measured.stats.micropolygons) / area);
  how.dicingRatio = false;
  const Image unmeasured = pipelinetest::RenderClean(rib, how);
  EXPECT_EQ(unmeasured.stats.DicingRatio(), 0.0);
  EXPECT_EQ(unmeasured.stats.micropolygons, measured.stats.micropolygons);
  EXPECT_EQ(unmeasured.rgba, measured.rgba);
}

TEST(Dicing, SilhouettesStayRoundAtACoarseShadingRate) {
  // Orthographic [-1,1]^2 over 128 pixels, a sphere of radius 0.6 (38.4 px)
  // seen from the side, at ShadingRate 16 (micropolygons 4 px across). On
  // screen the rows near its rim are thin, but they turn fast: a polygon of
  // n sides inscribed in the outline covers n sin(2 pi / n) / (2 pi) of the
  // disk (97.4% for the 16 sides a full turn at least gets). Dicing keeps
  // each chord within kFlatness (1/20 pixel) of the surface seen side on,
  // so the disk's area, pi r^2, is covered within 0.5%.
  const double r = 0.6 * 64.0, area = kPi * r * r;
  Image image = Render("Format 128 128 1\nPixelSamples 8 8\nPixelFilter \"box\" 1 1\nProjection \"orthographic\"\n"
                       "ShadingRate 16\nWorldBegin\nSurface \"constant\"\nTranslate 0 0 3\nRotate 90 1 0 0\n"
                       "Sphere 0.6 -0.6 0.6 360\nWorldEnd\n");
  EXPECT_NEAR(image.AlphaSum(), area, 0.005 * area);
}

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

TEST(Pipeline, EveryPrimitiveRendersWithItsProjectedArea) {
  // Orthographic, screen window [-1,1]^2 over 128 pixels: one unit^2 is 4096
  // pixels. Each primitive alone, its silhouette area in closed form.
  struct Case {
    const char* name;
    std::string rib;
    double area;  // in screen units^2
  };
  const std::string square = "-0.5 -0.5 0  0.5 -0.5 0  0.5 0.5 0  -0.5 0.5 0";
  const std::string hole = "-0.25 -0.25 0  -0.25 0.25 0  0.25 0.25 0  0.25 -0.25 0";
  std::vector<Case> cases = {
      {"Sphere", "Sphere 0.5 -0.5 0.5 360", kPi * 0.25},
      {"Disk", "Disk 0 0.5 360", kPi * 0.25},
      {"Cylinder", "Rotate 90 1 0 0 Cylinder 0.5 -0.5 0.5 360", 1.0},
      {"Cone", "Rotate -90 1 0 0 Translate 0 0 -0.5 Cone 1 0.5 360", 0.5},
      {"Hyperboloid", "Rotate 90 1 0 0 Hyperboloid 0.5 0 -0.5  0.5 0 0.5 360", 1.0},
      {"Paraboloid", "Rotate -90 1 0 0 Translate 0 0 -0.5 Paraboloid 0.5 0 1 360", 2.0 / 3.0},
      {"Torus", "Torus 0.5 0.2 0 360 360", kPi * (0.49 - 0.09)},
      {"Patch bilinear", "Patch \"bilinear\" \"P\" [-0.5 -0.5 0  0.5 -0.5 0  -0.5 0.5 0  0.5 0.5 0]", 1.0},
      {"Patch bicubic", "", 1.0},
      {"PatchMesh", "PatchMesh \"bilinear\" 3 \"nonperiodic\" 3 \"nonperiodic\" \"P\" [-0.5 -0.5 0 0 -0.5 0 0.5 -0.5 0 "
                    "-0.5 0 0 0 0 0 0.5 0 0  -0.5 0.5 0 0 0.5 0 0.5 0.5 0]", 1.0},
      {"Polygon", "Polygon \"P\" [" + square + "]", 1.0},
      {"GeneralPolygon", "GeneralPolygon [4 4] \"P\" [" + square + " " + hole + "]", 0.75},
      {"PointsPolygons", "PointsPolygons [3 3] [0 1 2 0 2 3] \"P\" [" + square + "]", 1.0},
      {"PointsGeneralPolygons", "PointsGeneralPolygons [2] [4 4] [0 1 2 3 4 5 6 7] \"P\" [" + square + " " + hole + "]",
       0.75},
  };
  // Subdivision meshes: the bilinear scheme's quad is its cage; a cube
  // [-0.5,0.5]^3 with every edge and corner infinitely sharp is the cube.
  cases.push_back({"SubdivisionMesh bilinear",
                   "SubdivisionMesh \"bilinear\" [4] [0 1 2 3] [\"interpolateboundary\"] [0 0] [] [] \"P\" [" +
                       square + "]",
                   1.0});
  {
    std::string tags, nargs, ints, floats, points;
    for (int a = 0; a < 8; ++a) {
      points += std::string(a & 1 ? "0.5 " : "-0.5 ") + (a & 2 ? "0.5 " : "-0.5 ") + (a & 4 ? "0.5 " : "-0.5 ");
      for (int bit = 1; bit < 8; bit <<= 1)
        if (!(a & bit)) {
          tags += "\"crease\" ";
          nargs += "2 1 ";
          ints += std::to_string(a) + " " + std::to_string(a | bit) + " ";
          floats += "10 ";
        }
    }
    cases.push_back({"SubdivisionMesh sharp cube",
                     "Rotate 90 1 0 0 SubdivisionMesh \"catmull-clark\" [4 4 4 4 4 4] "
                     "[0 1 3 2 4 6 7 5 0 4 5 1 2 3 7 6 0 2 6 4 1 5 7 3] [" + tags + "\"corner\"] [" + nargs +
                         "8 1] [" + ints + "0 1 2 3 4 5 6 7] [" + floats + "10] \"P\" [" + points + "]",
                     1.0});
  }
  for (Case c : cases) {
    if (std::string(c.name) == "Patch bicubic") {
      // Evenly spaced Bezier control points: the patch is the square itself.
      c.rib = "Patch \"bicubic\" \"P\" [";
      for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) c.rib += std::to_string(-0.5 + i / 3.0) + " " + std::to_string(-0.5 + j / 3.0) + " 0 ";
      c.rib += "]";
    }
    Image image = Render("Format 128 128 1\nPixelSamples 4 4\nPixelFilter \"box\" 1 1\nProjection \"orthographic\"\n"
                         "WorldBegin\nSurface \"constant\"\nTranslate 0 0 3\n" + c.rib + "\nWorldEnd\n");
    EXPECT_GT(image.stats.grids, 0u) << c.name;
    EXPECT_NEAR(image.AlphaSum(), c.area * 4096.0, 0.01 * c.area * 4096.0) << c.name;
  }
}

TEST(Pipeline, MirroringTransformKeepsNormalsOutwardAndReverseOrientationFlipsThem) {
  // A Disk's outside faces +z, away from the camera: Sides 1 culls it. A
  // mirror (Scale -1 1 1) reverses dPdu ^ dPdv, but RI 3.2 flips the current
  // orientation with the coordinate system's handedness, so the outside stays
  // +z; ReverseOrientation turns it toward the camera, mirrored or not.
  auto render = [](const std::string& state) {
    return Render(Header(32) + "WorldBegin\nSides 1\n" + state + "\nTranslate 0 0 5\nDisk 0 1 360\nWorldEnd\n");
  };
  EXPECT_EQ(render("").AlphaSum(), 0.0);
  EXPECT_EQ(render("Scale -1 1 1").AlphaSum(), 0.0);
  const double reversed = render("ReverseOrientation").AlphaSum();
  EXPECT_GT(reversed, 100.0);
  // The mirrored disk's grids need not fall on the samples as the plain
  // one's do (a mirrored lattice is not the same lattice): the same area
  // within sampling noise.
  EXPECT_NEAR(render("Scale -1 1 1 ReverseOrientation").AlphaSum(), reversed, 0.01 * reversed);
}

// ---- seams: grids of one primitive meet exactly ----

/// The grids a render diced (camera-space P after displacement), and its image.
struct DicedGrids {
  std::vector<reyes::Grid> grids;
  Image image;
};

/// Renders rib and keeps every grid.
DicedGrids RenderGrids(const std::string& rib, const std::string& shaderPath = "") {
  DicedGrids out;
  pipelinetest::RenderOptions how;
  how.shaderPath = shaderPath;
  // Every grid of the surface, hidden ones too: the seam checks need the
  // neighbours behind the front, which occlusion culling would never dice.
  how.occlusionCulling = false;
  how.onGrid = [&](const reyes::Grid& g) { out.grids.push_back(g); };
  out.image = pipelinetest::Render(rib, how);
  EXPECT_EQ(out.image.errors, 0) << out.image.FirstLine();
  return out;
}

/// Boundary vertices of the grids whose position occurs on the boundary of
/// no other grid (a T-junction or a gap), except where skip(x, y, z) says
/// the vertex lies on the primitive's own outline, and vertices outside the
/// viewing frustum of half-width tanHalfFov (or behind the eye): a piece
/// beyond them is culled, so they have no neighbour there.
template <class Skip>
int UnsharedEdgeVertices(const DicedGrids& d, Skip skip, int* checked, double tanHalfFov) {
  std::map<std::tuple<float, float, float>, std::vector<size_t>> owners;
  auto boundary = [](const reyes::Grid& g, auto f) {
    for (int j = 0; j <= g.nv; ++j)
      for (int i = 0; i <= g.nu; ++i)
        if (i == 0 || j == 0 || i == g.nu || j == g.nv) f(j * (g.nu + 1) + i);
  };
  for (size_t k = 0; k < d.grids.size(); ++k) {
    const reyes::Grid& g = d.grids[k];
    const size_t n = size_t(g.VertexCount());
    boundary(g, [&](int i) {
      auto key = std::make_tuple(g.P[size_t(i)], g.P[n + size_t(i)], g.P[2 * n + size_t(i)]);
      std::vector<size_t>& list = owners[key];
      if (list.empty() || list.back() != k) list.push_back(k);
    });
  }
  int unshared = 0;
  *checked = 0;
  for (const auto& [p, list] : owners) {
    const float x = std::get<0>(p), y = std::get<1>(p), z = std::get<2>(p);
    const double limit = 0.98 * tanHalfFov * z;
    if (skip(x, y, z) || z < 1e-3f || std::abs(x) > limit || std::abs(y) > limit) continue;
    ++*checked;
    if (list.size() < 2) ++unshared;
  }
  return unshared;
}

/// Boundary vertices of the grids (as UnsharedEdgeVertices counts them)
/// that are neither a boundary vertex of another grid nor on a boundary
/// edge of another grid within a rounding error: the vertices of a crack.
/// A T-junction, a vertex of a finer grid on the straight edge of a coarser
/// neighbour, leaves no gap and is not counted.
template <class Skip>
int CrackVertices(const DicedGrids& d, Skip skip, int* checked, double tanHalfFov) {
  using V = std::array<double, 3>;
  std::map<std::tuple<float, float, float>, std::vector<size_t>> owners;
  std::vector<std::pair<V, V>> segments;
  std::vector<size_t> segmentGrid;
  for (size_t k = 0; k < d.grids.size(); ++k) {
    const reyes::Grid& g = d.grids[k];
    const size_t n = size_t(g.VertexCount());
    auto at = [&](int i, int j) {
      const size_t idx = size_t(g.Index(i, j));
      return V{g.P[idx], g.P[n + idx], g.P[2 * n + idx]};
    };
    std::vector<V> ring;  // the boundary, once around
    for (int i = 0; i < g.nu; ++i) ring.push_back(at(i, 0));
    for (int j = 0; j < g.nv; ++j) ring.push_back(at(g.nu, j));
    for (int i = g.nu; i > 0; --i) ring.push_back(at(i, g.nv));
    for (int j = g.nv; j > 0; --j) ring.push_back(at(0, j));
    for (size_t r = 0; r < ring.size(); ++r) {
      std::vector<size_t>& list = owners[std::make_tuple(float(ring[r][0]), float(ring[r][1]), float(ring[r][2]))];
      if (list.empty() || list.back() != k) list.push_back(k);
      segments.emplace_back(ring[r], ring[(r + 1) % ring.size()]);
      segmentGrid.push_back(k);
    }
  }
  auto onSegment = [](const V& p, const V& a, const V& b) {
    double ab[3], ap[3], len2 = 0.0, t = 0.0;
    for (int c = 0; c < 3; ++c) {
      ab[c] = b[c] - a[c];
      ap[c] = p[c] - a[c];
      len2 += ab[c] * ab[c];
      t += ab[c] * ap[c];
    }
    if (!(len2 > 0.0)) return false;
    t /= len2;
    if (t < 0.0 || t > 1.0) return false;
    double dist2 = 0.0, scale = 0.0;
    for (int c = 0; c < 3; ++c) {
      const double e = ap[c] - t * ab[c];
      dist2 += e * e;
      scale = std::max(scale, std::abs(p[c]));
    }
    const double tolerance = 1e-5 * std::max(scale, 1.0);
    return dist2 <= tolerance * tolerance;
  };
  int cracks = 0;
  *checked = 0;
  for (const auto& [p, list] : owners) {
    const float x = std::get<0>(p), y = std::get<1>(p), z = std::get<2>(p);
    const double limit = 0.98 * tanHalfFov * z;
    if (skip(x, y, z) || z < 1e-3f || std::abs(x) > limit || std::abs(y) > limit) continue;
    ++*checked;
    if (list.size() >= 2) continue;
    bool onEdge = false;
    for (size_t s = 0; s < segments.size() && !onEdge; ++s)
      onEdge = segmentGrid[s] != list.front() && onSegment(V{x, y, z}, segments[s].first, segments[s].second);
    if (!onEdge) ++cracks;
  }
  return cracks;
}

/// A displacement shader of its own in a temporary directory (returns the directory).
std::string NoiseDisplacementDir() {
  return pipelinetest::ShaderDir(
      "seams", {{"bumps.sl",
                 "displacement bumps(float amount = 0.05;) { P += amount * (noise(4 * P) - 0.5) * normalize(N); }\n"}});
}

const auto kNoOutline = [](float, float, float) { return false; };

const double kTan45 = std::tan(22.5 * kPi / 180.0);  // kSeamOptions' fov 45
const double kTan90 = 1.0;

const std::string kSeamOptions =
    "Format 96 96 1\nPixelSamples 1 1\nPixelFilter \"box\" 1 1\nProjection \"perspective\" \"fov\" [45]\n"
    "Option \"limits\" \"gridsize\" [16]\nShadingRate 1\n";

TEST(Seams, SphereGridsShareEdgesExactlyWithAndWithoutDisplacement) {
  const std::string dir = NoiseDisplacementDir();
  for (bool displaced : {false, true}) {
    std::string rib = kSeamOptions + "WorldBegin\n" +
                      (displaced ? "Attribute \"displacementbound\" \"sphere\" [0.05]\nDisplacement \"bumps\"\n" : "") +
                      "Translate 0 0 4\nRotate 30 1 1 0\nSphere 1 -1 1 360\nWorldEnd\n";
    DicedGrids d = RenderGrids(rib, dir);
    EXPECT_GT(d.grids.size(), 20u);
    int checked = 0;
    EXPECT_EQ(CrackVertices(d, kNoOutline, &checked, kTan45), 0) << (displaced ? "displaced" : "plain");
    EXPECT_GT(checked, 200);
  }
}

TEST(Seams, ADisplacedSphereDicesNoMoreThanItsSurfaceAsks) {
  // Orthographic (no edge longer on screen than on the surface), a sphere
  // of radius 32 px at ShadingRate 1, displaced a little, every grid diced
  // (occlusion culling off): micropolygons 1 px square on the surface,
  // 4 pi r^2 of them, are enough, and a displaced interval counts at most
  // its length seen side on; rounding each grid's counts stays within 1.5
  // times that. Grids that took their finer neighbours' vertices along
  // every seam (rounded to a power of two) diced about twice as many.
  const std::string dir = NoiseDisplacementDir();
  const std::string rib =
      "Format 128 128 1\nPixelSamples 2 2\nPixelFilter \"box\" 1 1\nProjection \"orthographic\"\nShadingRate 1\n"
      "Option \"limits\" \"gridsize\" [64]\nWorldBegin\nSurface \"constant\"\n"
      "Attribute \"displacementbound\" \"sphere\" [0.02]\nDisplacement \"bumps\" \"amount\" [0.02]\n"
      "Translate 0 0 5\nRotate 30 1 1 0\nSphere 0.5 -0.5 0.5 360\nWorldEnd\n";
  DicedGrids d = RenderGrids(rib, dir);
  const double radiusPx = 32.0;
  EXPECT_GT(d.grids.size(), 40u);
  EXPECT_LE(double(d.image.stats.micropolygons), 1.5 * 4.0 * kPi * radiusPx * radiusPx);
  int checked = 0;
  EXPECT_EQ(CrackVertices(d, kNoOutline, &checked, 1e9), 0);
  EXPECT_GT(checked, 200);
}

TEST(Seams, TorusAndPatchMeshGridsShareEdgesExactly) {
  const std::string dir = NoiseDisplacementDir();
  std::string points;
  for (int j = 0; j < 7; ++j)
    for (int i = 0; i < 7; ++i) {
      double x = -0.75 + 0.25 * i, y = -0.75 + 0.25 * j;
      double z = 0.4 * std::sin(1.7 * i) * std::cos(2.3 * j);
      points += std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(z) + " ";
    }
  for (bool displaced : {false, true}) {
    const std::string disp =
        displaced ? "Attribute \"displacementbound\" \"sphere\" [0.05]\nDisplacement \"bumps\"\n" : "";
    DicedGrids torus = RenderGrids(kSeamOptions + "WorldBegin\n" + disp +
                                   "Translate 0 0 4\nRotate 50 1 0 0\nTorus 1 0.3 0 360 360\nWorldEnd\n", dir);
    int checked = 0;
    EXPECT_EQ(CrackVertices(torus, kNoOutline, &checked, kTan45), 0);
    EXPECT_GT(checked, 200);
    // The mesh's own outline (x or y at +-0.75 before the camera move) is skipped.
    DicedGrids mesh = RenderGrids(kSeamOptions + "WorldBegin\n" + disp +
                                  "Translate 0 0 2.5\nPatchMesh \"bicubic\" 7 \"nonperiodic\" 7 \"nonperiodic\" \"P\" [" +
                                  points + "]\nWorldEnd\n", dir);
    EXPECT_GT(mesh.grids.size(), 8u);
    auto outline = [&](float x, float y, float) {
      const float r = displaced ? 0.06f : 1e-5f;
      return std::abs(std::abs(x) - 0.75f) < r || std::abs(std::abs(y) - 0.75f) < r;
    };
    EXPECT_EQ(CrackVertices(mesh, outline, &checked, kTan45), 0);
    EXPECT_GT(checked, 100);
  }
}

TEST(Seams, EyeSplitPiecesMeetWithoutCracks) {
  // A ground plane y = -1 from z = -10 (behind the eye) to z = 10: eye
  // splits cut it into parts diced at their own densities (the near ones
  // far finer than the far ones); where a finer part meets a coarser one its
  // vertices lie on the coarser one's edge, displaced or not.
  const std::string dir = NoiseDisplacementDir();
  for (bool displaced : {false, true}) {
    std::string rib =
        "Format 64 64 1\nPixelSamples 1 1\nPixelFilter \"box\" 1 1\nProjection \"perspective\" \"fov\" [90]\n"
        "Option \"limits\" \"gridsize\" [64]\nWorldBegin\n" +
        std::string(displaced ? "Attribute \"displacementbound\" \"sphere\" [0.05]\nDisplacement \"bumps\"\n" : "") +
        "Surface \"constant\"\nPatch \"bilinear\" \"P\" [-10 -1 -10  10 -1 -10  -10 -1 10  10 -1 10]\nWorldEnd\n";
    DicedGrids d = RenderGrids(rib, dir);
    // The visible part is there (see PrimitiveCrossingTheEyePlane...).
    for (int y = 40; y < 64; ++y) EXPECT_EQ(d.image.Alpha(32, y), 1.0f) << y;
    EXPECT_GT(d.image.stats.eyeSplits, 0u);
    auto skip = [](float x, float, float z) {
      // The plane's outline.
      return std::abs(std::abs(x) - 10.0f) < 1e-3f || std::abs(std::abs(z) - 10.0f) < 1e-3f;
    };
    int checked = 0;
    EXPECT_EQ(CrackVertices(d, skip, &checked, kTan90), 0) << (displaced ? "displaced" : "plain");
    EXPECT_GT(checked, 50);
    // The parts are diced at different densities: some vertices are T-junctions.
    EXPECT_GT(UnsharedEdgeVertices(d, skip, &checked, kTan90), 0);
  }
}

TEST(Seams, PolygonMeshFacesOfDifferentSizesShareEdgesExactly) {
  // A floor y = -1 of quads and triangles whose sizes differ by 8x, seen in
  // perspective, so each face alone would want its own rate.
  std::string P, nverts, verts;
  const double xs[] = {-4, -3.5, -3, -2, 0, 4};
  const double zs[] = {1.5, 2, 3, 5, 9};
  const int nx = 6, nz = 5;
  for (int j = 0; j < nz; ++j)
    for (int i = 0; i < nx; ++i) P += std::to_string(xs[i]) + " -1 " + std::to_string(zs[j]) + " ";
  auto at = [&](int i, int j) { return std::to_string(j * nx + i) + " "; };
  for (int j = 0; j + 1 < nz; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      if ((i + j) % 2 == 0) {
        nverts += "4 ";
        verts += at(i, j) + at(i, j + 1) + at(i + 1, j + 1) + at(i + 1, j);
      } else {
        nverts += "3 3 ";
        verts += at(i, j) + at(i, j + 1) + at(i + 1, j + 1) + at(i, j) + at(i + 1, j + 1) + at(i + 1, j);
      }
    }
  const std::string dir = NoiseDisplacementDir();
  for (bool displaced : {false, true}) {
    // Coarser than kSeamOptions: one density for the whole mesh over-dices its big far faces.
    DicedGrids d = RenderGrids(
        std::string("Format 48 48 1\nPixelSamples 1 1\nPixelFilter \"box\" 1 1\nProjection \"perspective\" \"fov\" [45]\n"
        "Option \"limits\" \"gridsize\" [16]\nShadingRate 4\nWorldBegin\n") +
            (displaced ? "Attribute \"displacementbound\" \"sphere\" [0.05]\nDisplacement \"bumps\"\n" : "") +
            "PointsPolygons [" + nverts + "] [" + verts + "] \"P\" [" + P + "]\nWorldEnd\n",
        dir);
    EXPECT_GT(d.grids.size(), 20u);
    auto outline = [&](float x, float, float z) {
      return std::abs(x + 4.0f) < 1e-4f || std::abs(x - 4.0f) < 1e-4f || std::abs(z - 1.5f) < 1e-4f ||
             std::abs(z - 9.0f) < 1e-4f;
    };
    int checked = 0;
    EXPECT_EQ(CrackVertices(d, outline, &checked, kTan45), 0) << (displaced ? "displaced" : "plain");
    EXPECT_GT(checked, 100);
  }
}

TEST(Seams, SubdivisionFacesShareEdgesExactly) {
  // A Catmull-Clark cube (every vertex extraordinary, valence 3) and a mesh
  // with a pentagon and a triangle among quads (split into sub-faces): the
  // faces meet at bit-identical vertices, displaced or not.
  const std::string cube =
      "SubdivisionMesh \"catmull-clark\" [4 4 4 4 4 4] [0 3 2 1  4 5 6 7  0 1 5 4  1 2 6 5  2 3 7 6  3 0 4 7] [] [] [] [] "
      "\"P\" [-1 -1 -1  1 -1 -1  1 1 -1  -1 1 -1  -1 -1 1  1 -1 1  1 1 1  -1 1 1]\n";
  // A closed mesh of a pentagonal prism-like shape would need many lines;
  // an open fan is enough: its outline is skipped.
  const std::string fan =
      "SubdivisionMesh \"catmull-clark\" [5 4 4 3] [0 1 2 3 4  0 4 5 6  1 0 6 7  2 1 7] [\"interpolateboundary\"] [0 0] [] [] "
      "\"P\" [0 0 0.2  1 0 0  0.4 1 0.1  -0.6 0.8 0  -1 -0.2 0.1  -1 -1 0  0 -1.2 0.2  1 -1 0]\n";
  const std::string dir = NoiseDisplacementDir();
  for (bool displaced : {false, true}) {
    const std::string disp =
        displaced ? "Attribute \"displacementbound\" \"sphere\" [0.05]\nDisplacement \"bumps\"\n" : "";
    DicedGrids c = RenderGrids(kSeamOptions + "WorldBegin\n" + disp + "Translate 0 0 4\nRotate 30 1 1 0\n" + cube +
                               "WorldEnd\n", dir);
    EXPECT_GE(c.grids.size(), 24u);  // 6 faces, 4 grids each at least (gridsize 16)
    int checked = 0;
    EXPECT_EQ(CrackVertices(c, kNoOutline, &checked, kTan45), 0) << (displaced ? "displaced" : "plain");
    EXPECT_GT(checked, 200);
    DicedGrids f = RenderGrids(kSeamOptions + "WorldBegin\n" + disp + "Translate 0 0 3\n" + fan + "WorldEnd\n", dir);
    EXPECT_GT(f.grids.size(), 8u);
    // The fan's outline: vertices on no other face. Count only what lies
    // near the inner edges (within 0.45 of the centre vertex and its spokes).
    auto outline = [&](float x, float y, float) { return std::hypot(x, y) > 0.45f; };
    EXPECT_EQ(CrackVertices(f, outline, &checked, kTan45), 0) << (displaced ? "displaced" : "plain");
    EXPECT_GT(checked, 20);
  }
}

}  // namespace
