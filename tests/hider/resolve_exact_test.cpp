// Resolve's fast paths (separable weights tabulated four at a time per
// bucket, the filter footprint, neighbouring pixels filtered two at a time)
// against a plain float sum written here from the rules in bucket.h: each
// pixel's weighted sum over every sample of its neighbour pixels inside the
// filter's support, in the order pixel row, pixel, stratum row, stratum,
// must come out the same bits. Occluded (four samples at a time) against a
// scan of every sample of the bucket written the same way.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "hider/bucket.h"
#include "hider/filter.h"
#include "hider/frame.h"
#include "hider/sampler.h"
#include "hider/shaded_grid.h"
#include "tests/hider/test_scenes.h"

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

const char* const kKinds[] = {"box",  "triangle", "catmull-rom",     "gaussian",
                              "sinc", "mitchell", "blackman-harris", "separable-catmull-rom",
                              "disk", "bessel"};

bool SameBits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// WeightX4 / WeightY4 against WeightX / WeightY, offsets over and past the
// support (its ends exactly included), per lane with a different centre.
TEST(ResolveExact, FourWeightsAtOnceAreTheScalarOnes) {
  for (const char* kind : kKinds)
    for (float width : {1.0f, 1.5f, 2.0f, 3.3f, 4.0f, 6.4894f}) {
      const auto filter = hider::PixelFilter::Create({kind, width, 0.5f * width + 1.0f});
      ASSERT_TRUE(filter);
      if (!filter->Separable()) continue;
      SCOPED_TRACE(std::string(kind) + " " + std::to_string(width));
      std::vector<float> xs;
      for (int i = -5000; i <= 5000; ++i) xs.push_back(float(i) * (width / 4000.0f));
      for (float h : {filter->HalfX(), filter->HalfY()})
        for (float e : {h, -h, std::nextafter(h, 0.0f), std::nextafter(-h, 0.0f), std::nextafter(h, 1e9f),
                        std::nextafter(-h, -1e9f), 0.0f, -0.0f, 1e30f, -1e30f})
          xs.push_back(e);
      while (xs.size() % 4) xs.push_back(0.25f);
      for (std::size_t k = 0; k + 4 <= xs.size(); k += 4) {
        // x = position - centre: positions around pixel centres k / 4 + 0.5.
        float pos[4], centre[4], wx[4], wy[4];
        for (int l = 0; l < 4; ++l) {
          centre[l] = float(int(k % 64) + l) + 0.5f;
          pos[l] = xs[k + std::size_t(l)] + centre[l];
        }
        filter->WeightX4(pos, centre, wx);
        filter->WeightY4(pos, centre, wy);
        for (int l = 0; l < 4; ++l) {
          const float d = pos[l] - centre[l];
          ASSERT_TRUE(SameBits(wx[l], filter->WeightX(d))) << d << " " << wx[l] << " " << filter->WeightX(d);
          ASSERT_TRUE(SameBits(wy[l], filter->WeightY(d))) << d << " " << wy[l] << " " << filter->WeightY(d);
        }
      }
    }
}

// One opaque grid of one micropolygon per covered pixel, exactly on the
// pixel, constant shading: every sample strictly inside the pixel takes the
// micropolygon's colour (the mean of its corners, as bucket.h says).
struct Scene {
  int w = 0, h = 0;
  std::vector<hider::ShadedGridStorage> grids;
  std::vector<int> gridX, gridY;
  std::vector<char> covered;     // per pixel of [-4, w + 4) x [-4, h + 4)
  std::vector<float> colour;     // r g b per such pixel
  std::vector<float> depth;
  int Index(int px, int py) const { return (py + 4) * (w + 8) + (px + 4); }
  // Inserts into the bucket the grids on its sample pixels.
  void InsertInto(hider::Bucket& bucket) const {
    const hider::PixelRect sp = bucket.SamplePixels();
    for (std::size_t g = 0; g < grids.size(); ++g)
      if (gridX[g] >= sp.x0 && gridX[g] < sp.x1 && gridY[g] >= sp.y0 && gridY[g] < sp.y1)
        bucket.Insert(grids[g].View());
  }
};

