// The bucket against a brute-force hider written from the rules in
// bucket.h: every sample tested against every triangle of every
// micropolygon, no bounds, no culling, no early outs. With one sample per
// pixel and a 1-pixel box filter a pixel is its sample, so opaque grids must
// give the same bits; grids straddle the bucket so that skipped rows and
// micropolygons are exercised, and include vertices on sample positions,
// zero-area and bow-tie micropolygons.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "hider/bucket.h"
#include "hider/frame.h"
#include "hider/sampler.h"
#include "hider/shaded_grid.h"

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

struct RefPoint {
  float z = kInf;
  float v[6] = {0, 0, 0, 0, 0, 0};  // Ci Oi
};

bool Less(float px, float py, float qx, float qy) { return px < qx || (px == qx && py < qy); }

// Edge p->q at (sx, sy), evaluated from the canonical (smaller) endpoint,
// and the sign that turns it into the traversal direction's value.
double EdgeFn(float px, float py, float qx, float qy, double sx, double sy, double* trav) {
  *trav = 1.0;
  if (!Less(px, py, qx, qy)) {
    std::swap(px, qx);
    std::swap(py, qy);
    *trav = -1.0;
  }
  const double dx = double(qx) - double(px), dy = double(qy) - double(py);
  return dx * (sy - double(py)) - dy * (sx - double(px));
}

// Triangle (a, b, c) of grid vertices: does it hold (sx, sy)? Barycentrics on a hit.
bool TriangleHolds(const hider::ShadedGridStorage& g, int a, int b, int c, float sx, float sy, double* bary) {
  const int v[3] = {a, b, c};
  double trav2;
  const double area = [&] {
    const double e = EdgeFn(g.x[a], g.y[a], g.x[b], g.y[b], double(g.x[c]), double(g.y[c]), &trav2);
    return trav2 * e;
  }();
  if (!(area != 0.0 && std::isfinite(area))) return false;
  double e[3], trav[3];
  for (int k = 0; k < 3; ++k) {
    const int p = v[(k + 1) % 3], q = v[(k + 2) % 3];
    e[k] = EdgeFn(g.x[p], g.y[p], g.x[q], g.y[q], double(sx), double(sy), &trav[k]);
    // Inside: positive in the traversal orientation; on the edge: the
    // triangle on the canonical edge's positive side takes the sample.
    const double inside = (area > 0 ? 1.0 : -1.0) * trav[k] * e[k];
    if (inside < 0.0) return false;
    if (inside == 0.0 && (area > 0 ? 1.0 : -1.0) * trav[k] < 0.0) return false;
  }
  for (int k = 0; k < 3; ++k) bary[k] = trav[k] * e[k] / area;
  return true;
}

// The nearest opaque (Smooth) point of all grids at one sample; first inserted wins ties.
RefPoint Reference(const std::vector<hider::ShadedGridStorage>& grids, float sx, float sy) {
  RefPoint best;
  for (const auto& g : grids) {
    const int rs = g.nu + 1;
    for (int j = 0; j < g.nv; ++j)
      for (int i = 0; i < g.nu; ++i) {
        const int k00 = j * rs + i, k10 = k00 + 1, k01 = k00 + rs, k11 = k01 + 1;
        const int tris[2][3] = {{k00, k10, k11}, {k00, k11, k01}};
        for (const auto& t : tris) {
          double b[3];
          if (!TriangleHolds(g, t[0], t[1], t[2], sx, sy, b)) continue;
          const float z = float(b[0] * double(g.z[t[0]]) + b[1] * double(g.z[t[1]]) + b[2] * double(g.z[t[2]]));
          if (z < best.z) {
            best.z = z;
            const float b0 = float(b[0]), b1 = float(b[1]), b2 = float(b[2]);
            for (int c = 0; c < 3; ++c) {
              best.v[c] = b0 * g.ci[c][t[0]] + b1 * g.ci[c][t[1]] + b2 * g.ci[c][t[2]];
              best.v[3 + c] = b0 * g.oi[c][t[0]] + b1 * g.oi[c][t[1]] + b2 * g.oi[c][t[2]];
            }
          }
          break;  // the first triangle holding the sample takes it
        }
      }
  }
  return best;
}

