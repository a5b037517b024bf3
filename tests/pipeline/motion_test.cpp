// Motion blur and depth of field from RIB to pixels, against closed forms:
// ramps of a moving square, the sector a rotating bar sweeps, the thin-lens
// circle of confusion, and the scenes that must not change at all.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <string>

#include "reyes/core/matrix4.h"
#include "tests/pipeline/render_rib.h"

namespace {

using Image = pipelinetest::RenderedImage;

Image Render(const std::string& rib, int threads = 2) {
  pipelinetest::RenderOptions how;
  how.threads = threads;
  return pipelinetest::RenderClean(rib, how);
}

// Renders rib with the surface shader `name` (SL `source`) on the path.
Image RenderWithShader(const std::string& name, const std::string& source, const std::string& rib) {
  pipelinetest::RenderOptions how;
  how.shaderPath = pipelinetest::ShaderDir("motion_" + name, {{name + ".sl", source}});
  return pipelinetest::RenderClean(rib, how);
}

bool SameBits(const Image& a, const Image& b) {
  return a.rgba.size() == b.rgba.size() && a.rgba.size() > 0 &&
         std::memcmp(a.rgba.data(), b.rgba.data(), a.rgba.size() * sizeof(float)) == 0;
}

// The mean alpha of column x over rows [y0, y1).
double ColumnAlpha(const Image& image, int x, int y0, int y1) {
  double sum = 0;
  for (int y = y0; y < y1; ++y) sum += image.Alpha(x, y);
  return sum / (y1 - y0);
}

// The fraction of the shutter a point at x lies in [a + D t, b + D t], t in [0, 1].
double TimeInside(double x, double a, double b, double D) {
  const double t0 = std::max(0.0, (x - b) / D), t1 = std::min(1.0, (x - a) / D);
  return std::max(0.0, t1 - t0);
}

// Pixel x's mean of TimeInside.
double PixelTimeInside(int x, double a, double b, double D) {
  double sum = 0;
  for (int k = 0; k < 1000; ++k) sum += TimeInside(x + (k + 0.5) / 1000, a, b, D);
  return sum / 1000;
}

// An orthographic 64 x 32 view, 8 pixels per unit, and a 2 x 2 square
// [-2, 0] x [-1, 1] (raster [16, 32] x [8, 24]) moving one unit right
// between times 0 and 1.
std::string MovingSquare(const std::string& shutter) {
  return "Format 64 32 1\nPixelSamples 8 8\nPixelFilter \"box\" 1 1\nProjection \"orthographic\"\n"
         "ScreenWindow -4 4 -2 2\n" + shutter +
         "WorldBegin\nSurface \"constant\"\n"
         "MotionBegin [0 1] Translate 0 0 5 Translate 1 0 5 MotionEnd\n"
         "Polygon \"P\" [-2 -1 0  0 -1 0  0 1 0  -2 1 0]\nWorldEnd\n";
}

TEST(MotionBlur, ASquareMovingOneUnitRampsOverOneUnitAndKeepsItsArea) {
  const Image image = Render(MovingSquare("Shutter 0 1\n"));
  EXPECT_NEAR(image.AlphaSum(), 256.0, 0.005 * 256.0);
  for (int x = 12; x < 44; ++x)
    EXPECT_NEAR(ColumnAlpha(image, x, 8, 24), PixelTimeInside(x, 16, 32, 8), 0.02) << "column " << x;
  // Rows beyond the square's stay empty: it moves along x only.
  EXPECT_EQ(ColumnAlpha(image, 30, 0, 8), 0.0);
  EXPECT_EQ(ColumnAlpha(image, 30, 24, 32), 0.0);
}

TEST(MotionBlur, AMovingCameraBlursLikeTheObjectMovingTheOtherWay) {
  // The camera's transform moving (before WorldBegin) composes into the
  // object's keys exactly as the object's own motion does: the same image.
  const std::string header = "Format 64 32 1\nPixelSamples 8 8\nPixelFilter \"box\" 1 1\nProjection \"orthographic\"\n"
                             "ScreenWindow -4 4 -2 2\nShutter 0 1\n";
  const std::string square = "Polygon \"P\" [-2 -1 0  0 -1 0  0 1 0  -2 1 0]\nWorldEnd\n";
  const Image camera = Render(header + "MotionBegin [0 1] Translate 0 0 5 Translate 1 0 5 MotionEnd\n"
                                       "WorldBegin\nSurface \"constant\"\n" + square);
  const Image object = Render(MovingSquare("Shutter 0 1\n"));
  EXPECT_TRUE(SameBits(camera, object));
}

TEST(MotionBlur, ShadersSeeTheSpacesWhereTheShutterOpens) {
  // The camera moves 2 along x over [0, 1]; the shutter opens (and closes)
  // at 1: the square is drawn where the camera is then, and "world" space
  // in its shader is the world then too: world x at the pixel's centre.
  const Image image = RenderWithShader(
      "worldx", "surface worldx() {\n  Oi = 1; Ci = color(xcomp(transform(\"world\", P)), 0, 0);\n}\n",
      "Format 32 32 1\nPixelSamples 4 4\nPixelFilter \"box\" 1 1\nProjection \"orthographic\"\n"
      "ScreenWindow -4 4 -4 4\nShutter 1 1\nMotionBegin [0 1] Translate 0 0 5 Translate 2 0 5 MotionEnd\n"
      "WorldBegin\nSurface \"worldx\"\nPolygon \"P\" [-1 -1 0  1 -1 0  1 1 0  -1 1 0]\nWorldEnd\n");
  // Camera x = world x + 2; raster x = (camera x + 4) * 4: pixel 24's
  // centre is world x 0.125.
  EXPECT_NEAR(image.At(24, 16, 3), 1.0, 1e-6);
  EXPECT_NEAR(image.At(24, 16, 0), 0.125, 0.01);
  EXPECT_EQ(image.At(12, 16, 3), 0.0f);  // where the square stood at time 0
}

TEST(MotionBlur, HalfTheShutterGivesHalfTheRamp) {
  // Open for the first half: half a unit of motion, 4 pixel ramps.
  const Image first = Render(MovingSquare("Shutter 0 0.5\n"));
  for (int x = 12; x < 40; ++x)
    EXPECT_NEAR(ColumnAlpha(first, x, 8, 24), PixelTimeInside(x, 16, 32, 4), 0.02) << "column " << x;
  // The second half starts half a unit on.
  const Image second = Render(MovingSquare("Shutter 0.5 1\n"));
  for (int x = 16; x < 44; ++x)
    EXPECT_NEAR(ColumnAlpha(second, x, 8, 24), PixelTimeInside(x, 20, 36, 4), 0.02) << "column " << x;
  EXPECT_NEAR(first.AlphaSum(), 256.0, 0.005 * 256.0);
  EXPECT_NEAR(second.AlphaSum(), 256.0, 0.005 * 256.0);
}

TEST(MotionBlur, AShutterOffsetMovesTheShutterAgainstTheMotionTimes) {
  // Option "shutter" "offset" 0.5 with Shutter 0 0.5 opens at 0.5 and
  // closes at 1: the second half of the motion, as Shutter 0.5 1.
  const Image offset = Render(MovingSquare("Shutter 0 0.5\nOption \"shutter\" \"offset\" [0.5]\n"));
  const Image later = Render(MovingSquare("Shutter 0.5 1\n"));
  EXPECT_TRUE(SameBits(offset, later));
  EXPECT_FALSE(SameBits(offset, Render(MovingSquare("Shutter 0 0.5\n"))));
}

TEST(MotionBlur, NoShutterRendersTheFirstKeySharp) {
  // The default shutter (0 0) does not blur: the square at time 0.
  const Image image = Render(MovingSquare(""));
  EXPECT_NEAR(ColumnAlpha(image, 20, 8, 24), 1.0, 1e-6);
  EXPECT_EQ(ColumnAlpha(image, 33, 8, 24), 0.0);
  EXPECT_NEAR(image.AlphaSum(), 256.0, 1e-3);
}

TEST(MotionBlur, ARotatingBarCoversTheSweptSector) {
  // A bar 40 x 4 about its centre turning 60 degrees in eight segments
  // (orthographic, one pixel per unit). Linear between keys 7.5 degrees
  // apart, its ends stay within 0.2% of the circle. A point of the swept
  // sectors at radius rho is covered for w / (rho theta) of the shutter,
  // so rho * alpha averages w / theta there; outside them nothing shows.
  const double r = 20.0, w = 4.0, theta = std::numbers::pi / 3.0;
  std::string times, rotations;
  for (int k = 0; k <= 8; ++k) {
    times += std::to_string(k / 8.0) + " ";
    rotations += "Rotate " + std::to_string(60.0 * k / 8.0) + " 0 0 1\n";
  }
  const std::string rib = "Format 64 64 1\nPixelSamples 8 8\nPixelFilter \"box\" 1 1\nProjection \"orthographic\"\n"
                          "ScreenWindow -32 32 -32 32\nShutter 0 1\nWorldBegin\nSurface \"constant\"\nTranslate 0 0 5\n"
                          "MotionBegin [" + times + "]\n" + rotations + "MotionEnd\n"
                          "Polygon \"P\" [-20 -2 0  20 -2 0  20 2 0  -20 2 0]\nWorldEnd\n";
  const Image image = Render(rib);
  EXPECT_NEAR(image.AlphaSum(), 2.0 * r * w, 0.01 * 2.0 * r * w);
  // Where the bar's +x end goes: its angle at the end of the shutter, in
  // raster space (y down), fixes the sense of the sweep.
  const reyes::Vec3 end = reyes::Matrix4::Rotate(60.0, 0, 0, 1).TransformPoint(reyes::Vec3(1, 0, 0));
  const double sense = std::atan2(-end.y, end.x) > 0 ? 1.0 : -1.0;
  double sum = 0;
  int inside = 0, strayPixels = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const double dx = x + 0.5 - 32.0, dy = y + 0.5 - 32.0;
      const double rho = std::hypot(dx, dy);
      // The angle swept to reach the pixel, in [0, pi) (both arms).
      double phi = sense * std::atan2(dy, dx);
      phi = std::fmod(phi + 2.0 * std::numbers::pi, std::numbers::pi);
      const double margin = 6.0 * std::numbers::pi / 180.0;
      if (rho >= 8.0 && rho <= 18.0 && phi > margin && phi < theta - margin) {
        sum += rho * image.Alpha(x, y);
        ++inside;
      }
      // Outside the swept region by more than half the bar and a pixel and a half.
      const double away = (w / 2.0 + 1.5) / std::max(rho, 1.0);
      const bool outside = rho > r + w / 2.0 + 1.5 ||
                           (rho > 6.0 && phi > theta + away && phi < std::numbers::pi - away);
      if (outside && image.Alpha(x, y) != 0.0f) ++strayPixels;
    }
  ASSERT_GT(inside, 50);
  EXPECT_NEAR(sum / inside, w / theta, 0.05 * w / theta);
  EXPECT_EQ(strayPixels, 0);
}

