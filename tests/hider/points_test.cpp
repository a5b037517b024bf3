// The hider's point path (Bucket::InsertPoints): a points grid's vertices
// are raster-space disks, a sample strictly inside one is covered with that
// vertex's values, nearer disks win, transparent ones composite.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/hider/test_scenes.h"

namespace {

using hidertest::BoxOptions;

// n points: centre (x, y), depth z, radius r, colour (premultiplied) and opacity o (grey).
struct Disk {
  float x, y, z, r, c, o;
};

hider::ShadedGridStorage Points(const std::vector<Disk>& disks) {
  hider::ShadedGridStorage g;
  g.Resize(int(disks.size()) - 1, 0);
  g.radius.resize(disks.size());
  for (size_t k = 0; k < disks.size(); ++k) {
    g.x[k] = disks[k].x;
    g.y[k] = disks[k].y;
    g.z[k] = disks[k].z;
    g.radius[k] = disks[k].r;
    g.SetColor(k, disks[k].c, disks[k].c, disks[k].c);
    g.SetOpacity(k, disks[k].o, disks[k].o, disks[k].o);
  }
  return g;
}

double Sum(const hider::Frame& frame, const std::vector<float>& image, int c) {
  double sum = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) sum += hidertest::PixelOf(frame, image, x, y, c);
  return sum;
}

TEST(PointsHider, DisksCoverTheirArea) {
  // Three disjoint disks spanning bucket edges, one too small for any sample.
  const hider::Frame frame(BoxOptions(64, 64, 4));
  auto g = Points({{15.3f, 16.2f, 1, 9.0f, 1, 1}, {45.1f, 40.7f, 2, 12.5f, 1, 1}, {5.5f, 55.5f, 1, 0.0f, 1, 1}});
  const auto image = hidertest::RenderImage(frame, {g.View()});
  const double area = std::numbers::pi * (9.0 * 9.0 + 12.5 * 12.5);
  // Boundary 2 pi (9 + 12.5) pixels: 5 sigma of the stratified estimate (see tests/pipeline/curves_points_test.cpp).
  EXPECT_NEAR(Sum(frame, image, hider::kChanA), area, 5.0 * std::sqrt(2 * std::numbers::pi * 21.5) / 16.0);
}

TEST(PointsHider, NearerDiskWinsAndTransparentOnesComposite) {
  const hider::Frame frame(BoxOptions(64, 64, 4));
  // An opaque grey 0.2 disk at depth 2 under an opaque 1.0 disk at depth 1 (inserted second):
  // the centre shows 1.0. A half-transparent disk (colour 0.5 premultiplied, opacity 0.5) in
  // front of the grey one elsewhere gives 0.5 + 0.5 * 0.2.
  auto g = Points({{20, 20, 2, 10, 0.2f, 1}, {20, 20, 1, 4, 1.0f, 1}, {40, 40, 2, 10, 0.2f, 1}, {40, 40, 1, 4, 0.5f, 0.5f}});
  const auto image = hidertest::RenderImage(frame, {g.View()});
  EXPECT_FLOAT_EQ(hidertest::PixelOf(frame, image, 20, 20, hider::kChanR), 1.0f);
  EXPECT_FLOAT_EQ(hidertest::PixelOf(frame, image, 26, 20, hider::kChanR), 0.2f);
  EXPECT_NEAR(hidertest::PixelOf(frame, image, 40, 40, hider::kChanR), 0.6f, 1e-6);
  EXPECT_FLOAT_EQ(hidertest::PixelOf(frame, image, 40, 40, hider::kChanA), 1.0f);
}

TEST(PointsHider, NonFiniteOrZeroRadiusCoversNothing) {
  const hider::Frame frame(BoxOptions(64, 64, 4));
  auto g = Points({{20, 20, 1, NAN, 1, 1}, {30, 30, 1, 0, 1, 1}, {NAN, 30, 1, 5, 1, 1}, {40, 40, -1, 5, 1, 1}});
  const auto image = hidertest::RenderImage(frame, {g.View()});
  EXPECT_EQ(Sum(frame, image, hider::kChanA), 0.0);
}

}  // namespace
