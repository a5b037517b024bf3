#include "reyes/core/matrix4.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <utility>

namespace reyes {
namespace {

constexpr double kDegreesToRadians = std::numbers::pi / 180.0;

}  // namespace

Matrix4::Matrix4() : m_{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1} {}

Matrix4::Matrix4(double m00, double m01, double m02, double m03, double m10, double m11,
                 double m12, double m13, double m20, double m21, double m22, double m23,
                 double m30, double m31, double m32, double m33)
    : m_{m00, m01, m02, m03, m10, m11, m12, m13, m20, m21, m22, m23, m30, m31, m32, m33} {}

Matrix4 Matrix4::FromRows(const double* rowMajor16) {
  Matrix4 r;
  for (int i = 0; i < 16; ++i) r.m_[i] = rowMajor16[i];
  return r;
}

Matrix4 Matrix4::FromRows(const float* rowMajor16) {
  Matrix4 r;
  for (int i = 0; i < 16; ++i) r.m_[i] = rowMajor16[i];
  return r;
}

Matrix4 Matrix4::operator*(const Matrix4& b) const {
  Matrix4 r;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      double sum = 0.0;
      for (int k = 0; k < 4; ++k) sum += (*this)(i, k) * b(k, j);
      r(i, j) = sum;
    }
  }
  return r;
}

Matrix4 Matrix4::Transposed() const {
  Matrix4 r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) r(i, j) = (*this)(j, i);
  return r;
}

double Matrix4::Determinant() const {
  // Laplace expansion along the first row using 2x2 minors of the lower rows.
  const Matrix4& a = *this;
  double s0 = a(2, 0) * a(3, 1) - a(2, 1) * a(3, 0);
  double s1 = a(2, 0) * a(3, 2) - a(2, 2) * a(3, 0);
  double s2 = a(2, 0) * a(3, 3) - a(2, 3) * a(3, 0);
  double s3 = a(2, 1) * a(3, 2) - a(2, 2) * a(3, 1);
  double s4 = a(2, 1) * a(3, 3) - a(2, 3) * a(3, 1);
  double s5 = a(2, 2) * a(3, 3) - a(2, 3) * a(3, 2);
  double c0 = a(1, 1) * s5 - a(1, 2) * s4 + a(1, 3) * s3;
  double c1 = a(1, 0) * s5 - a(1, 2) * s2 + a(1, 3) * s1;
  double c2 = a(1, 0) * s4 - a(1, 1) * s2 + a(1, 3) * s0;
  double c3 = a(1, 0) * s3 - a(1, 1) * s1 + a(1, 2) * s0;
  return a(0, 0) * c0 - a(0, 1) * c1 + a(0, 2) * c2 - a(0, 3) * c3;
}

bool Matrix4::Invert(Matrix4* inverse) const {
  // Gauss-Jordan elimination with partial pivoting on [A | I].
  Matrix4 a = *this;
  Matrix4 inv;
  for (int col = 0; col < 4; ++col) {
    int pivot = col;
    double best = std::fabs(a(col, col));
    for (int r = col + 1; r < 4; ++r) {
      if (std::fabs(a(r, col)) > best) {
        best = std::fabs(a(r, col));
        pivot = r;
      }
    }
    if (!(best > 0.0) || !std::isfinite(best)) return false;
    if (pivot != col) {
      for (int c = 0; c < 4; ++c) {
        std::swap(a(pivot, c), a(col, c));
        std::swap(inv(pivot, c), inv(col, c));
      }
    }
    double scale = 1.0 / a(col, col);
    for (int c = 0; c < 4; ++c) {
      a(col, c) *= scale;
      inv(col, c) *= scale;
    }
    for (int r = 0; r < 4; ++r) {
      if (r == col) continue;
      double factor = a(r, col);
      if (factor == 0.0) continue;
      for (int c = 0; c < 4; ++c) {
        a(r, c) -= factor * a(col, c);
        inv(r, c) -= factor * inv(col, c);
      }
    }
  }
  *inverse = inv;
  return true;
}