TEST(MotionBlur, AStaticSceneIsBitIdenticalWithAShutterAndMotionOutsideIt) {
  const std::string scene =
      "WorldBegin\nLightSource \"distantlight\" 1\nSurface \"plastic\"\nTranslate 0 0 5\n"
      "AttributeBegin Translate -0.5 0 0 Sphere 1 -1 1 360 AttributeEnd\n"
      "AttributeBegin Translate 0.8 0.2 1 Color [0 1 0] Sphere 0.7 -0.7 0.7 360 AttributeEnd\n";
  const std::string header = "Format 64 48 1\nPixelSamples 4 4\nProjection \"perspective\" \"fov\" 40\n";
  const Image plain = Render(header + scene + "WorldEnd\n");
  const Image shutter = Render(header + "Shutter 0 1\n" + scene + "WorldEnd\n");
  EXPECT_TRUE(SameBits(plain, shutter));
  // A motion block whose keys all lie after the shutter closes: the
  // object stands at its first key for the whole shutter.
  const Image later = Render(header + "Shutter 0 1\n" + scene +
                             "MotionBegin [2 3] Translate 0 -0.9 -1 Translate 1 -0.9 -1 MotionEnd\n"
                             "Sphere 0.4 -0.4 0.4 360\nWorldEnd\n");
  const Image still = Render(header + "Shutter 0 1\n" + scene + "Translate 0 -0.9 -1 Sphere 0.4 -0.4 0.4 360\nWorldEnd\n");
  EXPECT_TRUE(SameBits(later, still));
  EXPECT_FALSE(SameBits(plain, still));
}

