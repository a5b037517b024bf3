#pragma once
// A 4x4 transform in RenderMan's row-vector convention.
//
// A point transforms as p' = p · M. Translation sits in the last row
// (m(3,0) m(3,1) m(3,2)). The 16 numbers of RIB `Transform [...]` and of SL
// `matrix(m00 ... m33)` are the rows in order, and m(row, col) indexes them
// the same way, so what prints is what RIB says.
//
// Naming: `bFromA` is the matrix taking A coordinates to B coordinates
// (p_b = p_a · bFromA); chains compose left to right:
// cFromA = bFromA * cFromB.

#include <array>
#include <string>

#include "reyes/core/vec.h"

namespace reyes {

/// A 4x4 double matrix in the row-vector convention (see file comment).
class Matrix4 {
 public:
  /// The identity.
  Matrix4();
  /// From 16 values listed row by row, as RIB writes them.
  static Matrix4 FromRows(const double* rowMajor16);
  /// From 16 floats listed row by row (a RIB `Transform` argument).
  static Matrix4 FromRows(const float* rowMajor16);
  /// From four rows written out.
  Matrix4(double m00, double m01, double m02, double m03, double m10, double m11, double m12,
          double m13, double m20, double m21, double m22, double m23, double m30, double m31,
          double m32, double m33);

  /// Entry at row r, column c.
  double& operator()(int r, int c) { return m_[r * 4 + c]; }
  /// Entry at row r, column c.
  double operator()(int r, int c) const { return m_[r * 4 + c]; }
  /// The 16 entries row by row.
  const std::array<double, 16>& Rows() const { return m_; }

  /// Matrix product; in row-vector use, `a * b` applies a first, then b.
  Matrix4 operator*(const Matrix4& b) const;
  /// Exact element-wise equality.
  bool operator==(const Matrix4& b) const { return m_ == b.m_; }
  /// The transpose.
  Matrix4 Transposed() const;
  /// The determinant.
  double Determinant() const;
  /// The inverse; a singular matrix yields false and leaves *inverse untouched.
  bool Invert(Matrix4* inverse) const;
  /// The inverse, or the identity if the matrix is singular.
  Matrix4 Inverse() const;
  /// True when the matrix preserves handedness (determinant > 0).
  bool PreservesHandedness() const { return Determinant() > 0.0; }
  /// True when every entry is within eps of the identity's.
  bool IsIdentity(double eps = 0.0) const;

  /// Transforms a point: p · M followed by the homogeneous divide.
  Vec3 TransformPoint(const Vec3& p) const;
  /// Transforms a homogeneous point p · M without dividing.
  Vec4 TransformHPoint(const Vec4& p) const;
  /// Transforms a direction by the upper 3x3 (no translation).
  Vec3 TransformVector(const Vec3& v) const;
  /// Transforms a normal by the inverse transpose so it stays perpendicular
  /// to transformed tangents.
  Vec3 TransformNormal(const Vec3& n) const;

  /// Translation by (x, y, z).
  static Matrix4 Translate(double x, double y, double z);
  /// Scaling by (x, y, z).
  static Matrix4 Scale(double x, double y, double z);
  /// Rotation by `degrees` about the axis (x, y, z), RenderMan sense: rotating
  /// 90 degrees about z takes +x to +y. A zero axis yields the identity.
  static Matrix4 Rotate(double degrees, double x, double y, double z);
  /// RI Skew: shears along direction 2 so that direction 1 turns by `degrees`
  /// toward direction 2. Yields the identity when the directions are
  /// parallel or zero.
  static Matrix4 Skew(double degrees, const Vec3& direction1, const Vec3& direction2);
  /// RI Perspective: x and y divided by z·tan(fov/2), z' = 1 - 1/z.
  static Matrix4 Perspective(double fovDegrees);

  /// The 16 numbers row by row, as RIB `Transform` would print them.
  std::string ToString() const;

 private:
  std::array<double, 16> m_;
};

// The transforms are inline: the geometry step and the projections call
// them per vertex.
inline Vec4 Matrix4::TransformHPoint(const Vec4& p) const {
  Vec4 r;
  for (int j = 0; j < 4; ++j)
    r[j] = p.x * (*this)(0, j) + p.y * (*this)(1, j) + p.z * (*this)(2, j) + p.w * (*this)(3, j);
  return r;
}

inline Vec3 Matrix4::TransformPoint(const Vec3& p) const {
  Vec4 h = TransformHPoint(Vec4(p, 1.0));
  if (h.w == 1.0 || h.w == 0.0) return Vec3(h);
  return Vec3(h) / h.w;
}

inline Vec3 Matrix4::TransformVector(const Vec3& v) const {
  Vec3 r;
  for (int j = 0; j < 3; ++j)
    r[j] = v.x * (*this)(0, j) + v.y * (*this)(1, j) + v.z * (*this)(2, j);
  return r;
}

}  // namespace reyes
