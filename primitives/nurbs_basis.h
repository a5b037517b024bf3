#pragma once
// The B-spline basis of NuPatch and TrimCurve: knot spans, Cox-de Boor
// basis functions with their first derivatives, and the Bezier control
// points of a sub-interval of one span (by knot insertion). Knots are
// non-decreasing; a span [t[m], t[m+1]] is used only when t[m] < t[m+1].

#include <vector>

#include "reyes/core/vec.h"

namespace primitives {

/// The most a NuPatch or TrimCurve order (degree + 1) may be.
inline constexpr int kMaxNurbsOrder = 32;

/// The span m (degree p, n control points, knots t[0 .. n+p]) that evaluates
/// parameter x: t[m] <= x < t[m+1] with p <= m <= n-1 and t[m] < t[m+1];
/// x below or above the domain [t[p], t[n]] takes the first or last
/// non-empty span. The domain must hold a non-empty span.
int FindSpan(const double* t, int n, int p, double x);

/// The p+1 basis functions N[r] = N_{m-p+r,p}(x) of span m and their
/// derivatives dN[r] (dN may be null).
void BasisFunctions(const double* t, int m, int p, double x, double* N, double* dN);

/// The p+1 Bezier control points over [a, b] (inside span m) of the curve
/// sum_r N_{m-p+r,p}(x) c[r]: c holds the span's p+1 control values.
void SpanBezier(const double* t, int m, int p, const reyes::Vec4* c, double a, double b, reyes::Vec4* out);

}  // namespace primitives