// A perspective view with fov 90 on 96 x 96 pixels: 48 pixels per unit of x/z.
std::string LensHeader(const std::string& dof) {
  return "Format 96 96 1\nPixelSamples 8 8\nPixelFilter \"box\" 1 1\nProjection \"perspective\" \"fov\" 90\n" +
         dof;
}

TEST(DepthOfField, TheFocalPlaneStaysAsSharpAsWithout) {
  const std::string world = "WorldBegin\nSurface \"constant\"\n"
                            "Polygon \"P\" [-1.3 -0.9 4  1.1 -1.2 4  1.4 1.0 4  -0.8 1.1 4]\nWorldEnd\n";
  const Image pinhole = Render(LensHeader("") + world);
  const Image lens = Render(LensHeader("DepthOfField 0.5 1 4\n") + world);
  EXPECT_TRUE(SameBits(pinhole, lens));
  EXPECT_GT(lens.AlphaSum(), 500.0);
}

// The blur radius of the vertical edge of a half plane x < 0 at depth z:
// the differences of its column means have the disk's marginal variance
// R^2 / 4 plus 1/6 from the pixel boxes.
double EdgeBlurRadius(const std::string& dof, double z) {
  const std::string zs = std::to_string(z);
  const Image image = Render(LensHeader(dof) + "WorldBegin\nSurface \"constant\"\nPolygon \"P\" [-400 -400 " + zs +
                             "  0 -400 " + zs + "  0 400 " + zs + "  -400 400 " + zs + "]\nWorldEnd\n");
  double mass = 0, second = 0;
  for (int x = 10; x < 86; ++x) {
    const double d = ColumnAlpha(image, x, 0, 96) - ColumnAlpha(image, x + 1, 0, 96);
    const double at = x + 1.0 - 48.0;
    mass += d;
    second += d * at * at;
  }
  EXPECT_NEAR(mass, 1.0, 1e-3);
  return 2.0 * std::sqrt(std::max(0.0, second / mass - 1.0 / 6.0));
}

