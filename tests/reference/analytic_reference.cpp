#include "tests/reference/analytic_reference.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace reference {
namespace {

// 1D profile of the filter at offset x (|x| < half), RISpec 3.2 appendix E:
// gaussian exp(-2 (2x / width)^2), box 1.
double Profile(Filter::Kind kind, double x, double half) {
  if (kind == Filter::Box) return 1.0;
  const double u = x / half;
  return std::exp(-2.0 * u * u);
}

// Bounds of the 1D profile over offsets [x0, x1) (support [-half, half)).
void ProfileRange(Filter::Kind kind, double half, double x0, double x1, double* lo, double* hi) {
  if (x1 <= -half || x0 >= half) {
    *lo = *hi = 0.0;
    return;
  }
  const double nearest = (x0 <= 0.0 && x1 >= 0.0) ? 0.0 : std::min(std::abs(x0), std::abs(x1));
  const double farthest = std::max(std::abs(x0), std::abs(x1));
  *hi = Profile(kind, nearest, half);
  *lo = (x0 < -half || x1 > half) ? 0.0 : Profile(kind, farthest, half);
}

// Largest weighted mean of v with weights w_s in [a_s, b_s]: the optimum
// gives the upper weight to values above the mean and the lower to those
// below, so it is one of the splits of the values sorted in decreasing order.
double MaxWeightedMean(std::vector<std::array<double, 3>>& s) {  // {v, a, b}
  std::sort(s.begin(), s.end(), [](const auto& l, const auto& r) { return l[0] > r[0]; });
  double num = 0, den = 0;
  for (const auto& e : s) {
    num += e[1] * e[0];
    den += e[1];
  }
  double best = den > 0 ? num / den : -1e300;
  for (const auto& e : s) {  // move stratum to its upper weight
    num += (e[2] - e[1]) * e[0];
    den += e[2] - e[1];
    if (den > 0) best = std::max(best, num / den);
  }
  return best;
}

}  // namespace

double Filter::Weight(double dx, double dy) const {
  const double half = 0.5 * width;
  if (dx < -half || dx >= half || dy < -half || dy >= half) return 0.0;
  return Profile(kind, dx, half) * Profile(kind, dy, half);
}

void Filter::WeightRange(double x0, double x1, double y0, double y1, double* lo, double* hi) const {
  const double half = 0.5 * width;
  double lx, hx, ly, hy;
  ProfileRange(kind, half, x0, x1, &lx, &hx);
  ProfileRange(kind, half, y0, y1, &ly, &hy);
  *lo = lx * ly;
  *hi = hx * hy;
}

std::string Filter::Rib() const {
  char buf[96];
  std::snprintf(buf, sizeof buf, "PixelFilter \"%s\" %g %g\n", kind == Box ? "box" : "gaussian", width, width);
  return buf;
}

ReferenceImages ComputeReference(const AnalyticImage& image, int width, int height, const Sampling& sampling) {
  const int n = std::max(1, sampling.pixelSamples);
  const int g = std::max(1, sampling.supersample);
  const double half = 0.5 * sampling.filter.width;
  const int margin = std::max(0, int(std::ceil(half - 0.5)));
  const int ew = width + 2 * margin, eh = height + 2 * margin;  // pixels with the margin

  // I on a g x g grid per pixel, and its range over each widened stratum.
  // Cells crossed by an edge hold the mean of kRefine x kRefine points.
  constexpr int kRefine = 16;
  std::vector<Rgba> fine(std::size_t(ew) * g * eh * g);
  for (int y = 0; y < eh * g; ++y)
    for (int x = 0; x < ew * g; ++x) {
      const double x0 = double(x) / g - margin, y0 = double(y) / g - margin, step = 1.0 / g;
      Rgba& cell = fine[std::size_t(y) * ew * g + x];
      if (!image.Edge(x0, y0, x0 + step, y0 + step)) {
        cell = image.At(x0 + 0.5 * step, y0 + 0.5 * step);
        continue;
      }
      cell = Rgba{0, 0, 0, 0};
      for (int j = 0; j < kRefine; ++j)
        for (int i = 0; i < kRefine; ++i) {
          const Rgba v = image.At(x0 + (i + 0.5) * step / kRefine, y0 + (j + 0.5) * step / kRefine);
          for (int c = 0; c < 4; ++c) cell[c] += v[c] / (kRefine * kRefine);
        }
    }
  std::vector<Rgba> strataLo(std::size_t(ew) * n * eh * n), strataHi(strataLo.size());
  const double d = sampling.dilation;
  for (int y = 0; y < eh * n; ++y)
    for (int x = 0; x < ew * n; ++x) {
      const double x0 = double(x) / n - margin, y0 = double(y) / n - margin;
      const std::size_t k = std::size_t(y) * ew * n + x;
      image.Range(x0 - d, y0 - d, x0 + 1.0 / n + d, y0 + 1.0 / n + d, &strataLo[k], &strataHi[k]);
    }

  ReferenceImages out;
  out.width = width;
  out.height = height;
  out.ref.resize(std::size_t(width) * height * 4);
  out.lo.resize(out.ref.size());
  out.hi.resize(out.ref.size());
  std::vector<std::array<double, 3>> strata;
  for (int py = 0; py < height; ++py)
    for (int px = 0; px < width; ++px) {
      const double cx = px + 0.5, cy = py + 0.5;
      // Reference: the filter-weighted mean of I (midpoint rule).
      Rgba sum{0, 0, 0, 0};
      double sumW = 0;
      for (int y = (py - margin) * g; y < (py + margin + 1) * g; ++y)
        for (int x = (px - margin) * g; x < (px + margin + 1) * g; ++x) {
          const double w = sampling.filter.Weight((x + 0.5) / g - cx, (y + 0.5) / g - cy);
          if (w == 0.0) continue;
          const Rgba& v = fine[std::size_t(y + margin * g) * ew * g + (x + margin * g)];
          for (int c = 0; c < 4; ++c) sum[c] += w * v[c];
          sumW += w;
        }
      const std::size_t o = (std::size_t(py) * width + px) * 4;
      for (int c = 0; c < 4; ++c) out.ref[o + c] = float(sum[c] / sumW);
      // Bounds: every choice of one sample per stratum.
      for (int c = 0; c < 4; ++c) {
        for (int pass = 0; pass < 2; ++pass) {
          strata.clear();
          for (int y = (py - margin) * n; y < (py + margin + 1) * n; ++y)
            for (int x = (px - margin) * n; x < (px + margin + 1) * n; ++x) {
              double a, b;
              sampling.filter.WeightRange(double(x) / n - cx, double(x + 1) / n - cx, double(y) / n - cy,
                                          double(y + 1) / n - cy, &a, &b);
              if (b == 0.0) continue;
              const std::size_t k = std::size_t(y + margin * n) * ew * n + (x + margin * n);
              // The lower bound is minus the largest mean of minus the values.
              const double v = pass == 0 ? strataHi[k][c] : -strataLo[k][c];
              strata.push_back({v, a, b});
            }
          const double m = MaxWeightedMean(strata);
          if (pass == 0)
            out.hi[o + c] = float(m);
          else
            out.lo[o + c] = float(-m);
        }
      }
    }
  return out;
}

}  // namespace reference
