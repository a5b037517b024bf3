// Motion blur and depth of field in the hider, against closed forms: a
// moving square's alpha ramps, conserved coverage, the thin-lens circle of
// confusion, and the cases that must come out as if nothing moved.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "tests/hider/test_scenes.h"

namespace {

using hidertest::BoxOptions;
using hidertest::PixelOf;
using hidertest::Rectangle;
using hidertest::RenderImage;

const float kWhite[3] = {1.0f, 1.0f, 1.0f};

// Moves a grid by (dx, dy) pixels over the shutter, linearly (two keys).
void MoveBy(hider::ShadedGridStorage& g, float dx, float dy) {
  g.keyTimes = {0.0f, 1.0f};
  g.keyX = g.x;
  g.keyY = g.y;
  g.keyZ = g.z;
  for (float v : g.x) g.keyX.push_back(v + dx);
  for (float v : g.y) g.keyY.push_back(v + dy);
  for (float v : g.z) g.keyZ.push_back(v);
}

double SumAlpha(const hider::Frame& frame, const std::vector<float>& image) {
  double sum = 0;
  const hider::PixelRect r = frame.CropPixels();
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x) sum += PixelOf(frame, image, x, y, hider::kChanA);
  return sum;
}

// The mean alpha of column x over rows [y0, y1).
double ColumnAlpha(const hider::Frame& frame, const std::vector<float>& image, int x, int y0, int y1) {
  double sum = 0;
  for (int y = y0; y < y1; ++y) sum += PixelOf(frame, image, x, y, hider::kChanA);
  return sum / (y1 - y0);
}

// The fraction of the shutter a point at x lies inside [a + D t, b + D t],
// t in [0, 1].
double TimeInside(double x, double a, double b, double D) {
  const double t0 = std::max(0.0, (x - b) / D), t1 = std::min(1.0, (x - a) / D);
  return std::max(0.0, t1 - t0);
}

TEST(MotionBlur, MovingSquareHasRampsOneMotionWideAndItsArea) {
  // A square [10, 18] x [8, 24] moving 6 pixels right: a point at x is
  // covered for the fraction of the shutter TimeInside says, linear ramps
  // 6 pixels wide at the leading and trailing edges, full between.
  const hider::Frame frame(BoxOptions(40, 32, 8));
  auto square = Rectangle(10, 8, 18, 24, 1.0f, 4, 4, kWhite, kWhite);
  MoveBy(square, 6.0f, 0.0f);
  const auto image = RenderImage(frame, {square.View()});
  EXPECT_NEAR(SumAlpha(frame, image), 8.0 * 16.0, 0.005 * 8.0 * 16.0);
  for (int x = 6; x < 28; ++x) {
    // The pixel's mean of the piecewise linear profile.
    double expected = 0;
    const int steps = 1000;
    for (int k = 0; k < steps; ++k) expected += TimeInside(x + (k + 0.5) / steps, 10, 18, 6);
    expected /= steps;
    EXPECT_NEAR(ColumnAlpha(frame, image, x, 8, 24), expected, 0.02) << "column " << x;
  }
}

TEST(MotionBlur, HalfTheMotionGivesHalfTheRamp) {
  // Moving 3 pixels instead of 6: the ramps are 3 pixels wide.
  const hider::Frame frame(BoxOptions(40, 32, 8));
  auto square = Rectangle(10, 8, 18, 24, 1.0f, 4, 4, kWhite, kWhite);
  MoveBy(square, 3.0f, 0.0f);
  const auto image = RenderImage(frame, {square.View()});
  for (int x = 8; x < 23; ++x) {
    double expected = 0;
    for (int k = 0; k < 1000; ++k) expected += TimeInside(x + (k + 0.5) / 1000, 10, 18, 3);
    expected /= 1000;
    EXPECT_NEAR(ColumnAlpha(frame, image, x, 8, 24), expected, 0.02) << "column " << x;
  }
  // Full coverage from 13 to 18, nothing from 21 on.
  EXPECT_NEAR(ColumnAlpha(frame, image, 15, 8, 24), 1.0, 1e-6);
  EXPECT_EQ(ColumnAlpha(frame, image, 21, 8, 24), 0.0);
}

TEST(MotionBlur, KeysThatStandStillRenderAsAStaticGrid) {
  // The blurred path with no motion and no lens is the static one's
  // arithmetic: the same bits.
  const hider::Frame frame(BoxOptions(32, 32, 4));
  auto still = hidertest::PolarDisk(15.3, 16.1, 9.0, 64, 8);
  auto moving = still;
  MoveBy(moving, 0.0f, 0.0f);
  ASSERT_TRUE(moving.View().Moving());
  const auto a = RenderImage(frame, {still.View()});
  const auto b = RenderImage(frame, {moving.View()});
  EXPECT_EQ(a, b);
}

TEST(MotionBlur, SameImageForAnyBucketSizeAndOrder) {
  hider::FrameOptions o = BoxOptions(48, 40, 4);
  o.lensX = o.lensY = 40.0f;
  o.invFocalDistance = 1.0f / 3.0f;
  auto disk = hidertest::PolarDisk(20.0, 18.0, 8.0, 64, 8);
  for (float& z : disk.z) z = 2.0f;
  MoveBy(disk, 9.0f, -4.0f);
  o.bucketSize = 16;
  const hider::Frame f16(o);
  o.bucketSize = 7;
  const hider::Frame f7(o);
  const auto a = RenderImage(f16, {disk.View()});
  std::vector<int> reversed;
  for (int k = f7.BucketsX() * f7.BucketsY() - 1; k >= 0; --k) reversed.push_back(k);
  const auto b = RenderImage(f7, {disk.View()}, reversed);
  EXPECT_EQ(a, b);
}