Scene MakeScene(int w, int h, unsigned seed) {
  Scene sc;
  sc.w = w;
  sc.h = h;
  const std::size_t count = std::size_t(w + 8) * std::size_t(h + 8);
  sc.covered.assign(count, 0);
  sc.colour.assign(count * 3, 0.0f);
  sc.depth.assign(count, kInf);
  for (int py = -4; py < h + 4; ++py)
    for (int px = -4; px < w + 4; ++px) {
      // About two thirds covered: empty footprints, partly empty ones and full ones.
      if (hider::UnitFloat(hider::HashPixel(px + 8, py + 8, seed, 7)) < 0.35f) continue;
      hider::ShadedGridStorage g;
      g.Resize(1, 1);
      g.interpolation = hider::ShadingInterpolation::Constant;
      float c[4][3];
      for (int k = 0; k < 4; ++k) {
        const int i = k & 1, j = k >> 1;
        g.x[std::size_t(k)] = float(px + i);
        g.y[std::size_t(k)] = float(py + j);
        g.z[std::size_t(k)] = 1.0f + 0.01f * float(px + 2 * py + 20);
        for (int ch = 0; ch < 3; ++ch)
          c[k][ch] = hider::UnitFloat(hider::HashPixel(px + 8, py + 8, seed, unsigned(3 * k + ch)));
        g.SetColor(std::size_t(k), c[k][0], c[k][1], c[k][2]);
        g.SetOpacity(std::size_t(k), 1.0f, 1.0f, 1.0f);
      }
      const int idx = sc.Index(px, py);
      sc.covered[std::size_t(idx)] = 1;
      sc.depth[std::size_t(idx)] = g.z[0];
      // Corners in the order v00, v10, v11, v01 (vertex k = i + 2 j).
      for (int ch = 0; ch < 3; ++ch)
        sc.colour[std::size_t(idx) * 3 + std::size_t(ch)] = 0.25f * ((c[0][ch] + c[1][ch]) + (c[3][ch] + c[2][ch]));
      sc.grids.push_back(std::move(g));
      sc.gridX.push_back(px);
      sc.gridY.push_back(py);
    }
  return sc;
}

void ExpectResolveIsThePlainSum(const Scene& sc, const char* kind, float width, int samples, int bucketSize) {
  hider::FrameOptions opt;
  opt.xResolution = sc.w;
  opt.yResolution = sc.h;
  opt.xSamples = opt.ySamples = samples;
  opt.filter = {kind, width, width};
  opt.bucketSize = bucketSize;
  const hider::Frame frame(opt);
  const hider::PixelFilter& filter = frame.Filter();
  const int mx = filter.MarginX(), my = filter.MarginY();
  ASSERT_LE(mx, 4);
  ASSERT_LE(my, 4);
  std::vector<hider::PixelSample> ps(std::size_t(samples * samples));
  hider::Bucket bucket(frame);
  hider::PixelBlock block;
  int checked = 0;
  for (int by = 0; by < frame.BucketsY(); ++by)
    for (int bx = 0; bx < frame.BucketsX(); ++bx) {
      bucket.Reset(bx, by);
      sc.InsertInto(bucket);
      bucket.Resolve(block);
      for (int py = block.rect.y0; py < block.rect.y1; ++py)
        for (int px = block.rect.x0; px < block.rect.x1; ++px) {
          const float cx = float(px) + 0.5f, cy = float(py) + 0.5f;
          float wsum = 0.0f, acc[4] = {0, 0, 0, 0}, zmin = kInf;
          bool onEdge = false;
          for (int qy = py - my; qy <= py + my; ++qy)
            for (int qx = px - mx; qx <= px + mx; ++qx) {
              frame.Sampler().GeneratePositions(qx, qy, ps.data());
              const int idx = sc.Index(qx, qy);
              const bool cov = sc.covered[std::size_t(idx)] != 0;
              for (const hider::PixelSample& s : ps) {
                // A sample on a pixel edge is on a micropolygon edge: which
                // side takes it is the coverage tests' business.
                if (s.x == std::floor(s.x) || s.y == std::floor(s.y)) onEdge = true;
                if (qx == px && qy == py && cov) zmin = sc.depth[std::size_t(idx)];
                const float dx = s.x - cx, dy = s.y - cy;
                if (dx < -filter.HalfX() || dx >= filter.HalfX() || dy < -filter.HalfY() || dy >= filter.HalfY())
                  continue;
                const float wt = filter.Separable() ? filter.WeightX(dx) * filter.WeightY(dy) : filter.Weight(dx, dy);
                wsum += wt;
                if (cov && wt != 0.0f) {
                  for (int ch = 0; ch < 3; ++ch) acc[ch] += wt * sc.colour[std::size_t(idx) * 3 + std::size_t(ch)];
                  acc[3] += wt * 1.0f;
                }
              }
            }
          if (onEdge) continue;
          ++checked;
          const float* got = &block.At(px, py, 0);
          for (int ch = 0; ch < 4; ++ch) {
            const float want = wsum != 0.0f ? acc[ch] / wsum : 0.0f;
            ASSERT_TRUE(SameBits(got[ch], want))
                << "pixel " << px << "," << py << " channel " << ch << ": " << got[ch] << " vs " << want;
          }
          ASSERT_TRUE(SameBits(got[hider::kChanZ], zmin)) << "pixel " << px << "," << py;
        }
    }
  EXPECT_GT(checked, sc.w * sc.h / 2);
}

