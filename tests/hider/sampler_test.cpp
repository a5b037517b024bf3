#include "hider/sampler.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace {

TEST(PixelSampler, EachSampleLiesInItsStratum) {
  for (int xs : {1, 2, 3, 4}) {
    for (int ys : {1, 2, 4}) {
      hider::PixelSampler sampler(xs, ys);
      std::vector<hider::PixelSample> s(std::size_t(xs * ys));
      for (int py = -3; py < 5; ++py) {
        for (int px = -3; px < 5; ++px) {
          sampler.Generate(px, py, s.data());
          for (int j = 0; j < ys; ++j) {
            for (int i = 0; i < xs; ++i) {
              const hider::PixelSample& p = s[std::size_t(j * xs + i)];
              EXPECT_GE(p.x, float(px) + float(i) / float(xs));
              EXPECT_LT(p.x, float(px) + float(i + 1) / float(xs));
              EXPECT_GE(p.y, float(py) + float(j) / float(ys));
              EXPECT_LT(p.y, float(py) + float(j + 1) / float(ys));
            }
          }
        }
      }
    }
  }
}

TEST(PixelSampler, SameSamplesEveryTimeDifferentAcrossPixels) {
  hider::PixelSampler a(4, 4), b(4, 4);
  std::vector<hider::PixelSample> s1(16), s2(16), s3(16);
  a.Generate(17, 9, s1.data());
  b.Generate(17, 9, s2.data());
  a.Generate(18, 9, s3.data());
  int differ = 0;
  for (int k = 0; k < 16; ++k) {
    EXPECT_EQ(s1[std::size_t(k)].x, s2[std::size_t(k)].x);
    EXPECT_EQ(s1[std::size_t(k)].y, s2[std::size_t(k)].y);
    EXPECT_EQ(s1[std::size_t(k)].time, s2[std::size_t(k)].time);
    EXPECT_EQ(s1[std::size_t(k)].lensU, s2[std::size_t(k)].lensU);
    // The jitter of the next pixel is not a copy shifted by one.
    if (s3[std::size_t(k)].x - 1.0f != s1[std::size_t(k)].x) ++differ;
  }
  EXPECT_GT(differ, 12);
}

TEST(PixelSampler, TimeAndLensAreStratified) {
  const int xs = 4, ys = 4, n = xs * ys;
  hider::PixelSampler sampler(xs, ys);
  std::vector<hider::PixelSample> s(static_cast<std::size_t>(n));
  sampler.Generate(3, 5, s.data());
  std::vector<int> timeStrata(static_cast<std::size_t>(n), 0), lensStrata(static_cast<std::size_t>(n), 0);
  for (const hider::PixelSample& p : s) {
    ASSERT_GE(p.time, 0.0f);
    ASSERT_LT(p.time, 1.0f);
    ASSERT_GE(p.lensU, 0.0f);
    ASSERT_LT(p.lensU, 1.0f);
    ASSERT_GE(p.lensV, 0.0f);
    ASSERT_LT(p.lensV, 1.0f);
    ++timeStrata[std::size_t(int(p.time * float(n)))];
    ++lensStrata[std::size_t(int(p.lensV * float(ys)) * xs + int(p.lensU * float(xs)))];
  }
  for (int k = 0; k < n; ++k) {
    EXPECT_EQ(timeStrata[std::size_t(k)], 1) << "time stratum " << k;
    EXPECT_EQ(lensStrata[std::size_t(k)], 1) << "lens stratum " << k;
  }
  // Decorrelated from position: the time order is not the raster order.
  int inOrder = 0;
  for (int k = 1; k < n; ++k) inOrder += s[std::size_t(k)].time > s[std::size_t(k - 1)].time ? 1 : 0;
  EXPECT_LT(inOrder, n - 1);
}

}  // namespace