TEST(DepthOfField, EdgesBlurByTheThinLensCircleOfConfusion) {
  // fstop 0.5, focal length 1: lens radius 1; focus at 4. Raster radius
  // 48 * 1 * |1/z - 1/4|: 6 pixels at z = 8, 8 at z = 2.4 (the near side).
  const std::string dof = "DepthOfField 0.5 1 4\n";
  const double far = EdgeBlurRadius(dof, 8.0), near = EdgeBlurRadius(dof, 2.4);
  EXPECT_NEAR(far, 6.0, 0.03 * 6.0);
  EXPECT_NEAR(near, 8.0, 0.03 * 8.0);
  EXPECT_NEAR(near / far, (1.0 / 2.4 - 0.25) / (0.25 - 1.0 / 8.0), 0.05);
  // DepthOfField with no arguments turns it off again.
  EXPECT_LT(EdgeBlurRadius(dof + "DepthOfField\n", 8.0), 1.0);
}

TEST(MotionBlur, SameImageForAnyThreadCountWithMotionAndDepthOfField) {
  const std::string rib =
      "Format 64 48 1\nPixelSamples 4 4\nProjection \"perspective\" \"fov\" 40\nShutter 0 1\n"
      "DepthOfField 2 0.5 5\nOption \"limits\" \"bucketsize\" [8 8]\n"
      "WorldBegin\nLightSource \"distantlight\" 1\nSurface \"plastic\"\n"
      "AttributeBegin MotionBegin [0 1] Translate -1 0 5 Translate 1 0.3 5 MotionEnd Sphere 0.7 -0.7 0.7 360 AttributeEnd\n"
      "AttributeBegin Translate 0.5 0 8 Color [0 1 0] Opacity [0.5 0.5 0.5] Sphere 1 -1 1 360 AttributeEnd\n"
      "WorldEnd\n";
  const Image one = Render(rib, 1), two = Render(rib, 2), eight = Render(rib, 8);
  EXPECT_GT(one.AlphaSum(), 100.0);
  EXPECT_TRUE(SameBits(one, two));
  EXPECT_TRUE(SameBits(one, eight));
}

TEST(MotionBlur, ShadersSeeTheShutterOpenTimeAndTheVelocity) {
  // Moving 2 units along x over a shutter of 0.5 from time 0.25: time is
  // 0.25, dPdtime (4, 0, 0), dtime 0.5.
  const Image image = RenderWithShader(
      "velocity", "surface velocity() {\n  Oi = 1; Ci = color(xcomp(dPdtime) / 8, time, dtime);\n}\n",
      "Format 32 32 1\nProjection \"orthographic\"\nScreenWindow -4 4 -4 4\nShutter 0.25 0.75\n"
      "WorldBegin\nSurface \"velocity\"\n"
      "MotionBegin [0 1] Translate -2 0 5 Translate 2 0 5 MotionEnd\n"
      "Polygon \"P\" [-3 -3 0  3 -3 0  3 3 0  -3 3 0]\nWorldEnd\n");
  // The square stands at x in [-4, 2] (raster 0..24) at shutter open and
  // at [-2, 4] (raster 8..32) at close: the middle is covered throughout.
  EXPECT_NEAR(image.At(16, 16, 0), 4.0 / 8.0, 1e-5);
  EXPECT_NEAR(image.At(16, 16, 1), 0.25, 1e-6);
  EXPECT_NEAR(image.At(16, 16, 2), 0.5, 1e-6);
}

}  // namespace

