#include "primitives/nurbs_basis.h"

#include <algorithm>

namespace primitives {

int FindSpan(const double* t, int n, int p, double x) {
  // The last m in [p, n-1] with t[m] <= x (x below the domain: p).
  int m = static_cast<int>(std::upper_bound(t + p, t + n, x) - t) - 1;
  m = std::clamp(m, p, n - 1);
  while (m < n - 1 && !(t[m] < t[m + 1])) ++m;  // empty spans at the start
  while (m > p && !(t[m] < t[m + 1])) --m;      // and at the end
  return m;
}

void BasisFunctions(const double* t, int m, int p, double x, double* N, double* dN) {
  double left[kMaxNurbsOrder + 1], right[kMaxNurbsOrder + 1], lower[kMaxNurbsOrder + 1];
  N[0] = 1.0;
  lower[0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    if (j == p)
      for (int r = 0; r < p; ++r) lower[r] = N[r];  // degree p-1, for the derivatives
    left[j] = x - t[m + 1 - j];
    right[j] = t[m + j] - x;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      const double temp = N[r] / (right[r + 1] + left[j - r]);
      N[r] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    N[j] = saved;
  }
  if (!dN) return;
  if (p == 0) {
    dN[0] = 0.0;
    return;
  }
  // N'_{i,p} = p N_{i,p-1} / (t[i+p] - t[i]) - p N_{i+1,p-1} / (t[i+p+1] - t[i+1]), i = m-p+r.
  for (int r = 0; r <= p; ++r) {
    const int i = m - p + r;
    double d = 0.0;
    if (r > 0) d += lower[r - 1] / (t[i + p] - t[i]);
    if (r < p) d -= lower[r] / (t[i + p + 1] - t[i + 1]);
    dN[r] = p * d;
  }
}

void SpanBezier(const double* t, int m, int p, const reyes::Vec4* c, double a, double b, reyes::Vec4* out) {
  // The span's local knots t[m-p .. m+p+1] and its p+1 control values;
  // insert a and b until each has multiplicity p (Boehm), then the control
  // values of the span [a, b] are the Bezier points.
  std::vector<double> knots(t + m - p, t + m + p + 2);
  std::vector<reyes::Vec4> points(c, c + p + 1);
  auto insert = [&](double x) {
    int mult = static_cast<int>(std::count(knots.begin(), knots.end(), x));
    for (; mult < p; ++mult) {
      // k: the last index with knots[k] <= x < knots[k+1].
      const int k = static_cast<int>(std::upper_bound(knots.begin(), knots.end(), x) - knots.begin()) - 1;
      if (k < p || k + 1 >= static_cast<int>(knots.size())) return;
      std::vector<reyes::Vec4> next(points.size() + 1);
      for (int i = 0; i <= static_cast<int>(points.size()); ++i) {
        if (i <= k - p) {
          next[i] = points[i];
        } else if (i > k) {
          next[i] = points[i - 1];
        } else {
          const double alpha = (x - knots[i]) / (knots[i + p] - knots[i]);
          next[i] = (1.0 - alpha) * points[i - 1] + alpha * points[i];
        }
      }
      points.swap(next);
      knots.insert(knots.begin() + k + 1, x);
    }
  };
  if (!(a < b) || p == 0) {
    for (int r = 0; r <= p; ++r) out[r] = points[std::min<size_t>(r, points.size() - 1)];
    if (p == 0) return;
    // A point: every Bezier point is the curve there.
    double N[kMaxNurbsOrder + 1];
    BasisFunctions(t, m, p, a, N, nullptr);
    reyes::Vec4 h(0.0);
    for (int r = 0; r <= p; ++r) h += N[r] * c[r];
    for (int r = 0; r <= p; ++r) out[r] = h;
    return;
  }
  insert(a);
  insert(b);
  // r: the last index with knots[r] == a; the segment [a, b] uses points r-p .. r.
  const int r = static_cast<int>(std::upper_bound(knots.begin(), knots.end(), a) - knots.begin()) - 1;
  for (int q = 0; q <= p; ++q) {
    const int idx = std::clamp(r - p + q, 0, static_cast<int>(points.size()) - 1);
    out[q] = points[idx];
  }
}

}  // namespace primitives
