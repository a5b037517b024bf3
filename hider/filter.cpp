#include "hider/filter.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hider {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// Catmull-Rom cubic at distance t >= 0 (support [0, 2)), RI 3.2 appendix E.
float CatmullRom1(float t) {
  const float t2 = t * t;
  if (t < 1.0f) return 1.5f * t * t2 - 2.5f * t2 + 1.0f;
  if (t < 2.0f) return -0.5f * t * t2 + 2.5f * t2 - 4.0f * t + 2.0f;
  return 0.0f;
}

// Mitchell-Netravali cubic with B = C = 1/3 at distance t >= 0 (support [0, 2)).
float Mitchell1(float t) {
  constexpr float b = 1.0f / 3.0f, c = 1.0f / 3.0f;
  const float t2 = t * t, t3 = t2 * t;
  if (t < 1.0f)
    return ((12 - 9 * b - 6 * c) * t3 + (-18 + 12 * b + 6 * c) * t2 + (6 - 2 * b)) / 6.0f;
  if (t < 2.0f)
    return ((-b - 6 * c) * t3 + (6 * b + 30 * c) * t2 + (-12 * b - 48 * c) * t + (8 * b + 24 * c)) /
           6.0f;
  return 0.0f;
}

// sin(pi x) / (pi x), 1 at 0.
float Sinc1(float x) {
  if (std::abs(x) < 1e-6f) return 1.0f;
  return std::sin(kPi * x) / (kPi * x);
}

// Half-width at which each stretched filter has its natural size.
constexpr float kCubicNaturalHalf = 2.0f;       // catmull-rom, mitchell
constexpr float kBesselNaturalHalf = 3.2447f;   // PRMan default width 6.4894 = 3 lobes

}  // namespace

bool PixelFilter::ParseKind(std::string_view name, FilterKind* kind) {
  struct Entry {
    std::string_view name;
    FilterKind kind;
  };
  static constexpr Entry kNames[] = {
      {"box", FilterKind::Box},
      {"triangle", FilterKind::Triangle},
      {"catmull-rom", FilterKind::CatmullRom},
      {"gaussian", FilterKind::Gaussian},
      {"sinc", FilterKind::Sinc},
      {"mitchell", FilterKind::Mitchell},
      {"blackman-harris", FilterKind::BlackmanHarris},
      {"separable-catmull-rom", FilterKind::SeparableCatmullRom},
      {"disk", FilterKind::Disk},
      {"bessel", FilterKind::Bessel},
  };
  for (const Entry& e : kNames) {
    if (e.name == name) {
      *kind = e.kind;
      return true;
    }
  }
  return false;
}

std::unique_ptr<PixelFilter> PixelFilter::Create(const FilterSpec& spec) {
  FilterKind kind;
  if (!ParseKind(spec.name, &kind)) return nullptr;
  const float xw = spec.xWidth > 0 ? spec.xWidth : 1.0f;
  const float yw = spec.yWidth > 0 ? spec.yWidth : 1.0f;
  return std::unique_ptr<PixelFilter>(new PixelFilter(kind, xw, yw));
}

PixelFilter::PixelFilter(FilterKind kind, float xWidth, float yWidth)
    : kind_(kind), halfX_(0.5f * xWidth), halfY_(0.5f * yWidth) {
  separable_ = !(kind == FilterKind::CatmullRom || kind == FilterKind::Disk ||
                 kind == FilterKind::Bessel);
  if (separable_) {
    tableX_.resize(kTable + 1);
    tableY_.resize(kTable + 1);
    for (int i = 0; i <= kTable; ++i) {
      const float u = float(i) / float(kTable);
      tableX_[i] = Profile1D(u, halfX_);
      tableY_[i] = Profile1D(u, halfY_);
    }
    scaleX_ = float(kTable) / halfX_;
    scaleY_ = float(kTable) / halfY_;
  } else {
    tableR_.resize(kTable + 1);
    for (int i = 0; i <= kTable; ++i) {
      const float r2 = float(i) / float(kTable);
      tableR_[i] = ProfileRadial(std::sqrt(r2));
    }
    // Disk is a step: keep the table's last interval at 1 so interpolation
    // does not blur the rim (the rim itself is excluded by the r2 < 1 test).
    if (kind == FilterKind::Disk) tableR_[kTable] = 1.0f;
    scaleX_ = 1.0f / halfX_;
    scaleY_ = 1.0f / halfY_;
  }
  for (const std::vector<float>* table : {&tableX_, &tableY_, &tableR_})
    for (float w : *table)
      if (!(w >= 0.0f)) nonNegative_ = false;
}

float PixelFilter::Profile1D(float u, float half) const {
  if (u > 1.0f) return 0.0f;
  switch (kind_) {
    case FilterKind::Box:
      return 1.0f;
    case FilterKind::Triangle:
      return 1.0f - u;
    case FilterKind::Gaussian:
      // RI: x *= 2 / xwidth; exp(-2 x^2); here u = x / half = 2 x / xwidth.
      return std::exp(-2.0f * u * u);
    case FilterKind::Sinc:
      return Sinc1(u * half);
    case FilterKind::Mitchell:
      return Mitchell1(u * kCubicNaturalHalf);
    case FilterKind::SeparableCatmullRom:
      return CatmullRom1(u * kCubicNaturalHalf);
    case FilterKind::BlackmanHarris: {
      // Four-term Blackman-Harris window over the full width: s in [0, 1]
      // runs from the left edge (-half) to the right edge (+half).
      const float s = 0.5f + 0.5f * u;
      const float a = 2.0f * kPi * s;
      return 0.35875f - 0.48829f * std::cos(a) + 0.14128f * std::cos(2 * a) -
             0.01168f * std::cos(3 * a);
    }
    default:
      return 0.0f;
  }
}

float PixelFilter::ProfileRadial(float r) const {
  if (r > 1.0f) return 0.0f;
  switch (kind_) {
    case FilterKind::CatmullRom:
      return CatmullRom1(r * kCubicNaturalHalf);
    case FilterKind::Disk:
      return r < 1.0f ? 1.0f : 0.0f;
    case FilterKind::Bessel: {
      const double rho = double(r) * kBesselNaturalHalf * std::numbers::pi;
      if (rho < 1e-6) return 1.0f;
      return float(2.0 * std::cyl_bessel_j(1.0, rho) / rho);
    }
    default:
      return 0.0f;
  }
}

float PixelFilter::Evaluate(float x, float y) const {
  if (x < -halfX_ || x >= halfX_ || y < -halfY_ || y >= halfY_) return 0.0f;
  if (separable_) return Profile1D(std::abs(x) / halfX_, halfX_) * Profile1D(std::abs(y) / halfY_, halfY_);
  const float u = x / halfX_, v = y / halfY_;
  const float r2 = u * u + v * v;
  if (r2 >= 1.0f) return 0.0f;
  return ProfileRadial(std::sqrt(r2));
}

int PixelFilter::MarginX() const { return std::max(0, int(std::ceil(halfX_ - 0.5f))); }
int PixelFilter::MarginY() const { return std::max(0, int(std::ceil(halfY_ - 0.5f))); }

}  // namespace hider