namespace {

// Orthographic, 8 pixels per unit on 64 x 64, centred on the origin.
std::string OrthoHeader(const std::string& extra = "") {
  return "Format 64 64 1\nPixelSamples 8 8\nPixelFilter \"box\" 1 1\nProjection \"orthographic\"\n"
         "ScreenWindow -4 4 -4 4\nShutter 0 1\n" + extra;
}

TEST(DeformationBlur, AGrowingSphereFadesLinearlyFromItsFirstRadiusToItsLast) {
  // Radius 1 + t over the shutter (8 pixels per unit): a point at radius
  // rho in [1, 2] is covered while 1 + t > rho, alpha = 2 - rho; the
  // summed alpha is the mean area, pi * integral (1 + t)^2 dt = 7 pi / 3.
  const Image image = Render(OrthoHeader() + "WorldBegin\nSurface \"constant\"\nTranslate 0 0 5\n"
                             "MotionBegin [0 1] Sphere 1 -1 1 360 Sphere 2 -2 2 360 MotionEnd\nWorldEnd\n");
  EXPECT_NEAR(image.AlphaSum(), 64.0 * 7.0 * std::numbers::pi / 3.0, 0.01 * 64.0 * 7.0 * std::numbers::pi / 3.0);
  // Rings of pixels at radius rho (in units) average 2 - rho.
  for (double rho = 1.2; rho < 1.85; rho += 0.15) {
    double sum = 0;
    int count = 0;
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 64; ++x) {
        const double r = std::hypot(x + 0.5 - 32.0, y + 0.5 - 32.0) / 8.0;
        if (std::abs(r - rho) > 0.05) continue;
        sum += image.Alpha(x, y);
        ++count;
      }
    ASSERT_GT(count, 20);
    EXPECT_NEAR(sum / count, 2.0 - rho, 0.04) << "radius " << rho;
  }
}

TEST(DeformationBlur, APolygonWhoseCornerMovesCoversItsMeanArea) {
  // A unit square whose upper-right corner moves from (1, 1) to (2, 2):
  // the quadrilateral's area grows linearly from 1 to 2, mean 1.5 units.
  const Image image =
      Render(OrthoHeader() + "WorldBegin\nSurface \"constant\"\nTranslate -1 -1 5\nMotionBegin [0 1]\n"
             "Polygon \"P\" [0 0 0  1 0 0  1 1 0  0 1 0]\nPolygon \"P\" [0 0 0  1 0 0  2 2 0  0 1 0]\nMotionEnd\nWorldEnd\n");
  EXPECT_NEAR(image.AlphaSum(), 64.0 * 1.5, 0.01 * 64.0 * 1.5);
  // The fixed corner's square stays fully covered, the far corner's pixel
  // only at the end of the shutter.
  EXPECT_NEAR(image.Alpha(26, 37), 1.0, 1e-6);
  EXPECT_LT(image.Alpha(47, 16), 0.2);
}

TEST(DeformationBlur, KeysOfAnotherTopologyAreAnErrorAndTheFirstRenders) {
  pipelinetest::RenderOptions how;
  const Image image = pipelinetest::Render(
      OrthoHeader() + "WorldBegin\nSurface \"constant\"\nTranslate 0 0 5\nMotionBegin [0 1]\n"
                      "Polygon \"P\" [0 0 0  1 0 0  1 1 0]\nPolygon \"P\" [0 0 0  1 0 0  1 1 0  0 1 0]\nMotionEnd\nWorldEnd\n",
      how);
  EXPECT_EQ(image.errors, 1);
  EXPECT_EQ(image.Mentions("test.rib:12"), 1) << image.FirstLine();
  EXPECT_EQ(image.Mentions("differs from the first"), 1) << image.FirstLine();
  EXPECT_NEAR(image.AlphaSum(), 64.0 * 0.5, 1.0);  // the first key's triangle, sharp
}