TEST(MotionBlur, MovingPointKeepsItsArea) {
  const hider::Frame frame(BoxOptions(48, 32, 8));
  hider::ShadedGridStorage points;
  points.Resize(0, 0);
  points.x = {12.0f};
  points.y = {15.5f};
  points.z = {1.0f};
  points.radius = {2.0f};
  MoveBy(points, 20.0f, 3.0f);
  const auto image = RenderImage(frame, {points.View()});
  const double area = std::numbers::pi * 4.0;
  EXPECT_NEAR(SumAlpha(frame, image), area, 0.03 * area);
  // Nothing outside the swept capsule.
  EXPECT_EQ(ColumnAlpha(frame, image, 8, 0, 32), 0.0);
  EXPECT_EQ(ColumnAlpha(frame, image, 35, 0, 32), 0.0);
}

// A frame with a thin lens of raster scale `lens` focused at depth focus.
hider::FrameOptions LensOptions(int xres, int yres, int samples, float lens, float focus) {
  hider::FrameOptions o = BoxOptions(xres, yres, samples);
  o.lensX = o.lensY = lens;
  o.invFocalDistance = 1.0f / focus;
  return o;
}

TEST(DepthOfField, TheFocalPlaneStaysSharp) {
  const hider::FrameOptions pinhole = BoxOptions(32, 32, 4);
  const hider::FrameOptions lens = LensOptions(32, 32, 4, 50.0f, 4.0f);
  auto disk = hidertest::PolarDisk(15.3, 16.1, 9.0, 64, 8);
  for (float& z : disk.z) z = 4.0f;
  const auto a = RenderImage(hider::Frame(pinhole), {disk.View()});
  const auto b = RenderImage(hider::Frame(lens), {disk.View()});
  EXPECT_EQ(a, b);
}

// The blur radius of a vertical edge at depth z: the profile across it is
// the step convolved with the disk's marginal (variance R^2 / 4) and the
// pixel box twice (1/6 in the differences of pixel means).
double EdgeBlurRadius(float z, float lens, float focus) {
  const hider::Frame frame(LensOptions(96, 48, 8, lens, focus));
  auto half = Rectangle(-200, -200, 48, 300, z, 8, 8, kWhite, kWhite);
  const auto image = RenderImage(frame, {half.View()});
  double mass = 0, moment = 0, second = 0;
  for (int x = 20; x < 76; ++x) {
    const double d = ColumnAlpha(frame, image, x, 0, 48) - ColumnAlpha(frame, image, x + 1, 0, 48);
    const double at = x + 1.0 - 48.0;
    mass += d;
    moment += d * at;
    second += d * at * at;
  }
  EXPECT_NEAR(mass, 1.0, 1e-3);
  EXPECT_NEAR(moment, 0.0, 0.1);
  return 2.0 * std::sqrt(second / mass - 1.0 / 6.0);
}

TEST(DepthOfField, EdgesBlurByTheThinLensCircleOfConfusion) {
  // Focus at 5, lens scale 80: R = 80 |1/5 - 1/z|, 8 pixels at z = 10,
  // 4 at z = 4 (nearer than the focus: the other side of it).
  const double far = EdgeBlurRadius(10.0f, 80.0f, 5.0f);
  const double near = EdgeBlurRadius(4.0f, 80.0f, 5.0f);
  EXPECT_NEAR(far, 8.0, 0.03 * 8.0);
  EXPECT_NEAR(near, 4.0, 0.03 * 4.0);
  EXPECT_NEAR(far / near, 2.0, 0.05);
}

TEST(DepthOfField, APointBlursIntoADiskOfTheThinLensRadius) {
  // A 4 x 4 square at depth 2 with focus 4 and lens scale 24: radius
  // 24 |1/4 - 1/2| = 6. Its alpha keeps the square's area, reaches no
  // farther than 6 plus the square's half diagonal, and its second moment
  // is the disk's R^2 / 2 plus the square's 2 * (4^2 / 12).
  const hider::Frame frame(LensOptions(48, 48, 16, 24.0f, 4.0f));
  auto square = Rectangle(22, 22, 26, 26, 2.0f, 2, 2, kWhite, kWhite);
  const auto image = RenderImage(frame, {square.View()});
  double mass = 0, second = 0, reach = 0;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 48; ++x) {
      const double a = PixelOf(frame, image, x, y, hider::kChanA);
      if (a == 0.0) continue;
      const double dx = x + 0.5 - 24.0, dy = y + 0.5 - 24.0;
      mass += a;
      second += a * (dx * dx + dy * dy);
      // The pixel's nearest point to the centre.
      const double nx = std::max(0.0, std::abs(dx) - 0.5), ny = std::max(0.0, std::abs(dy) - 0.5);
      reach = std::max(reach, std::hypot(nx, ny));
    }
  EXPECT_NEAR(mass, 16.0, 0.02 * 16.0);
  EXPECT_LE(reach, 6.0 + 2.0 * std::sqrt(2.0) + 1e-3);
  EXPECT_GE(reach, 6.0);
  // Pixel means add the box's 1/12 per axis to the second moment.
  const double expected = 36.0 / 2.0 + 2.0 * 16.0 / 12.0 + 2.0 / 12.0;
  EXPECT_NEAR(second / mass, expected, 0.03 * expected);
}

}  // namespace
