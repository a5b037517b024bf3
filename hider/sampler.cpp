#include "hider/sampler.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>
#include <vector>

namespace hider {

PixelSampler::PixelSampler(int xSamples, int ySamples)
    : xs_(std::max(1, xSamples)), ys_(std::max(1, ySamples)) {}

namespace {

typedef std::int32_t I32x4 __attribute__((vector_size(16)));
typedef float F32x4 __attribute__((vector_size(16)));

// UnitFloats' groups of four from element `from` on.
inline void UnitFloatsFrom(std::uint32_t streamHash, int from, int n, float* out) {
  // HashIndex's k * 0xc2b2ae35 + 0x27d4eb2f for k, k + 1, k + 2, k + 3,
  // stepped by an addition (the same value modulo 2^32: no lane multiply,
  // which SSE2 has not).
  U32x4 index = (U32x4{0, 1, 2, 3} + std::uint32_t(from)) * 0xc2b2ae35U + 0x27d4eb2fU;
  const std::uint32_t step = 4u * 0xc2b2ae35U;
  for (int i = from; i < n; i += 4) {
    const U32x4 h = HashU32x4(streamHash ^ index) >> 8;
    // h < 2^24: exact as a signed integer and as a float.
    const F32x4 f = __builtin_convertvector(I32x4(h), F32x4) * (1.0f / 16777216.0f);
    std::memcpy(out + i, &f, sizeof f);
    index += step;
  }
}

#if defined(__x86_64__)
typedef std::uint32_t U32x8 __attribute__((vector_size(32)));
typedef std::int32_t I32x8 __attribute__((vector_size(32)));
typedef float F32x8 __attribute__((vector_size(32)));

// HashU32Lanes over eight lanes, written out for AVX2: the template, built
// for the default target, would take and return a 256-bit vector without
// AVX (-Wpsabi: an ABI change), so it is not called here.
__attribute__((target("avx2"), always_inline)) inline U32x8 HashU32x8(U32x8 a) {
  a ^= a >> 16;
  a *= 0x7feb352dU;
  a ^= a >> 15;
  a *= 0x846ca68bU;
  a ^= a >> 16;
  return a;
}

// The same eight at a time with AVX2's lane multiply, for the groups of
// eight; returns where it stopped.
__attribute__((target("avx2"))) int UnitFloatsAvx2(std::uint32_t streamHash, int n, float* out) {
  U32x8 index = U32x8{0, 1, 2, 3, 4, 5, 6, 7} * 0xc2b2ae35U + 0x27d4eb2fU;
  const std::uint32_t step = 8u * 0xc2b2ae35U;
  int i = 0;
  for (; i + 8 <= n; i += 8) {
    const U32x8 h = HashU32x8(streamHash ^ index) >> 8;
    const F32x8 f = __builtin_convertvector(I32x8(h), F32x8) * (1.0f / 16777216.0f);
    std::memcpy(out + i, &f, sizeof f);
    index += step;
  }
  return i;
}

// The first four of two streams at once, lanes 0-3 of streamA into a and
// 4-7 of streamB into b (the same integers and floats as UnitFloatsFrom):
// a pixel of up to four samples hashes its x and y jitter in one step.
__attribute__((target("avx2"))) void UnitFloatPairAvx2(std::uint32_t streamA, std::uint32_t streamB, float* a,
                                                        float* b) {
  const U32x8 index = U32x8{0, 1, 2, 3, 0, 1, 2, 3} * 0xc2b2ae35U + 0x27d4eb2fU;
  const U32x8 streams = {streamA, streamA, streamA, streamA, streamB, streamB, streamB, streamB};
  const U32x8 h = HashU32x8(streams ^ index) >> 8;
  const F32x8 f = __builtin_convertvector(I32x8(h), F32x8) * (1.0f / 16777216.0f);
  std::memcpy(a, &f, 4 * sizeof(float));
  std::memcpy(b, reinterpret_cast<const float*>(&f) + 4, 4 * sizeof(float));
}

bool HasAvx2() {
  static const bool avx2 = __builtin_cpu_supports("avx2");
  return avx2;
}
#endif

// UnitFloat(HashIndex(streamHash, k)) for k < n, four at a time (eight
// where the processor has AVX2: the same integers, the same floats); out
// has room for n rounded up to four.
inline void UnitFloats(std::uint32_t streamHash, int n, float* out) {
  int from = 0;
#if defined(__x86_64__)
  if (HasAvx2()) from = UnitFloatsAvx2(streamHash, n, out);
#endif
  UnitFloatsFrom(streamHash, from, n, out);
}

// A pixel's jitter along x and y per stratum, then each stratum column's
// upper limit: the float just below its edge, which keeps a jittered
// position strictly inside its stratum even when the sum rounds up to the
// edge. Every array has room for four-wide reads past its end.
struct PixelJitter {
  static constexpr int kInline = 256;
  float inlineScratch[2 * (kInline + 4) + kInline + 4];
  std::vector<float> heapScratch;
  float *jx = nullptr, *jy = nullptr, *xBelow = nullptr;
  PixelJitter(int px, int py, int xs, int ys) {
    const int n = xs * ys;
    const std::size_t room = std::size_t(n) + 4;
    jx = inlineScratch;
    if (n > kInline) {
      heapScratch.resize(2 * room + std::size_t(xs) + 4);
      jx = heapScratch.data();
    }
    jy = jx + room;
    xBelow = jy + room;
    const std::uint32_t pixelHash = HashPixelBase(px, py);
#if defined(__x86_64__)
    if (n <= 4 && HasAvx2()) {
      UnitFloatPairAvx2(HashStream(pixelHash, 0), HashStream(pixelHash, 1), jx, jy);
    } else
#endif
    {
      UnitFloats(HashStream(pixelHash, 0), n, jx);
      UnitFloats(HashStream(pixelHash, 1), n, jy);
    }
    const float invXs = 1.0f / float(xs);
    for (int i = 0; i < xs; ++i) xBelow[i] = NextBelow(float(px) + float(i + 1) * invXs);
  }
  PixelJitter(const PixelJitter&) = delete;
  PixelJitter& operator=(const PixelJitter&) = delete;
};

}  // namespace

void PixelSampler::GeneratePositions(int px, int py, PixelSample* out) const {
  const float invXs = 1.0f / float(xs_), invYs = 1.0f / float(ys_);
  const PixelJitter jitter(px, py, xs_, ys_);
  const float *jx = jitter.jx, *jy = jitter.jy, *xBelow = jitter.xBelow;
  for (int j = 0; j < ys_; ++j) {
    const float yBelow = NextBelow(float(py) + float(j + 1) * invYs);
    for (int i = 0; i < xs_; ++i) {
      const int k = j * xs_ + i;
      const float sx = float(px) + (float(i) + jx[k]) * invXs;
      const float sy = float(py) + (float(j) + jy[k]) * invYs;
      out[k].x = std::min(sx, xBelow[i]);
      out[k].y = std::min(sy, yBelow);
    }
  }
}

void PixelSampler::GeneratePositionsPlanar(int px, int py, float* x, float* y, std::size_t rowStride) const {
  // GeneratePositions' arithmetic, four strata of a row at a time.
  const float invXs = 1.0f / float(xs_), invYs = 1.0f / float(ys_);
  const PixelJitter jitter(px, py, xs_, ys_);
  const float *jx = jitter.jx, *jy = jitter.jy, *xBelow = jitter.xBelow;
  const F32x4 fpx = F32x4{0, 0, 0, 0} + float(px), vInvXs = F32x4{0, 0, 0, 0} + invXs;
  for (int j = 0; j < ys_; ++j) {
    const float yBelow = NextBelow(float(py) + float(j + 1) * invYs);
    float* xr = x + std::size_t(j) * rowStride;
    float* yr = y + std::size_t(j) * rowStride;
    const float* jxr = jx + j * xs_;
    const float* jyr = jy + j * xs_;
    int i = 0;
    for (; i + 4 <= xs_; i += 4) {
      F32x4 ex, ey, xb;
      std::memcpy(&ex, jxr + i, sizeof ex);
      std::memcpy(&ey, jyr + i, sizeof ey);
      std::memcpy(&xb, xBelow + i, sizeof xb);
      const F32x4 fi = F32x4{float(i), float(i + 1), float(i + 2), float(i + 3)};
      const F32x4 sx = fpx + (fi + ex) * vInvXs;
      const F32x4 sy = float(py) + (float(j) + ey) * invYs;
      // std::min(s, below): below when below < s.
      const F32x4 rx = xb < sx ? xb : sx;
      const F32x4 ry = yBelow < sy ? F32x4{0, 0, 0, 0} + yBelow : sy;
      std::memcpy(xr + i, &rx, sizeof rx);
      std::memcpy(yr + i, &ry, sizeof ry);
    }
    for (; i < xs_; ++i) {
      const float sx = float(px) + (float(i) + jxr[i]) * invXs;
      const float sy = float(py) + (float(j) + jyr[i]) * invYs;
      xr[i] = std::min(sx, xBelow[i]);
      yr[i] = std::min(sy, yBelow);
    }
  }
}

void PixelSampler::Generate(int px, int py, PixelSample* out) const {
  GeneratePositions(px, py, out);
  const int n = xs_ * ys_;
  const float invXs = 1.0f / float(xs_), invYs = 1.0f / float(ys_);
  // The pixel's and each stream's hash once (HashPixel's stages).
  const std::uint32_t pixelHash = HashPixelBase(px, py);
  std::uint32_t stream[7];
  for (std::uint32_t k = 2; k < 7; ++k) stream[k] = HashStream(pixelHash, k);
  // Time and lens: stratified over the n samples of the pixel, then shuffled
  // (a hash-seeded Fisher-Yates) so that they are decorrelated from position
  // and from each other.
  auto shuffledStrata = [&](std::uint32_t streamHash, int* order) {
    for (int k = 0; k < n; ++k) order[k] = k;
    for (int k = n - 1; k > 0; --k) {
      const int r = int(HashIndex(streamHash, std::uint32_t(k)) % std::uint32_t(k + 1));
      std::swap(order[k], order[r]);
    }
  };
  constexpr int kMaxInline = 256;
  int timeOrder[kMaxInline], lensOrder[kMaxInline];
  if (n > kMaxInline) {
    // Very large PixelSamples: fall back to plain jittered time and lens.
    for (int k = 0; k < n; ++k) {
      out[k].time = UnitFloat(HashIndex(stream[2], std::uint32_t(k)));
      out[k].lensU = UnitFloat(HashIndex(stream[3], std::uint32_t(k)));
      out[k].lensV = UnitFloat(HashIndex(stream[4], std::uint32_t(k)));
    }
    return;
  }
  shuffledStrata(stream[5], timeOrder);
  shuffledStrata(stream[6], lensOrder);
  const float invN = 1.0f / float(n);
  for (int k = 0; k < n; ++k) {
    const float jt = UnitFloat(HashIndex(stream[2], std::uint32_t(k)));
    out[k].time = std::min((float(timeOrder[k]) + jt) * invN, 0.99999994f);
    const int lensStratum = lensOrder[k];
    const int lu = lensStratum % xs_, lv = lensStratum / xs_;
    const float ju = UnitFloat(HashIndex(stream[3], std::uint32_t(k)));
    const float jv = UnitFloat(HashIndex(stream[4], std::uint32_t(k)));
    out[k].lensU = std::min((float(lu) + ju) * invXs, 0.99999994f);
    out[k].lensV = std::min((float(lv) + jv) * invYs, 0.99999994f);
  }
}

}  // namespace hider
