// The bucket's fast paths against the plain ones they replace, side by
// side in one run: the early depth reject (on against off) never changes a
// sample, and the filter footprint (the strata of each neighbour pixel
// inside the support) loses no weight against a sum over every sample of
// the neighbour pixels computed here from the filter itself.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "hider/bucket.h"
#include "hider/frame.h"
#include "hider/sampler.h"
#include "hider/shaded_grid.h"

namespace {

hider::FrameOptions Options(int samples, const char* filter, float width, int bucketSize = 16) {
  hider::FrameOptions o;
  o.xResolution = 48;
  o.yResolution = 40;
  o.xSamples = o.ySamples = samples;
  o.filter = {filter, width, width};
  o.bucketSize = bucketSize;
  return o;
}

// A jittered grid of n x n micropolygons of `size` pixels from (x0, y0),
// depth z0 + slope * (i - j) (tilted, so layers interpenetrate), colour from
// the seed, opacity `opacity`.
hider::ShadedGridStorage Layer(float x0, float y0, int n, float size, float z0, float slope,
                               float opacity, unsigned seed) {
  hider::ShadedGridStorage g;
  g.Resize(n, n);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const std::size_t k = std::size_t(j * (n + 1) + i);
      const float jx = hider::UnitFloat(hider::HashPixel(i, j, seed, 0)) - 0.5f;
      const float jy = hider::UnitFloat(hider::HashPixel(i, j, seed, 1)) - 0.5f;
      g.x[k] = x0 + size * (float(i) + 0.6f * jx);
      g.y[k] = y0 + size * (float(j) + 0.6f * jy);
      g.z[k] = z0 + slope * float(i - j);
      const float c = hider::UnitFloat(hider::HashPixel(i, j, seed, 2));
      g.SetColor(k, c * opacity, 0.5f * opacity, (1.0f - c) * opacity);
      g.SetOpacity(k, opacity, opacity, opacity);
    }
  return g;
}

// Every bucket of the frame resolved with the depth reject on and off: the
// blocks (colour, alpha and depth of every pixel; with one sample per
// pixel and a 1-pixel box filter, every sample) must be the same bits.
void ExpectRejectChangesNothing(const hider::FrameOptions& opt,
                                const std::vector<hider::ShadedGridStorage>& grids,
                                bool expectRejects) {
  const hider::Frame frame(opt);
  hider::Bucket on(frame), off(frame);
  off.SetDepthReject(false);
  hider::PixelBlock a, b;
  std::uint64_t rejects = 0;
  for (int by = 0; by < frame.BucketsY(); ++by)
    for (int bx = 0; bx < frame.BucketsX(); ++bx) {
      on.Reset(bx, by);
      off.Reset(bx, by);
      for (const auto& g : grids) {
        on.Insert(g.View());
        off.Insert(g.View());
      }
      rejects += on.Stats().depthRejects;
      EXPECT_EQ(off.Stats().depthRejects, 0u);
      EXPECT_LE(on.Stats().samplesTested, off.Stats().samplesTested);
      on.Resolve(a);
      off.Resolve(b);
      ASSERT_EQ(a.data.size(), b.data.size());
      EXPECT_EQ(std::memcmp(a.data.data(), b.data.data(), a.data.size() * sizeof(float)), 0)
          << "bucket " << bx << "," << by;
    }
  if (expectRejects) {
    EXPECT_GT(rejects, 0u);
  }
}

TEST(DepthReject, NeverChangesASampleOpaqueLayersInAnyOrder) {
  std::vector<hider::ShadedGridStorage> grids;
  // Front to back (the reject's case), back to front, and ties: two layers
  // at the same depth (the first inserted keeps the sample) and layers
  // crossing each other.
  const float depths[] = {2.0f, 3.0f, 3.0f, 2.5f, 1.5f, 4.0f, 2.0f};
  for (int l = 0; l < 7; ++l)
    grids.push_back(Layer(-2.0f + 0.3f * float(l), -2.0f + 0.2f * float(l), 60, 0.7f, depths[l],
                          l % 2 ? 0.004f : 0.0f, 1.0f, 100u + unsigned(l)));
  for (int samples : {1, 2, 3, 4}) {
    SCOPED_TRACE(samples);
    ExpectRejectChangesNothing(Options(samples, "box", 1.0f), grids, true);
    ExpectRejectChangesNothing(Options(samples, "gaussian", 2.0f), grids, true);
  }
}