TEST(ResolveExact, EveryFilterMatchesThePlainSumBitForBit) {
  const Scene sc = MakeScene(29, 23, 11u);
  for (const char* kind : kKinds)
    for (float width : {1.0f, 2.0f, 2.5f, 4.0f})
      for (int samples : {1, 2, 3, 4})
        for (int bucketSize : {5, 16}) {
          SCOPED_TRACE(std::string(kind) + " width " + std::to_string(width) + " samples " +
                       std::to_string(samples) + " bucket " + std::to_string(bucketSize));
          ExpectResolveIsThePlainSum(sc, kind, width, samples, bucketSize);
          if (HasFatalFailure()) return;
        }
}

// The footprint narrowed from each bucket's samples (strata columns and rows
// whose samples all fail the support test are left out) at more samples per
// pixel, where whole strata columns lie just outside integer half widths.
TEST(ResolveExact, FootprintFromTheSamplesMatchesThePlainSum) {
  const Scene sc = MakeScene(21, 17, 3u);
  for (const char* kind : {"gaussian", "box", "catmull-rom", "disk"})
    for (float width : {1.0f, 2.0f, 3.0f})
      for (int samples : {5, 8}) {
        SCOPED_TRACE(std::string(kind) + " width " + std::to_string(width) + " samples " + std::to_string(samples));
        ExpectResolveIsThePlainSum(sc, kind, width, samples, 6);
        if (HasFatalFailure()) return;
      }
}

// Occluded against its definition: every sample the bucket hides (those
// its filter can weigh for its own pixels) inside the rectangle holds an
// opaque point strictly nearer than zmin. Depths per
// covered pixel from the scene; rectangles whose samples include one on a
// pixel edge (whose owner is the coverage tests' business) are left out.
TEST(ResolveExact, OccludedIsThePlainScanOfTheSamples) {
  const Scene sc = MakeScene(29, 23, 5u);
  for (int samples : {1, 2, 3, 4}) {
    hider::FrameOptions opt;
    opt.xResolution = sc.w;
    opt.yResolution = sc.h;
    opt.xSamples = opt.ySamples = samples;
    opt.filter = {"gaussian", 2.0f, 2.0f};
    opt.bucketSize = 7;
    const hider::Frame frame(opt);
    hider::Bucket bucket(frame);
    std::vector<hider::PixelSample> ps(std::size_t(samples * samples));
    int checked = 0, occluded = 0;
    for (int by = 0; by < frame.BucketsY(); ++by)
      for (int bx = 0; bx < frame.BucketsX(); ++bx) {
        bucket.Reset(bx, by);
        const hider::PixelRect sp = bucket.SamplePixels();
        sc.InsertInto(bucket);
        for (int q = 0; q < 300; ++q) {
          const unsigned seed = unsigned(q * 131 + bx * 17 + by * 7 + samples);
          auto u = [&](unsigned k) { return hider::UnitFloat(hider::HashPixel(bx, by, seed, k)); };
          // Rectangles from a fraction of a pixel to past the bucket, some empty.
          const float x0 = float(sp.x0) - 1.5f + u(0) * float(sp.Width() + 2);
          const float y0 = float(sp.y0) - 1.5f + u(1) * float(sp.Height() + 2);
          const float x1 = x0 + (u(2) < 0.1f ? -0.5f : u(3) * u(3) * float(sp.Width()));
          const float y1 = y0 + (u(4) < 0.1f ? -0.5f : u(5) * u(5) * float(sp.Height()));
          const float zmin = u(6) < 0.2f ? 1e30f : 1.0f + 0.01f * float(int(u(7) * 90.0f));
          bool want = true, onEdge = false;
          if (!(x1 >= x0) || !(y1 >= y0)) want = false;
          // The bucket hides only the samples the filter can weigh for its
          // own pixels: a stratum [a, a + 1 / n) within the half width (1)
          // of one of their centres, or inside one of them; the rest of the
          // margin is its neighbours'.
          const hider::PixelRect own = frame.BucketPixels(bx, by);
          auto live = [&](int p, int i, int lo, int hi) {
            const double a = double(p) + double(i) / samples, b = a + 1.0 / samples;
            return (p >= lo && p < hi) || (b >= double(lo) + 0.5 - 1.0 - 1e-3 && a < double(hi) - 0.5 + 1.0 + 1e-3);
          };
          for (int py = sp.y0; py < sp.y1 && want; ++py)
            for (int px = sp.x0; px < sp.x1 && want; ++px) {
              frame.Sampler().GeneratePositions(px, py, ps.data());
              for (int k = 0; k < samples * samples; ++k) {
                const hider::PixelSample& s = ps[std::size_t(k)];
                if (!live(px, k % samples, own.x0, own.x1) || !live(py, k / samples, own.y0, own.y1)) continue;
                if (s.x < x0 || s.x > x1 || s.y < y0 || s.y > y1) continue;
                if (s.x == std::floor(s.x) || s.y == std::floor(s.y)) onEdge = true;
                const float z = sc.depth[std::size_t(sc.Index(px, py))];
                if (!(z < zmin)) want = false;
              }
            }
          // A rectangle that misses the bucket's samples entirely is occluded either way.
          if (onEdge) continue;
          ++checked;
          occluded += want ? 1 : 0;
          ASSERT_EQ(bucket.Occluded(x0, y0, x1, y1, zmin), want)
              << "bucket " << bx << "," << by << " rect " << x0 << "," << y0 << " " << x1 << "," << y1 << " z " << zmin;
        }
      }
    EXPECT_GT(checked, 1000);
    EXPECT_GT(occluded, checked / 20);
    EXPECT_LT(occluded, checked - checked / 20);
  }
}

