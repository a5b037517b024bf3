#pragma once
// Quantize (RI 3.2 section 4.1.4): float pixel values to integer codes.

#include <algorithm>
#include <cstdint>

#include "hider/sampler.h"

namespace hider {

/// One Quantize setting; one == 0 means "no quantization" (float output).
struct QuantizeSpec {
  int one = 255;
  int min = 0;
  int max = 255;
  float ditherAmplitude = 0.5f;
  /// True when the output stays floating point.
  bool IsFloat() const { return one == 0; }
  /// Bytes per integer code: 1 when max <= 255, else 2.
  int IntegerBytes() const { return max <= 255 ? 1 : 2; }
};

/// The dither offset of channel `channel` of a pixel whose HashPixelBase is
/// pixelHash: uniform in [-amplitude, amplitude).
inline float DitherOffsetOf(std::uint32_t pixelHash, int channel, float amplitude) {
  if (amplitude == 0.0f) return 0.0f;
  const std::uint32_t h = HashIndex(HashStream(pixelHash, 0x51u + std::uint32_t(channel)), 7u);
  return amplitude * (2.0f * UnitFloat(h) - 1.0f);
}

/// DitherOffsetOf for channels 0 to 3 at once (the same arithmetic per lane).
inline void DitherOffsetsOf4(std::uint32_t pixelHash, float amplitude, float* out) {
  typedef std::int32_t I4 __attribute__((vector_size(16)));
  typedef float F4 __attribute__((vector_size(16)));
  if (amplitude == 0.0f) {
    for (int c = 0; c < 4; ++c) out[c] = 0.0f;
    return;
  }
  const U32x4 channel = {0x51u, 0x52u, 0x53u, 0x54u};
  const U32x4 stream = HashU32x4(pixelHash ^ (channel * 0x85ebca6bU));         // HashStream
  const U32x4 h = HashU32x4(stream ^ (7u * 0xc2b2ae35U + 0x27d4eb2fU)) >> 8;  // HashIndex(., 7)
  const F4 unit = __builtin_convertvector(I4(h), F4) * (1.0f / 16777216.0f);  // UnitFloat
  const F4 d = amplitude * (2.0f * unit - 1.0f);
  for (int c = 0; c < 4; ++c) out[c] = d[c];
}

/// The dither offset of channel `channel` of pixel (px, py): uniform in
/// [-amplitude, amplitude), a hash of the pixel so it is bucket-independent.
inline float DitherOffset(int px, int py, int channel, float amplitude) {
  return DitherOffsetOf(HashPixelBase(px, py), channel, amplitude);
}

/// The integer code of value v: clamp(round(one * v + dither), min, max),
/// round being round-half-up (floor(x + 0.5)).
inline int QuantizeValue(float v, const QuantizeSpec& q, float dither) {
  const double scaled = double(q.one) * double(v) + double(dither);
  if (!(scaled == scaled)) return q.min;  // NaN
  // Clamped first to [min - 1, max + 1], which rounds to the same clamped
  // code and keeps the value in int range for the truncation below.
  const double lo = double(q.min), hi = double(q.max);
  const double x = std::clamp(scaled, lo - 1.0, hi + 1.0) + 0.5;
  double rounded = double(static_cast<long long>(x));  // toward zero
  if (rounded > x) rounded -= 1.0;                      // floor
  return int(std::clamp(rounded, lo, hi));
}

}  // namespace hider