TEST(DepthReject, NeverChangesASampleWithTransparencyAndTinyMicropolygons) {
  std::vector<hider::ShadedGridStorage> grids;
  grids.push_back(Layer(0.0f, 0.0f, 100, 0.45f, 5.0f, 0.0f, 1.0f, 7u));
  grids.push_back(Layer(1.0f, 0.5f, 100, 0.45f, 4.0f, 0.002f, 0.5f, 8u));  // transparent, in front
  grids.push_back(Layer(0.5f, 1.0f, 100, 0.45f, 6.0f, 0.0f, 0.5f, 9u));    // transparent, behind
  grids.push_back(
      Layer(0.2f, 0.1f, 100, 0.45f, 5.0f, 0.0f, 1.0f, 10u));  // opaque, tied with the first
  grids.push_back(
      Layer(0.3f, 0.3f, 120, 0.35f, 7.0f, 0.0f, 1.0f, 11u));  // opaque, behind everything
  for (int samples : {1, 2, 4}) {
    SCOPED_TRACE(samples);
    ExpectRejectChangesNothing(Options(samples, "box", 1.0f), grids, true);
  }
}

TEST(DepthReject, NeverChangesASampleAtLargeOrMixedDepths) {
  // Depths far from 1 and spanning a wide range in one micropolygon, where
  // the reject's margin matters; a huge micropolygon over the whole frame.
  std::vector<hider::ShadedGridStorage> grids;
  grids.push_back(Layer(-1.0f, -1.0f, 70, 0.8f, 1.0e6f, 100.0f, 1.0f, 21u));
  grids.push_back(Layer(-1.0f, -1.0f, 70, 0.8f, 1.0e6f, -100.0f, 1.0f, 22u));
  grids.push_back(Layer(-1.0f, -1.0f, 70, 0.8f, 1.0e6f + 0.0625f, 0.0f, 1.0f, 23u));
  grids.push_back(Layer(-10.0f, -10.0f, 1, 80.0f, 1.0e6f + 1.0f, 0.0f, 1.0f, 24u));
  grids.push_back(Layer(-1.0f, -1.0f, 70, 0.8f, 1.0e-3f, 1.0e-6f, 1.0f, 25u));
  grids.push_back(Layer(-1.0f, -1.0f, 70, 0.8f, 1.0e-3f, 0.0f, 1.0f, 26u));
  ExpectRejectChangesNothing(Options(2, "box", 1.0f), grids, true);
  ExpectRejectChangesNothing(Options(4, "box", 1.0f), grids, true);
}