hider::FrameOptions OneSampleBox(int res) {
  hider::FrameOptions o;
  o.xResolution = res;
  o.yResolution = res;
  o.xSamples = o.ySamples = 1;
  o.filter = {"box", 1.0f, 1.0f};
  o.bucketSize = 8;
  return o;
}

float Jitter(int i, int j, std::uint32_t s) { return hider::UnitFloat(hider::HashPixel(i, j, 500 + s, 0)) - 0.5f; }

// A jittered grid with colour from position; some vertices snapped onto
// the sample positions of their pixel, a few collapsed (zero area) or
// swapped (bow-ties).
hider::ShadedGridStorage Messy(const hider::PixelSampler& sampler, float x0, float y0, int n, float step, float z,
                               std::uint32_t seed) {
  hider::ShadedGridStorage g;
  g.Resize(n, n);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const std::size_t k = std::size_t(j * (n + 1) + i);
      g.x[k] = x0 + step * (float(i) + 0.45f * Jitter(i, j, seed));
      g.y[k] = y0 + step * (float(j) + 0.45f * Jitter(i, j, seed + 1));
      if ((i + 2 * j + int(seed)) % 5 == 0) {  // onto the sample of its pixel
        hider::PixelSample s;
        sampler.Generate(int(std::floor(g.x[k])), int(std::floor(g.y[k])), &s);
        g.x[k] = s.x;
        g.y[k] = s.y;
      }
      g.z[k] = z + 0.3f * Jitter(i, j, seed + 2);
      g.SetColor(k, 0.01f * float(i), 0.02f * float(j), 0.5f + 0.1f * Jitter(i, j, seed + 3));
    }
  const int rs = n + 1;
  // Zero-area: collapse a micropolygon's vertex (1,1) onto (0,0).
  g.x[std::size_t(2 * rs + 3)] = g.x[std::size_t(1 * rs + 2)];
  g.y[std::size_t(2 * rs + 3)] = g.y[std::size_t(1 * rs + 2)];
  // Bow-tie: swap two vertices of one micropolygon.
  std::swap(g.x[std::size_t(4 * rs + 5)], g.x[std::size_t(4 * rs + 6)]);
  std::swap(g.y[std::size_t(4 * rs + 5)], g.y[std::size_t(4 * rs + 6)]);
  return g;
}

void ExpectMatchesReference(const hider::Frame& frame, const std::vector<hider::ShadedGridStorage>& grids) {
  hider::Bucket bucket(frame);
  int checked = 0, covered = 0;
  for (int by = 0; by < frame.BucketsY(); ++by)
    for (int bx = 0; bx < frame.BucketsX(); ++bx) {
      bucket.Reset(bx, by);
      for (const auto& g : grids) bucket.Insert(g.View());
      hider::PixelBlock block;
      bucket.Resolve(block);
      for (int py = block.rect.y0; py < block.rect.y1; ++py)
        for (int px = block.rect.x0; px < block.rect.x1; ++px) {
          hider::PixelSample s;
          frame.Sampler().Generate(px, py, &s);
          const RefPoint ref = Reference(grids, s.x, s.y);
          const float alpha = (ref.v[3] + ref.v[4] + ref.v[5]) / 3.0f;
          ASSERT_EQ(block.At(px, py, hider::kChanZ), ref.z) << px << "," << py;
          ASSERT_EQ(block.At(px, py, hider::kChanR), ref.v[0]) << px << "," << py;
          ASSERT_EQ(block.At(px, py, hider::kChanG), ref.v[1]) << px << "," << py;
          ASSERT_EQ(block.At(px, py, hider::kChanB), ref.v[2]) << px << "," << py;
          ASSERT_EQ(block.At(px, py, hider::kChanA), alpha) << px << "," << py;
          ++checked;
          covered += ref.z < kInf;
        }
    }
  EXPECT_EQ(checked, frame.CropPixels().Width() * frame.CropPixels().Height());
  EXPECT_GT(covered, checked / 4);
  EXPECT_LT(covered, checked);
}