Matrix4 Matrix4::Inverse() const {
  Matrix4 inv;
  if (!Invert(&inv)) return Matrix4();
  return inv;
}

bool Matrix4::IsIdentity(double eps) const {
  Matrix4 id;
  for (int i = 0; i < 16; ++i)
    if (std::fabs(m_[i] - id.m_[i]) > eps) return false;
  return true;
}

Vec3 Matrix4::TransformNormal(const Vec3& n) const {
  // n' = n · (M^-1)^T, i.e. n'_j = sum_i n_i · inv(j, i).
  Matrix4 inv = Inverse();
  Vec3 r;
  for (int j = 0; j < 3; ++j) r[j] = n.x * inv(j, 0) + n.y * inv(j, 1) + n.z * inv(j, 2);
  return r;
}

Matrix4 Matrix4::Translate(double x, double y, double z) {
  Matrix4 r;
  r(3, 0) = x;
  r(3, 1) = y;
  r(3, 2) = z;
  return r;
}

Matrix4 Matrix4::Scale(double x, double y, double z) {
  Matrix4 r;
  r(0, 0) = x;
  r(1, 1) = y;
  r(2, 2) = z;
  return r;
}

Matrix4 Matrix4::Rotate(double degrees, double x, double y, double z) {
  double length = std::sqrt(x * x + y * y + z * z);
  if (!(length > 0.0)) return Matrix4();
  x /= length;
  y /= length;
  z /= length;
  double c = std::cos(degrees * kDegreesToRadians);
  double s = std::sin(degrees * kDegreesToRadians);
  double t = 1.0 - c;
  // Row-vector form of the rotation: the transpose of the column-vector
  // Rodrigues matrix, so that +x goes to +y for a positive turn about +z.
  return Matrix4(c + t * x * x, t * x * y + s * z, t * x * z - s * y, 0,  //
                 t * x * y - s * z, c + t * y * y, t * y * z + s * x, 0,  //
                 t * x * z + s * y, t * y * z - s * x, c + t * z * z, 0,  //
                 0, 0, 0, 1);
}

Matrix4 Matrix4::Skew(double degrees, const Vec3& direction1, const Vec3& direction2) {
  // Shear p' = p + k (p·u) n, with n = unit direction 2 and u the unit part of
  // direction 1 perpendicular to n. Direction 1 = a n + b u sits at angle
  // phi = atan(a / b) from u toward n; it must turn to phi + degrees, which
  // needs k = tan(phi + degrees) - tan(phi).
  double len2 = std::sqrt(direction2.x * direction2.x + direction2.y * direction2.y +
                          direction2.z * direction2.z);
  if (!(len2 > 0.0)) return Matrix4();
  Vec3 n = direction2 / len2;
  double a = direction1.x * n.x + direction1.y * n.y + direction1.z * n.z;
  Vec3 perpendicular = direction1 - a * n;
  double b = std::sqrt(perpendicular.x * perpendicular.x + perpendicular.y * perpendicular.y +
                       perpendicular.z * perpendicular.z);
  if (!(b > 1e-12 * (std::fabs(a) + 1.0))) return Matrix4();
  Vec3 u = perpendicular / b;
  double phi = std::atan2(a, b);
  double k = std::tan(phi + degrees * kDegreesToRadians) - a / b;
  Matrix4 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) += k * u[i] * n[j];
  return r;
}

Matrix4 Matrix4::Perspective(double fovDegrees) {
  double t = std::tan(0.5 * fovDegrees * kDegreesToRadians);
  double inv = 1.0 / t;
  return Matrix4(inv, 0, 0, 0,  //
                 0, inv, 0, 0,  //
                 0, 0, 1, 1,    //
                 0, 0, -1, 0);
}

std::string Matrix4::ToString() const {
  std::string s = "[";
  char buf[32];
  for (int i = 0; i < 16; ++i) {
    std::snprintf(buf, sizeof buf, "%s%.9g", i ? " " : "", m_[i]);
    s += buf;
  }
  s += "]";
  return s;
}

}  // namespace reyes
