#pragma once
// Stratified, jittered sample positions, seeded from the pixel coordinates.
//
// Each pixel has xSamples * ySamples samples, sample (i, j) in the stratum
// [px + i/xs, px + (i+1)/xs) x [py + j/ys, py + (j+1)/ys). The jitter, the
// time and the lens position come from a hash of (px, py, stratum), never from
// a global generator, so the samples of a pixel are the same whichever bucket
// or thread computes them (pixels outside the image included: the filter
// margin reads them).

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace hider {

/// A 32-bit integer hash (avalanching); the basis of every random number
/// here. Hash is std::uint32_t, or four of them in a vector (HashU32x4).
template <class Hash>
inline Hash HashU32Lanes(Hash a) {
  a ^= a >> 16;
  a *= 0x7feb352dU;
  a ^= a >> 15;
  a *= 0x846ca68bU;
  a ^= a >> 16;
  return a;
}
inline std::uint32_t HashU32(std::uint32_t a) { return HashU32Lanes(a); }

/// Four 32-bit lanes, and HashU32 on each (the same arithmetic lane by lane).
typedef std::uint32_t U32x4 __attribute__((vector_size(16)));
inline U32x4 HashU32x4(U32x4 a) { return HashU32Lanes(a); }

/// The three stages of HashPixel, for callers that hash many indices of
/// one pixel and stream: the pixel's hash, then the stream's, then the index's.
inline std::uint32_t HashPixelBase(int px, int py) {
  return HashU32(std::uint32_t(px) * 0x9e3779b9U ^ HashU32(std::uint32_t(py) + 0x632be5abU));
}
inline std::uint32_t HashStream(std::uint32_t pixelHash, std::uint32_t stream) {
  return HashU32(pixelHash ^ (stream * 0x85ebca6bU));
}
inline std::uint32_t HashIndex(std::uint32_t streamHash, std::uint32_t index) {
  return HashU32(streamHash ^ (index * 0xc2b2ae35U + 0x27d4eb2fU));
}

/// Hash of a pixel, a stream number and an index.
inline std::uint32_t HashPixel(int px, int py, std::uint32_t stream, std::uint32_t index) {
  return HashIndex(HashStream(HashPixelBase(px, py), stream), index);
}

/// The float just below v: std::nextafter(v, -1e30f), bit for bit, without
/// the library call for the finite v above -1e30 that stratum edges are.
inline float NextBelow(float v) {
  if (!(v > -1e30f && v <= 3.40282347e38f)) return std::nextafter(v, -1e30f);
  std::uint32_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  // Positive: one step toward zero; zero (either sign): the negative
  // denormal nearest zero; negative: one step away from zero.
  bits = v > 0.0f ? bits - 1u : v == 0.0f ? 0x80000001u : bits + 1u;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

/// A uniform float in [0, 1) from a hash (24 bits).
inline float UnitFloat(std::uint32_t h) { return float(h >> 8) * (1.0f / 16777216.0f); }

/// One sample of a pixel.
struct PixelSample {
  float x = 0, y = 0;          ///< raster position
  float time = 0;              ///< in [0, 1): shutter time (for motion blur)
  float lensU = 0, lensV = 0;  ///< in [0, 1)^2: lens position (for depth of field)
};

/// Generates the samples of any pixel for a PixelSamples setting.
class PixelSampler {
 public:
  /// xSamples, ySamples >= 1 (smaller values are raised to 1).
  PixelSampler(int xSamples, int ySamples);
  /// Samples per pixel along x.
  int XSamples() const { return xs_; }
  /// Samples per pixel along y.
  int YSamples() const { return ys_; }
  /// Writes the xs*ys samples of pixel (px, py) to out, stratum (i, j) at j*xs + i.
  void Generate(int px, int py, PixelSample* out) const;
  /// The positions only (the x and y Generate writes), for a hider without
  /// motion blur or depth of field; time and lens are left as they are.
  void GeneratePositions(int px, int py, PixelSample* out) const;
  /// GeneratePositions' x and y, the same bits, written planar: stratum
  /// (i, j) to x[j * rowStride + i] and y[j * rowStride + i] (a bucket's
  /// sample arrays); nothing else is written.
  void GeneratePositionsPlanar(int px, int py, float* x, float* y, std::size_t rowStride) const;

 private:
  int xs_, ys_;
};

}  // namespace hider