// A plane over the left part of the frame (x < kEdge; the frame is 48
// wide) whose red is its raster x (smooth shading: a sample's red is its own
// x, to float rounding), filtered with every filter kind, width and
// PixelSamples, against the filter applied here to every sample of the
// (2 margin + 1)^2 neighbour pixels, a sample right of the edge adding its
// weight and nothing else: the footprint may skip only samples outside the
// support, and the pixels and buckets left empty come out +0.
TEST(FilterFootprint, SkipsOnlySamplesOutsideTheSupportForEveryFilter) {
  const char* kinds[] = {"box",  "triangle", "catmull-rom",     "gaussian",
                         "sinc", "mitchell", "blackman-harris", "separable-catmull-rom",
                         "disk", "bessel"};
  const float widths[] = {1.0f, 1.5f, 2.0f, 3.0f, 4.0f};
  constexpr float kEdge = 30.37f;
  hider::ShadedGridStorage plane;
  const int n = 70;
  plane.Resize(n, n);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const std::size_t k = std::size_t(j * (n + 1) + i);
      plane.x[k] = i == n ? kEdge : -6.0f + float(i) * ((kEdge + 6.0f) / float(n));
      plane.y[k] = -6.0f + float(j);
      plane.z[k] = 1.0f;
      plane.SetColor(k, plane.x[k], 0.5f, 0.25f);
      plane.SetOpacity(k, 1.0f, 1.0f, 1.0f);
    }
  for (const char* kind : kinds)
    for (float width : widths)
      for (int samples : {1, 3, 4}) {
        SCOPED_TRACE(std::string(kind) + " " + std::to_string(width) + " " +
                     std::to_string(samples));
        const hider::FrameOptions opt = Options(samples, kind, width, 8);
        const hider::Frame frame(opt);
        const hider::PixelFilter& filter = frame.Filter();
        const int mx = filter.MarginX(), my = filter.MarginY();
        std::vector<hider::PixelSample> ps(std::size_t(samples * samples));
        hider::Bucket bucket(frame);
        hider::PixelBlock block;
        for (int by = 0; by < frame.BucketsY(); ++by)
          for (int bx = 0; bx < frame.BucketsX(); ++bx) {
            bucket.Reset(bx, by);
            bucket.Insert(plane.View());
            bucket.Resolve(block);
            for (int py = block.rect.y0; py < block.rect.y1; ++py)
              for (int px = block.rect.x0; px < block.rect.x1; ++px) {
                double sum = 0.0, weights = 0.0, absWeights = 0.0, alpha = 0.0;
                bool nearEdge = false;
                for (int qy = py - my; qy <= py + my; ++qy)
                  for (int qx = px - mx; qx <= px + mx; ++qx) {
                    frame.Sampler().GeneratePositions(qx, qy, ps.data());
                    for (const hider::PixelSample& s : ps) {
                      const float dx = s.x - (float(px) + 0.5f), dy = s.y - (float(py) + 0.5f);
                      if (dx < -filter.HalfX() || dx >= filter.HalfX() || dy < -filter.HalfY() ||
                          dy >= filter.HalfY())
                        continue;
                      const double w = filter.Separable()
                                           ? double(filter.WeightX(dx)) * double(filter.WeightY(dy))
                                           : double(filter.Weight(dx, dy));
                      const bool covered = s.x < kEdge;
                      nearEdge = nearEdge || std::abs(s.x - kEdge) < 1e-4f;
                      sum += covered ? w * double(s.x) : 0.0;
                      alpha += covered ? w : 0.0;
                      weights += w;
                      absWeights += std::abs(w);
                    }
                  }
                // No sample in the support (a radial filter 1 pixel wide, one
                // sample per pixel): the pixel stays 0.
                if (nearEdge)
                  continue;  // which side a sample on the edge takes is the coverage tests'
                             // business
                if (weights == 0.0) {
                  ASSERT_EQ(block.At(px, py, hider::kChanA), 0.0f) << px << "," << py;
                  continue;
                }
                // Float rounding of sums of values up to 64, amplified where
                // negative lobes cancel.
                const double tolerance = 2e-4 * absWeights / std::abs(weights);
                ASSERT_NEAR(block.At(px, py, hider::kChanR), sum / weights, tolerance)
                    << px << "," << py;
                ASSERT_NEAR(block.At(px, py, hider::kChanA), alpha / weights,
                            1e-5 * absWeights / std::abs(weights))
                    << px << "," << py;
                if (alpha == 0.0 && filter.NonNegative()) {
                  ASSERT_EQ(std::signbit(block.At(px, py, hider::kChanR)), false)
                      << px << "," << py;
                  ASSERT_EQ(block.At(px, py, hider::kChanR), 0.0f) << px << "," << py;
                }
                if (float(px) > kEdge) {
                  ASSERT_EQ(block.At(px, py, hider::kChanZ), std::numeric_limits<float>::infinity())
                      << px << "," << py;
                }
              }
          }
      }
}

}  // namespace

