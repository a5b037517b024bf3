#pragma once
// The cubic spline bases of RI 3.2 (RiBasis) and their evaluation.
//
// A basis is a 4x4 matrix M in RiBasis' row order: a curve segment with
// control values c0..c3 is  c(t) = [t^3 t^2 t 1] · M · [c0 c1 c2 c3]^T,
// so the weight of c_k at t is  w_k(t) = sum_r T_r(t) M(r, k).

#include <string_view>

#include "reyes/core/matrix4.h"

namespace primitives {

/// The matrix and step of an RI 3.2 standard basis ("bezier", "b-spline",
/// "catmull-rom", "hermite", "power"); false for any other name.
bool StandardBasis(std::string_view name, reyes::Matrix4* matrix, int* step);

/// RiBezierBasis.
reyes::Matrix4 BezierBasisMatrix();

/// Weights w[k] of the four control values at t, and their t-derivatives dw[k].
void BasisWeights(const reyes::Matrix4& basis, double t, double w[4], double dw[4]);

/// The Bezier control values of c(t), t in [a, b], for a segment with
/// control values c[0..3] in `basis` (power form, then reparametrised): their
/// hull bounds that part of the segment.
void BezierOf(const reyes::Matrix4& basis, const reyes::Vec4 c[4], double a, double b, reyes::Vec4 out[4]);

}  // namespace primitives