TEST(ReferenceHider, OpaqueGridsMatchBruteForceBitForBit) {
  const hider::Frame frame(OneSampleBox(40));
  std::vector<hider::ShadedGridStorage> grids;
  // Micropolygons of a pixel and smaller than a sample spacing, overlapping
  // in depth, crossing bucket edges and the image edge.
  grids.push_back(Messy(frame.Sampler(), 3.3f, 2.7f, 24, 1.1f, 5.0f, 1));
  grids.push_back(Messy(frame.Sampler(), 10.1f, 12.6f, 40, 0.37f, 4.9f, 7));
  grids.push_back(Messy(frame.Sampler(), -4.2f, 25.3f, 30, 0.9f, 5.2f, 13));
  // Small grids just across a bucket's right and lower edge (x = 8, y = 16).
  grids.push_back(Messy(frame.Sampler(), 7.2f, 1.3f, 10, 0.37f, 4.7f, 21));
  grids.push_back(Messy(frame.Sampler(), 20.1f, 15.2f, 10, 0.33f, 4.6f, 27));
  ExpectMatchesReference(frame, grids);
}

TEST(ReferenceHider, SharedVerticesOnSamplesGoToExactlyOneMicropolygon) {
  // Every vertex of a regular grid on a sample position of a 1-sample
  // frame: each sample is covered once, so a constant grid gives alpha 1
  // and the colour of whichever micropolygon the rules pick: the brute
  // force picks the same one.
  const hider::Frame frame(OneSampleBox(16));
  hider::ShadedGridStorage g;
  const int n = 12;
  g.Resize(n, n);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const std::size_t k = std::size_t(j * (n + 1) + i);
      hider::PixelSample s;
      frame.Sampler().Generate(i + 2, j + 2, &s);
      g.x[k] = s.x;
      g.y[k] = s.y;
      g.z[k] = 3.0f + 0.01f * float(i);
      g.SetColor(k, float(i), float(j), 1.0f);
    }
  ExpectMatchesReference(frame, {g});
}

TEST(ReferenceHider, MicropolygonBetweenSamplesLeavesTheBucketEmpty) {
  // A micropolygon whose bound holds no sample position (it fits between
  // the sample of pixel (5, 5) and its neighbours' samples): nothing changes.
  const hider::Frame frame(OneSampleBox(16));
  hider::PixelSample s;
  frame.Sampler().Generate(5, 5, &s);
  // A tiny square just right of and below the sample, inside pixel (5, 5).
  const float x0 = s.x + 0.5f * (6.0f - s.x), y0 = s.y + 0.5f * (6.0f - s.y);
  const float c[3] = {1, 1, 1}, o[3] = {1, 1, 1};
  hider::ShadedGridStorage g;
  g.Resize(1, 1);
  g.x = {x0, x0 + 0.01f, x0, x0 + 0.01f};
  g.y = {y0, y0, y0 + 0.01f, y0 + 0.01f};
  g.z = {1, 1, 1, 1};
  for (std::size_t k = 0; k < 4; ++k) {
    g.SetColor(k, c[0], c[1], c[2]);
    g.SetOpacity(k, o[0], o[1], o[2]);
  }
  hider::Bucket bucket(frame);
  bucket.Reset(0, 0);
  bucket.Insert(g.View());
  EXPECT_EQ(bucket.Stats().micropolygons, 1u);
  EXPECT_EQ(bucket.Stats().samplesHit, 0u);
  hider::PixelBlock block;
  bucket.Resolve(block);
  for (int py = block.rect.y0; py < block.rect.y1; ++py)
    for (int px = block.rect.x0; px < block.rect.x1; ++px) {
      EXPECT_EQ(block.At(px, py, hider::kChanA), 0.0f);
      EXPECT_EQ(block.At(px, py, hider::kChanR), 0.0f);
      EXPECT_EQ(block.At(px, py, hider::kChanZ), kInf);
    }
}

TEST(ReferenceHider, GridOutsideTheBucketTestsNothing) {
  // Rows of a grid wholly outside the sample region are skipped: a grid
  // lying across the image but above bucket (0, 1) counts no micropolygon there.
  const hider::Frame frame(OneSampleBox(16));
  hider::ShadedGridStorage g = Messy(frame.Sampler(), 0.5f, 0.5f, 10, 0.6f, 2.0f, 3);
  hider::Bucket bucket(frame);
  bucket.Reset(0, 1);  // pixels y 8..15
  bucket.Insert(g.View());
  EXPECT_EQ(bucket.Stats().micropolygons, 0u);
  bucket.Reset(0, 0);
  bucket.Insert(g.View());
  EXPECT_GT(bucket.Stats().micropolygons, 0u);
}

}  // namespace