namespace {

// NonNegative (which lets Resolve skip a bucket nothing reached) against the
// filter's exact values on a fine lattice over its support; and an empty
// bucket resolves to +0 with depth +infinity for every filter, whichever
// path it takes.
TEST(FilterFootprint, NonNegativeAgreesWithTheFilterAndEmptyBucketsResolveToZero) {
  const char* kinds[] = {"box",  "triangle", "catmull-rom",     "gaussian",
                         "sinc", "mitchell", "blackman-harris", "separable-catmull-rom",
                         "disk", "bessel"};
  for (const char* kind : kinds)
    for (float width : {1.0f, 2.0f, 4.0f}) {
      SCOPED_TRACE(std::string(kind) + " " + std::to_string(width));
      const hider::Frame frame(Options(2, kind, width, 8));
      const hider::PixelFilter& filter = frame.Filter();
      // Lobes below zero (exact values), and any tabulated weight below
      // zero (what Resolve adds), on a lattice over the support.
      bool lobes = false, tabulated = false;
      for (int j = -200; j < 200; ++j)
        for (int i = -200; i < 200; ++i) {
          const float x = filter.HalfX() * float(i) / 200.0f,
                      y = filter.HalfY() * float(j) / 200.0f;
          if (filter.Evaluate(x, y) < -1e-4f) lobes = true;
          const float w =
              filter.Separable() ? filter.WeightX(x) * filter.WeightY(y) : filter.Weight(x, y);
          if (w < 0.0f) tabulated = true;
        }
      if (filter.NonNegative()) {
        EXPECT_FALSE(tabulated);
      }
      if (lobes) {
        EXPECT_FALSE(filter.NonNegative());
      }
      const std::string name = kind;
      if (name == "box" || name == "triangle" || name == "gaussian" || name == "disk") {
        EXPECT_TRUE(filter.NonNegative());
      }
      hider::Bucket bucket(frame);
      hider::PixelBlock block;
      bucket.Reset(1, 1);
      bucket.Resolve(block);
      for (int y = block.rect.y0; y < block.rect.y1; ++y)
        for (int x = block.rect.x0; x < block.rect.x1; ++x) {
          for (int c = 0; c < hider::kChanZ; ++c) ASSERT_EQ(block.At(x, y, c), 0.0f);
          ASSERT_EQ(block.At(x, y, hider::kChanZ), std::numeric_limits<float>::infinity());
        }
    }
}

}  // namespace

namespace {

// A bucket makes its samples only when something needs them, so a reused
// bucket must never show what the bucket before it held: after a covered
// bucket, the next one (nothing inserted) is empty whichever Resolve path
// the filter takes, and an occlusion query there finds nothing in front.
TEST(LazySamples, AReusedBucketThatNothingReachesHoldsNothingOfTheLastOne) {
  for (const char* kind : {"gaussian", "catmull-rom"}) {
    SCOPED_TRACE(kind);
    const hider::Frame frame(Options(4, kind, 2.0f, 8));
    hider::Bucket bucket(frame);
    hider::PixelBlock block;
    // Bucket (0, 0), covered by an opaque square over its whole sample region.
    bucket.Reset(0, 0);
    const hider::ShadedGridStorage cover = Layer(-4.0f, -4.0f, 8, 4.0f, 1.0f, 0.0f, 1.0f, 7);
    bucket.Insert(cover.View());
    bucket.Resolve(block);
    ASSERT_GT(block.At(2, 2, hider::kChanA), 0.5f);
    float x0, y0, x1, y1;
    // Bucket (2, 2): nothing inserted. Its samples have the same indices as
    // bucket (0, 0)'s.
    bucket.Reset(2, 2);
    bucket.SampleRegion(&x0, &y0, &x1, &y1);
    EXPECT_FALSE(bucket.Occluded(x0, y0, x1, y1, 100.0f));
    bucket.Resolve(block);
    for (int y = block.rect.y0; y < block.rect.y1; ++y)
      for (int x = block.rect.x0; x < block.rect.x1; ++x) {
        for (int c = 0; c < hider::kChanZ; ++c) ASSERT_EQ(block.At(x, y, c), 0.0f) << x << "," << y;
        ASSERT_EQ(block.At(x, y, hider::kChanZ), std::numeric_limits<float>::infinity());
      }
    // And without the query, straight to Resolve.
    bucket.Reset(0, 0);
    bucket.Insert(cover.View());
    bucket.Resolve(block);
    bucket.Reset(2, 2);
    bucket.Resolve(block);
    for (int y = block.rect.y0; y < block.rect.y1; ++y)
      for (int x = block.rect.x0; x < block.rect.x1; ++x)
        for (int c = 0; c < hider::kChanZ; ++c) ASSERT_EQ(block.At(x, y, c), 0.0f) << x << "," << y;
  }
}

}  // namespace
