#pragma once
// Pixel filters of RI 3.2 (appendix E) and PRMan, with their widths.
//
// Every filter is evaluated at an offset (x, y) in pixels from the pixel
// centre and is zero outside -xwidth/2 <= x < xwidth/2 (same in y). The
// image is normalised per pixel (divided by the summed weights), so only the
// shape matters. Filters whose RI definition has a fixed natural size
// (catmull-rom, mitchell, separable-catmull-rom: support 4) are stretched to
// the requested width; sinc and bessel keep their 1-pixel period and are
// truncated at the width, as in the RI reference code.

#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace hider {

/// Which filter function.
enum class FilterKind {
  Box,
  Triangle,
  CatmullRom,
  Gaussian,
  Sinc,
  Mitchell,
  BlackmanHarris,
  SeparableCatmullRom,
  Disk,
  Bessel,
};

/// A filter name (as PixelFilter gives it) and its widths.
struct FilterSpec {
  std::string name = "gaussian";  ///< "box", "triangle", "catmull-rom", "gaussian", ...
  float xWidth = 2.0f;             ///< full width in pixels
  float yWidth = 2.0f;
};

/// A pixel filter ready for the resolve loop: exact evaluation plus
/// tabulated 1D profiles (separable filters are fx(x) * fy(y); radial ones
/// are f(r^2) over the scaled radius) read without branches on the kind.
class PixelFilter {
 public:
  /// Builds the filter; unknown names return nullptr (the caller reports it).
  static std::unique_ptr<PixelFilter> Create(const FilterSpec& spec);
  /// Parses a filter name; false if unknown.
  static bool ParseKind(std::string_view name, FilterKind* kind);

  /// The exact filter value at offset (x, y) from the pixel centre.
  float Evaluate(float x, float y) const;
  /// The tabulated value (linear interpolation, within 1e-4 of Evaluate);
  /// the caller guarantees the offset is inside the support.
  inline float Weight(float x, float y) const;

  /// True when no weight (Weight, WeightX, WeightY) is negative.
  bool NonNegative() const { return nonNegative_; }
  /// True when Weight(x, y) == WeightX(x) * WeightY(y).
  bool Separable() const { return separable_; }
  /// Tabulated profile along x of a separable filter; 0 outside [-halfX, halfX).
  inline float WeightX(float x) const { return x < -halfX_ || x >= halfX_ ? 0.0f : Lookup(tableX_, x * scaleX_); }
  /// Tabulated profile along y of a separable filter; 0 outside [-halfY, halfY).
  inline float WeightY(float y) const { return y < -halfY_ || y >= halfY_ ? 0.0f : Lookup(tableY_, y * scaleY_); }

  /// w[k] = WeightX(x[k] - centre[k]) for k < 4, the same single-precision
  /// arithmetic lane by lane (four lookups at once).
  inline void WeightX4(const float* x, const float* centre, float* w) const { Weight4(tableX_, halfX_, scaleX_, x, centre, w); }
  /// w[k] = WeightY(y[k] - centre[k]) for k < 4, as WeightX4.
  inline void WeightY4(const float* y, const float* centre, float* w) const { Weight4(tableY_, halfY_, scaleY_, y, centre, w); }

  /// Half widths: the support is [-halfX, halfX) x [-halfY, halfY).
  float HalfX() const { return halfX_; }
  float HalfY() const { return halfY_; }
  /// Pixels of margin a bucket needs on each side: ceil(half - 0.5), the
  /// most distant pixel any of whose samples can reach this pixel's centre.
  int MarginX() const;
  int MarginY() const;
  /// The filter's kind.
  FilterKind Kind() const { return kind_; }

 private:
  PixelFilter(FilterKind kind, float xWidth, float yWidth);
  static float Lookup(const std::vector<float>& table, float t) {
    t = std::abs(t);
    int i = int(t);
    i = i < kTable - 1 ? i : kTable - 1;
    return table[std::size_t(i)] + (table[std::size_t(i) + 1] - table[std::size_t(i)]) * (t - float(i));
  }
  static inline void Weight4(const std::vector<float>& table, float half, float scale, const float* x,
                             const float* centre, float* w);
  float Profile1D(float u, float half) const;  // separable: u = |offset| / half in [0, 1]
  float ProfileRadial(float r) const;           // radial: r = normalised radius in [0, 1]
  FilterKind kind_;
  float halfX_, halfY_;
  bool separable_ = true;
  bool nonNegative_ = true;  // every table entry >= 0 (the tables interpolate linearly)
  static constexpr int kTable = 1024;
  std::vector<float> tableX_, tableY_;  // separable: over [0, half]
  std::vector<float> tableR_;           // radial: over r2 in [0, 1] (normalised)
  float scaleX_ = 0, scaleY_ = 0;       // offset -> table coordinate
};

inline float PixelFilter::Weight(float x, float y) const {
  if (separable_) return Lookup(tableX_, x * scaleX_) * Lookup(tableY_, y * scaleY_);
  const float u = x * scaleX_, v = y * scaleY_;
  const float t = (u * u + v * v) * float(kTable);
  if (t >= float(kTable)) return 0.0f;
  const int i = int(t);
  return tableR_[std::size_t(i)] + (tableR_[std::size_t(i) + 1] - tableR_[std::size_t(i)]) * (t - float(i));
}

inline void PixelFilter::Weight4(const std::vector<float>& table, float half, float scale, const float* xs,
                                 const float* centre, float* w) {
  typedef float F4 __attribute__((vector_size(16)));
  typedef std::int32_t I4 __attribute__((vector_size(16)));
  F4 x, c;
  std::memcpy(&x, xs, sizeof x);
  std::memcpy(&c, centre, sizeof c);
  x -= c;
  // Lookup(table, x * scale), lane by lane: |t|, its integer part clamped to
  // the last interval (t is clamped below 2048 before the conversion, which
  // gives the same clamped index and keeps the conversion in range).
  F4 t = x * scale;
  I4 bits;
  std::memcpy(&bits, &t, sizeof bits);
  bits &= 0x7fffffff;
  std::memcpy(&t, &bits, sizeof t);
  const F4 tc = t < 2048.0f ? t : F4{} + 2048.0f;
  I4 i = __builtin_convertvector(tc, I4);
  i = i < kTable - 1 ? i : I4{} + (kTable - 1);
  const F4 fi = __builtin_convertvector(i, F4);
  const float* tb = table.data();
  const F4 a = {tb[i[0]], tb[i[1]], tb[i[2]], tb[i[3]]};
  const F4 b = {tb[i[0] + 1], tb[i[1] + 1], tb[i[2] + 1], tb[i[3] + 1]};
  F4 r = a + (b - a) * (t - fi);
  const I4 out = (x < -half) | (x >= half);
  r = out ? F4{} : r;
  std::memcpy(w, &r, sizeof r);
}

}  // namespace hider