// Occluded keeps a bound per sample pixel between queries and finds it
// again only when it does not settle one: with opaque rectangles inserted
// between the queries, each nearer than the last, every answer is the scan
// of every sample's (SetOcclusionBounds(false)), rectangles from a part of
// a pixel to past the bucket, depths in front of, between and behind the
// layers.
TEST(ResolveExact, OcclusionBoundsAnswerAsTheScanBetweenInserts) {
  const float color[3] = {0.5f, 0.25f, 0.125f}, opaque[3] = {1, 1, 1};
  for (int samples : {1, 3, 8}) {
    hider::FrameOptions opt;
    opt.xResolution = 48;
    opt.yResolution = 40;
    opt.xSamples = opt.ySamples = samples;
    opt.filter = {"gaussian", 2.0f, 2.0f};
    opt.bucketSize = 16;
    const hider::Frame frame(opt);
    hider::Bucket bounded(frame), scanned(frame);
    scanned.SetOcclusionBounds(false);
    int checked = 0, occluded = 0;
    for (int by = 0; by < frame.BucketsY(); ++by)
      for (int bx = 0; bx < frame.BucketsX(); ++bx) {
        bounded.Reset(bx, by);
        scanned.Reset(bx, by);
        const hider::PixelRect sp = bounded.SamplePixels();
        const float w = float(sp.Width()), h = float(sp.Height());
        for (int layer = 0; layer < 12; ++layer) {
          auto u = [&](unsigned k) { return hider::UnitFloat(hider::HashPixel(bx, by, unsigned(layer * 977 + samples), k)); };
          // Every fourth layer covers the whole sample region, the others a part.
          const bool whole = layer % 4 == 3;
          const float rx0 = whole ? float(sp.x0) - 1.0f : float(sp.x0) - 1.0f + u(0) * w;
          const float ry0 = whole ? float(sp.y0) - 1.0f : float(sp.y0) - 1.0f + u(1) * h;
          const float rx1 = whole ? float(sp.x1) + 1.0f : rx0 + 0.3f + u(2) * w;
          const float ry1 = whole ? float(sp.y1) + 1.0f : ry0 + 0.3f + u(3) * h;
          const float z = 20.0f - 1.5f * float(layer);
          const hider::ShadedGridStorage g = hidertest::Rectangle(rx0, ry0, rx1, ry1, z, 3, 2, color, opaque);
          bounded.Insert(g.View());
          scanned.Insert(g.View());
          for (int q = 0; q < 40; ++q) {
            auto v = [&](unsigned k) { return u(16 + unsigned(q) * 8 + k); };
            const float x0 = float(sp.x0) - 1.5f + v(0) * (w + 2.0f);
            const float y0 = float(sp.y0) - 1.5f + v(1) * (h + 2.0f);
            const float x1 = x0 + v(2) * v(2) * (w + 2.0f);
            const float y1 = y0 + v(3) * v(3) * (h + 2.0f);
            const float zmin = z - 3.0f + v(4) * 30.0f;
            const bool want = scanned.Occluded(x0, y0, x1, y1, zmin);
            ASSERT_EQ(bounded.Occluded(x0, y0, x1, y1, zmin), want)
                << samples << " samples, bucket " << bx << "," << by << ", layer " << layer << ", rect " << x0
                << "," << y0 << " " << x1 << "," << y1 << " z " << zmin;
            ++checked;
            occluded += want ? 1 : 0;
          }
        }
      }
    EXPECT_GT(occluded, checked / 10) << samples;
    EXPECT_LT(occluded, checked - checked / 10) << samples;
  }
}

}  // namespace
