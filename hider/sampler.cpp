#include "hider/sampler.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace hider {

PixelSampler::PixelSampler(int xSamples, int ySamples)
    : xs_(std::max(1, xSamples)), ys_(std::max(1, ySamples)) {}

void PixelSampler::GeneratePositions(int px, int py, PixelSample* out) const {
  const float invXs = 1.0f / float(xs_), invYs = 1.0f / float(ys_);
  const std::uint32_t pixelHash = HashPixelBase(px, py);
  const std::uint32_t stream[2] = {HashStream(pixelHash, 0), HashStream(pixelHash, 1)};
  for (int j = 0; j < ys_; ++j) {
    // Keep the jittered position strictly inside its stratum even after
    // rounding: below the stratum's upper edge (the float just below it
    // when the sum rounds up to the edge).
    const float yEdge = float(py) + float(j + 1) * invYs;
    for (int i = 0; i < xs_; ++i) {
      const int k = j * xs_ + i;
      const float jx = UnitFloat(HashIndex(stream[0], std::uint32_t(k)));
      const float jy = UnitFloat(HashIndex(stream[1], std::uint32_t(k)));
      const float sx = float(px) + (float(i) + jx) * invXs;
      const float sy = float(py) + (float(j) + jy) * invYs;
      const float xEdge = float(px) + float(i + 1) * invXs;
      out[k].x = sx < xEdge ? sx : std::nextafter(xEdge, -1e30f);
      out[k].y = sy < yEdge ? sy : std::nextafter(yEdge, -1e30f);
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