TEST(DeformationBlur, MovingPointsKeepTheirArea) {
  const Image image =
      Render(OrthoHeader() + "WorldBegin\nSurface \"constant\"\nTranslate 0 0 5\nMotionBegin [0 1]\n"
             "Points \"P\" [-2 0 0  1 1 0] \"constantwidth\" [0.5]\nPoints \"P\" [-1 0 0  1 -1 0] \"constantwidth\" [0.5]\n"
             "MotionEnd\nWorldEnd\n");
  const double area = 2.0 * std::numbers::pi * 0.25 * 0.25 * 64.0;
  EXPECT_NEAR(image.AlphaSum(), area, 0.03 * area);
  // Swept along x and along y: the middle of each path is covered part of the time.
  EXPECT_GT(image.Alpha(20, 32), 0.05);
  EXPECT_LT(image.Alpha(20, 32), 0.5);
  EXPECT_GT(image.Alpha(40, 32), 0.05);
}

}  // namespace

namespace {

TEST(BlurredDicing, OutOfFocusAndMovingPrimitivesDiceCoarserAndCoverTheSame) {
  // A sphere of radius 1 at depth 4 focused at 16: at least 48 * 2 *
  // |1/16 - 1/5| = 13.2 pixels of circle of confusion (at its back), a
  // disk 26 across: shading rate (26 / 4)^2 = 43 by default.
  const std::string lens = LensHeader("DepthOfField 0.25 1 16\n");
  const std::string sphere = "WorldBegin\nSurface \"constant\"\nTranslate 0 0 4\nSphere 1 -1 1 360\nWorldEnd\n";
  const Image coarse = Render(lens + sphere);
  const Image fine = Render(lens + "GeometricApproximation \"focusfactor\" 0\n" + sphere);
  EXPECT_GT(double(fine.stats.micropolygons), 2.5 * double(coarse.stats.micropolygons));
  EXPECT_NEAR(coarse.AlphaSum(), fine.AlphaSum(), 0.01 * fine.AlphaSum());
  // Moving 64 pixels: the rate grows by 1 + 64 / 16 = 5.
  const std::string moving = "Format 96 96 1\nPixelSamples 4 4\nProjection \"orthographic\"\nScreenWindow -6 6 -6 6\n"
                             "Shutter 0 1\nWorldBegin\nSurface \"constant\"\n";
  const std::string flight = "MotionBegin [0 1] Translate -4 0 5 Translate 4 0 5 MotionEnd\nSphere 2 -2 2 360\nWorldEnd\n";
  const Image blurred = Render(moving + flight);
  const Image sharp = Render(moving + "Attribute \"dice\" \"motionfactor\" [0]\n" + flight);
  EXPECT_GT(double(sharp.stats.micropolygons), 2.0 * double(blurred.stats.micropolygons));
  EXPECT_NEAR(blurred.AlphaSum(), sharp.AlphaSum(), 0.01 * sharp.AlphaSum());
}

TEST(BlurredDicing, APieceThatBlurDicesCoarserTakesGridsOfAtMostPRMansSize) {
  // A square at depth 4 filling the view at ShadingRate 0.25: sharp, its
  // grids hold up to the default gridsize (more than 256 micropolygons on
  // average); out of focus (focused at 16: its rate is raised by its blur)
  // each holds at most 256, so a large piece takes its rate from its own
  // blur, not from a sharper part elsewhere in it.
  const std::string square = "ShadingRate 0.25\nWorldBegin\nSurface \"constant\"\n"
                             "Patch \"bilinear\" \"P\" [-4 -4 4  4 -4 4  -4 4 4  4 4 4]\nWorldEnd\n";
  const Image sharp = Render(LensHeader("") + square);
  const Image blurred = Render(LensHeader("DepthOfField 0.25 1 16\nGeometricApproximation \"focusfactor\" 0.02\n") + square);
  ASSERT_GT(sharp.stats.grids, 0u);
  ASSERT_GT(blurred.stats.grids, 0u);
  EXPECT_GT(double(sharp.stats.micropolygons), 256.0 * double(sharp.stats.grids));
  EXPECT_LE(double(blurred.stats.micropolygons), 256.0 * double(blurred.stats.grids));
  EXPECT_LT(blurred.stats.micropolygons, sharp.stats.micropolygons);
}

}  // namespace