namespace {

// The position rule of sampler.h computed from HashPixel directly: stratum
// (i, j) of pixel (px, py) at px + (i + jitter) / xs, kept below the
// stratum's upper edge. 2, 6, 8, 10 and 16 samples a pixel: the jitter
// four, eight (AVX2) and eight then four at a time.
TEST(PixelSampler, PositionsFollowTheHashRuleAndGeneratePositionsAgrees) {
  for (int xs : {1, 2, 3, 4, 5, 8}) {
    hider::PixelSampler sampler(xs, 2);
    std::vector<hider::PixelSample> full(std::size_t(xs * 2)), pos(std::size_t(xs * 2));
    for (int py = -40; py < 40; py += 7) {
      for (int px = -1000; px < 1000; px += 93) {
        sampler.Generate(px, py, full.data());
        sampler.GeneratePositions(px, py, pos.data());
        for (int j = 0; j < 2; ++j) {
          for (int i = 0; i < xs; ++i) {
            const std::uint32_t k = std::uint32_t(j * xs + i);
            const float ex = std::min(float(px) + (float(i) + hider::UnitFloat(hider::HashPixel(px, py, 0, k))) / float(xs),
                                      std::nextafter(float(px) + float(i + 1) / float(xs), -1e30f));
            const float ey = std::min(float(py) + (float(j) + hider::UnitFloat(hider::HashPixel(px, py, 1, k))) / 2.0f,
                                      std::nextafter(float(py) + float(j + 1) / 2.0f, -1e30f));
            // invXs multiplication and division agree for powers of two;
            // for 3 and 5 allow the one rounding the two forms may differ by.
            if ((xs & (xs - 1)) == 0) EXPECT_EQ(full[k].x, ex);
            else EXPECT_NEAR(full[k].x, ex, 1e-4f * (1.0f + std::abs(ex)));
            EXPECT_EQ(full[k].y, ey);
            EXPECT_EQ(pos[k].x, full[k].x);
            EXPECT_EQ(pos[k].y, full[k].y);
          }
        }
      }
    }
  }
}

// NextBelow against std::nextafter toward -1e30: around zero (both signs,
// denormals), powers of two (where the step changes), stratum edges of
// pixels far from the origin, the extremes, infinities and NaN.
TEST(PixelSampler, NextBelowIsNextafterBitForBit) {
  std::vector<float> vs = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, -0.5f, 2.0f, -2.0f, 1e-45f, -1e-45f,
                           1.17549435e-38f, -1.17549435e-38f, 3.40282347e38f, -3.40282347e38f,
                           -1e30f, -1.0000001e30f, -9.999999e29f, std::numeric_limits<float>::infinity(),
                           -std::numeric_limits<float>::infinity()};
  for (int e = -149; e < 128; ++e) {
    const float p = std::ldexp(1.0f, e);
    for (float v : {p, -p, std::nextafter(p, 0.0f), std::nextafter(p, 1e38f)}) {
      vs.push_back(v);
      vs.push_back(-v);
    }
  }
  for (int px : {-100000, -641, -1, 0, 1, 639, 4095, 1 << 20})
    for (int xs : {1, 2, 3, 5, 8, 16})
      for (int i = 0; i < xs; ++i) vs.push_back(float(px) + float(i + 1) * (1.0f / float(xs)));
  std::uint32_t h = 1;
  for (int k = 0; k < 100000; ++k) {
    h = hider::HashU32(h + 0x9e3779b9U);
    float v;
    std::memcpy(&v, &h, sizeof v);
    vs.push_back(v);  // every bit pattern class, NaNs included
  }
  for (float v : vs) {
    const float want = std::nextafter(v, -1e30f), got = hider::NextBelow(v);
    if (std::isnan(want)) {
      EXPECT_TRUE(std::isnan(got)) << v;
      continue;
    }
    ASSERT_EQ(std::memcmp(&want, &got, sizeof want), 0) << v << ": " << got << " vs " << want;
  }
}

TEST(PixelSampler, HashStagesComposeToHashPixel) {
  for (int px : {-7, 0, 13, 100000})
    for (int py : {-3, 0, 8})
      for (std::uint32_t stream : {0u, 1u, 6u, 0x51u})
        for (std::uint32_t index : {0u, 5u, 255u})
          EXPECT_EQ(hider::HashIndex(hider::HashStream(hider::HashPixelBase(px, py), stream), index),
                    hider::HashU32(hider::HashU32(hider::HashU32(std::uint32_t(px) * 0x9e3779b9U ^
                                                                 hider::HashU32(std::uint32_t(py) + 0x632be5abU)) ^
                                                  (stream * 0x85ebca6bU)) ^
                                   (index * 0xc2b2ae35U + 0x27d4eb2fU)));
}

}  // namespace

// The planar positions (four strata at a time, into a bucket's arrays)
// against GeneratePositions, bit for bit, for strata counts that leave a
// tail, pixels far from the origin and negative ones; nothing outside the
// pixel's places in the arrays is written.
TEST(PixelSampler, PlanarPositionsAreGeneratePositionsBitForBit) {
  for (int xs : {1, 2, 3, 4, 5, 7, 8, 9, 16, 17})
    for (int ys : {1, 3, 4, 8}) {
      const hider::PixelSampler sampler(xs, ys);
      std::vector<hider::PixelSample> ref(std::size_t(xs * ys));
      const std::size_t stride = std::size_t(xs) + 6;
      const float kGuard = -12345.0f;
      std::vector<float> x(stride * std::size_t(ys + 1), kGuard), y(x.size(), kGuard);
      for (int p : {0, 1, -1, 37, -1000, 4095, 1 << 20}) {
        const int px = p, py = 3 - p / 2;
        sampler.GeneratePositions(px, py, ref.data());
        std::fill(x.begin(), x.end(), kGuard);
        std::fill(y.begin(), y.end(), kGuard);
        sampler.GeneratePositionsPlanar(px, py, x.data() + 2, y.data() + 2, stride);
        for (int j = 0; j <= ys; ++j)
          for (std::size_t c = 0; c < stride; ++c) {
            const std::size_t at = std::size_t(j) * stride + c;
            const bool mine = j < ys && c >= 2 && c < 2 + std::size_t(xs);
            if (!mine) {
              ASSERT_EQ(x[at], kGuard) << xs << "x" << ys << " pixel " << px << " at " << at;
              ASSERT_EQ(y[at], kGuard) << xs << "x" << ys << " pixel " << px << " at " << at;
              continue;
            }
            const hider::PixelSample& s = ref[std::size_t(j * xs) + (c - 2)];
            ASSERT_EQ(std::memcmp(&x[at], &s.x, sizeof(float)), 0) << xs << "x" << ys << " pixel " << px;
            ASSERT_EQ(std::memcmp(&y[at], &s.y, sizeof(float)), 0) << xs << "x" << ys << " pixel " << px;
          }
      }
    }
}
