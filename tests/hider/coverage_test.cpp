// Coverage: shapes of known area give that summed alpha.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/hider/test_scenes.h"

namespace {

using hidertest::BoxOptions;

double SumAlpha(const hider::Frame& frame, const std::vector<float>& image) {
  double sum = 0;
  const hider::PixelRect r = frame.CropPixels();
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x) sum += hidertest::PixelOf(frame, image, x, y, hider::kChanA);
  return sum;
}

TEST(Coverage, RasterDiskAreaWithinHalfPercent) {
  const hider::Frame frame(BoxOptions(64, 64, 4));
  const double radius = 20.0;
  auto disk = hidertest::PolarDisk(32.3, 31.7, radius, 512, 40);
  const auto image = hidertest::RenderImage(frame, {disk.View()});
  const double area = std::numbers::pi * radius * radius;
  EXPECT_NEAR(SumAlpha(frame, image), area, 0.005 * area);
}

TEST(Coverage, SmallDiskAreaWithinHalfPercent) {
  // A disk only a few pixels across: stratification keeps the error small.
  const hider::Frame frame(BoxOptions(32, 32, 4));
  const double radius = 6.0;
  auto disk = hidertest::PolarDisk(15.1, 16.4, radius, 256, 16);
  const auto image = hidertest::RenderImage(frame, {disk.View()});
  const double area = std::numbers::pi * radius * radius;
  EXPECT_NEAR(SumAlpha(frame, image), area, 0.005 * area);
}

// A tilted disk in camera space, projected with a pinhole camera; the
// expected area is the shoelace area of its finely sampled projected rim.
TEST(Coverage, PerspectiveDiskMatchesProjectedArea) {
  const int res = 96;
  const hider::Frame frame(BoxOptions(res, res, 4));
  const double focal = 60.0;  // pixels
  const double centre[3] = {0.4, -0.3, 6.0};
  const double radius = 2.0;
  const double tilt = 50.0 * std::numbers::pi / 180.0;  // about the x axis
  auto project = [&](double r, double theta, double* xr, double* yr, double* zc) {
    const double lx = r * std::cos(theta), ly = r * std::sin(theta);
    const double px = centre[0] + lx;
    const double py = centre[1] + ly * std::cos(tilt);
    const double pz = centre[2] + ly * std::sin(tilt);
    *xr = res / 2.0 + focal * px / pz;
    *yr = res / 2.0 - focal * py / pz;
    *zc = pz;
  };
  const int nu = 720, nv = 60;
  hider::ShadedGridStorage g;
  g.Resize(nu, nv);
  for (int j = 0; j <= nv; ++j) {
    for (int i = 0; i <= nu; ++i) {
      const std::size_t k = std::size_t(j * (nu + 1) + i);
      double xr, yr, zc;
      project(radius * j / nv, 2.0 * std::numbers::pi * (i == nu ? 0 : i) / nu, &xr, &yr, &zc);
      g.x[k] = float(xr);
      g.y[k] = float(yr);
      g.z[k] = float(zc);
      g.SetColor(k, 1, 1, 1);
    }
  }
  const auto image = hidertest::RenderImage(frame, {g.View()});
  // Independent expected area: shoelace over 200000 rim points.
  const int m = 200000;
  double area = 0;
  double px0, py0, pz0;
  project(radius, 0.0, &px0, &py0, &pz0);
  double prevX = px0, prevY = py0;
  for (int k = 1; k <= m; ++k) {
    double x, y, z;
    project(radius, 2.0 * std::numbers::pi * k / m, &x, &y, &z);
    area += prevX * y - x * prevY;
    prevX = x;
    prevY = y;
  }
  area = std::abs(area) * 0.5;
  EXPECT_GT(area, 300.0);  // the disk is large enough to measure
  EXPECT_NEAR(SumAlpha(frame, image), area, 0.005 * area);
}

