#include "primitives/basis.h"

namespace primitives {

using reyes::Matrix4;

Matrix4 BezierBasisMatrix() {
  // (1-t)^3, 3t(1-t)^2, 3t^2(1-t), t^3 expanded in powers of t.
  return Matrix4(-1, 3, -3, 1,  //
                 3, -6, 3, 0,   //
                 -3, 3, 0, 0,   //
                 1, 0, 0, 0);
}

bool StandardBasis(std::string_view name, Matrix4* matrix, int* step) {
  if (name == "bezier") {
    *matrix = BezierBasisMatrix();
    *step = 3;
  } else if (name == "b-spline") {
    // Uniform cubic B-spline: weights (1-t)^3/6, (3t^3-6t^2+4)/6, ...
    Matrix4 m(-1, 3, -3, 1,  //
              3, -6, 3, 0,   //
              -3, 0, 3, 0,   //
              1, 4, 1, 0);
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) m(r, c) /= 6.0;
    *matrix = m;
    *step = 1;
  } else if (name == "catmull-rom") {
    // Interpolates c1 at t=0 and c2 at t=1 with tangents (c2-c0)/2, (c3-c1)/2.
    *matrix = Matrix4(-0.5, 1.5, -1.5, 0.5,  //
                      1.0, -2.5, 2.0, -0.5,  //
                      -0.5, 0.0, 0.5, 0.0,   //
                      0.0, 1.0, 0.0, 0.0);
    *step = 1;
  } else if (name == "hermite") {
    // Control values (p0, r0, p1, r1): end points and end tangents.
    *matrix = Matrix4(2, 1, -2, 1,    //
                      -3, -2, 3, -1,  //
                      0, 1, 0, 0,     //
                      1, 0, 0, 0);
    *step = 2;
  } else if (name == "power") {
    // c(t) = c0 t^3 + c1 t^2 + c2 t + c3.
    *matrix = Matrix4();
    *step = 4;
  } else {
    return false;
  }
  return true;
}

void BasisWeights(const Matrix4& basis, double t, double w[4], double dw[4]) {
  const double powers[4] = {t * t * t, t * t, t, 1.0};
  const double slopes[4] = {3.0 * t * t, 2.0 * t, 1.0, 0.0};
  for (int k = 0; k < 4; ++k) {
    w[k] = powers[0] * basis(0, k) + powers[1] * basis(1, k) + powers[2] * basis(2, k) +
           powers[3] * basis(3, k);
    dw[k] = slopes[0] * basis(0, k) + slopes[1] * basis(1, k) + slopes[2] * basis(2, k);
  }
}

void BezierOf(const reyes::Matrix4& basis, const reyes::Vec4 c[4], double a, double b, reyes::Vec4 out[4]) {
  reyes::Vec4 coef[4];  // coefficients of t^3, t^2, t, 1
  for (int r = 0; r < 4; ++r)
    coef[r] = basis(r, 0) * c[0] + basis(r, 1) * c[1] + basis(r, 2) * c[2] + basis(r, 3) * c[3];
  const reyes::Vec4 &A = coef[0], &B = coef[1], &C = coef[2], &D = coef[3];
  double h = b - a;
  reyes::Vec4 d3 = A * (h * h * h);
  reyes::Vec4 d2 = (3.0 * a * h * h) * A + (h * h) * B;
  reyes::Vec4 d1 = (3.0 * a * a * h) * A + (2.0 * a * h) * B + h * C;
  reyes::Vec4 d0 = (a * a * a) * A + (a * a) * B + a * C + D;
  out[0] = d0;
  out[1] = d0 + d1 / 3.0;
  out[2] = d0 + (2.0 / 3.0) * d1 + d2 / 3.0;
  out[3] = d0 + d1 + d2 + d3;
}

}  // namespace primitives