TEST(Coverage, DegenerateAndNonFiniteMicropolygonsAreSkipped) {
  const hider::Frame frame(BoxOptions(16, 16, 2));
  hider::ShadedGridStorage g;
  g.Resize(3, 1);
  // A row of quads: one collapsed to a point, one to a line, one with NaN.
  const float xs[8] = {2, 2, 6, 10, 2, 2, 6, NAN};
  const float ys[8] = {2, 2, 2, 2, 2, 2, 2, 8};
  for (int k = 0; k < 8; ++k) {
    g.x[std::size_t(k)] = xs[k];
    g.y[std::size_t(k)] = ys[k];
  }
  const auto image = hidertest::RenderImage(frame, {g.View()});
  EXPECT_EQ(SumAlpha(frame, image), 0.0);
}

TEST(Coverage, HugeMicropolygonCoversEverythingOnce) {
  // One micropolygon far larger than the image (raster 1e30): every sample
  // inside, nothing overflows.
  const hider::Frame frame(BoxOptions(16, 16, 2));
  hider::ShadedGridStorage g;
  g.Resize(1, 1);
  g.x = {-1e30f, 1e30f, -1e30f, 1e30f};
  g.y = {-1e30f, -1e30f, 1e30f, 1e30f};
  const auto image = hidertest::RenderImage(frame, {g.View()});
  EXPECT_EQ(SumAlpha(frame, image), 256.0);
}

TEST(Coverage, BowtieCoversTheUnionOfItsTriangles) {
  // Vertices (0,0)=(2,2) (1,0)=(10,2) (0,1)=(10,10) (1,1)=(2,10): the quad
  // v00 v10 v11 v01 crosses itself. Split along v00-v11 it is the triangles
  // (2,2)(10,2)(2,10) and (2,2)(2,10)(10,10), area 32 each, overlapping in
  // (2,2)(6,6)(2,10), area 16: the union is 48.
  const hider::Frame frame(BoxOptions(16, 16, 4));
  hider::ShadedGridStorage g;
  g.Resize(1, 1);
  g.x = {2, 10, 10, 2};
  g.y = {2, 2, 10, 10};
  const auto image = hidertest::RenderImage(frame, {g.View()});
  EXPECT_NEAR(SumAlpha(frame, image), 48.0, 0.02 * 48.0);
}

}  // namespace

namespace {

// Keeps (u, v) inside the disk of radius r about (0.5, 0.5).
class DiskMask final : public reyes::SampleMask {
 public:
  explicit DiskMask(double r) : r_(r) {}
  bool Keeps(float u, float v) const override {
    const double du = u - 0.5, dv = v - 0.5;
    return du * du + dv * dv < r_ * r_;
  }

 private:
  double r_;
};

TEST(Coverage, MaskIsTestedPerSampleInsideOneMicropolygon) {
  // One micropolygon over the whole 64 x 64 image with u, v running 0..1
  // across it and a mask keeping the disk of radius 0.35 in (u, v): the
  // covered area is the disk's (a per-micropolygon decision would give all
  // or nothing), and the same grid without the mask covers everything.
  const hider::Frame frame(BoxOptions(64, 64, 4));
  hider::ShadedGridStorage g;
  g.Resize(1, 1);
  const float xs[4] = {0, 64, 0, 64}, ys[4] = {0, 0, 64, 64};
  for (std::size_t k = 0; k < 4; ++k) {
    g.x[k] = xs[k];
    g.y[k] = ys[k];
    g.SetColor(k, 1, 1, 1);
  }
  const auto full = hidertest::RenderImage(frame, {g.View()});
  EXPECT_NEAR(SumAlpha(frame, full), 64.0 * 64.0, 1e-3);
  g.mask = std::make_shared<DiskMask>(0.35);
  g.maskU = {0, 1, 0, 1};
  g.maskV = {0, 0, 1, 1};
  const auto masked = hidertest::RenderImage(frame, {g.View()});
  const double area = std::numbers::pi * std::pow(0.35 * 64.0, 2);
  // 16 stratified samples per pixel along a 141-pixel outline: 0.5%.
  EXPECT_NEAR(SumAlpha(frame, masked), area, 0.005 * area);
  EXPECT_EQ(hidertest::PixelOf(frame, masked, 32, 32, hider::kChanA), 1.0f);
  EXPECT_EQ(hidertest::PixelOf(frame, masked, 2, 2, hider::kChanA), 0.0f);
}

}  // namespace
