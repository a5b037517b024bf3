#include "reyes/pipeline/shade.h"

#include <algorithm>
#include <cmath>

namespace reyes {

GridFields FallbackShadingFields() {
  return GridField::P | GridField::N | GridField::Cs | GridField::Os;
}

void ShadeFallback(const Grid& grid, FallbackSurface kind, bool perspective,
                   hider::ShadedGridStorage& out) {
  const size_t n = static_cast<size_t>(grid.VertexCount());
  const float* cs = grid.Cs.size() >= 3 * n ? grid.Cs.data() : nullptr;
  const float* os = grid.Os.size() >= 3 * n ? grid.Os.data() : nullptr;
  const bool facing = kind == FallbackSurface::Facing && grid.N.size() >= 3 * n && grid.P.size() >= 3 * n;
  const float* nx = facing ? grid.N.data() : nullptr;
  const float* px = facing ? grid.P.data() : nullptr;
  for (int c = 0; c < 3; ++c) {
    float* ci = out.ci[c].data();
    float* oi = out.oi[c].data();
    for (size_t k = 0; k < n; ++k) {
      float o = os ? os[c * n + k] : 1.0f;
      float col = cs ? cs[c * n + k] : 1.0f;
      oi[k] = o;
      ci[k] = o * col;
    }
  }
  if (!facing) return;
  // |N . I| with both normalised: a headlight, so the shape reads without lights.
  std::vector<float> term(n);
  for (size_t k = 0; k < n; ++k) {
    float Nx = nx[k], Ny = nx[n + k], Nz = nx[2 * n + k];
    float Ix = 0.0f, Iy = 0.0f, Iz = 1.0f;
    if (perspective) {
      Ix = px[k];
      Iy = px[n + k];
      Iz = px[2 * n + k];
    }
    float nn = Nx * Nx + Ny * Ny + Nz * Nz, ii = Ix * Ix + Iy * Iy + Iz * Iz;
    float d = Nx * Ix + Ny * Iy + Nz * Iz;
    term[k] = nn > 0.0f && ii > 0.0f ? std::min(1.0f, std::abs(d) / std::sqrt(nn * ii)) : 1.0f;
  }
  for (int c = 0; c < 3; ++c) {
    float* ci = out.ci[c].data();
    for (size_t k = 0; k < n; ++k) ci[k] *= term[k];
  }
}

void ProjectGrid(const Grid& grid, const Matrix4& m, hider::ShadedGridStorage& out, float* x0,
                 float* y0, float* x1, float* y1) {
  out.Resize(grid.nu, grid.nv);
  const size_t n = static_cast<size_t>(grid.VertexCount());
  const float* P = grid.P.data();
  float bx0 = INFINITY, by0 = INFINITY, bx1 = -INFINITY, by1 = -INFINITY;
  const double m00 = m(0, 0), m01 = m(0, 1), m03 = m(0, 3), m10 = m(1, 0), m11 = m(1, 1),
               m13 = m(1, 3), m20 = m(2, 0), m21 = m(2, 1), m23 = m(2, 3), m30 = m(3, 0),
               m31 = m(3, 1), m33 = m(3, 3);
  const bool points = grid.points && grid.width.size() >= n;
  if (points) out.radius.assign(n, 0.0f);
  const double scale = std::sqrt(std::fabs(m00 * m11 - m01 * m10));
  for (size_t k = 0; k < n; ++k) {
    double x = P[k], y = P[n + k], z = P[2 * n + k];
    double hx = x * m00 + y * m10 + z * m20 + m30;
    double hy = x * m01 + y * m11 + z * m21 + m31;
    double hw = x * m03 + y * m13 + z * m23 + m33;
    double inv = hw != 0.0 ? 1.0 / hw : 0.0;
    float rx = static_cast<float>(hx * inv), ry = static_cast<float>(hy * inv);
    out.x[k] = rx;
    out.y[k] = ry;
    out.z[k] = static_cast<float>(z);
    float reach = 0.0f;
    if (points) {
      // A camera-space length d across the view at this depth spans d *
      // sqrt(|det|) / |w| pixels (the raster scale, equal in x and y for
      // square pixels): perspective divides by depth, orthographic does not.
      reach = static_cast<float>(0.5 * grid.width[k] * scale * std::fabs(inv));
      out.radius[k] = reach;
    }
    bx0 = std::min(bx0, rx - reach);
    by0 = std::min(by0, ry - reach);
    bx1 = std::max(bx1, rx + reach);
    by1 = std::max(by1, ry + reach);
  }
  // A trimmed grid carries its mask and the (u, v) the mask is tested at.
  out.mask = grid.mask;
  if (grid.mask && grid.u.size() == n && grid.v.size() == n) {
    out.maskU = grid.u;
    out.maskV = grid.v;
  } else {
    out.mask.reset();
    out.maskU.clear();
    out.maskV.clear();
  }
  *x0 = bx0;
  *y0 = by0;
  *x1 = bx1;
  *y1 = by1;
}

void ProjectMotion(const Grid& grid, const Matrix4& m, const std::vector<float>& keyTimes,
                   const std::vector<std::vector<float>>& keyP, bool perspective, double eyeEpsilon,
                   hider::ShadedGridStorage& out, float* x0, float* y0, float* x1, float* y1) {
  const size_t n = static_cast<size_t>(grid.VertexCount());
  const size_t keys = keyTimes.size();
  if (keys < 2 || keyP.size() != keys || out.x.size() != n) return;
  for (size_t q = 1; q < keys; ++q)
    if (keyP[q].size() < 3 * n) return;
  out.keyTimes = keyTimes;
  out.keyX.resize(keys * n);
  out.keyY.resize(keys * n);
  out.keyZ.resize(keys * n);
  std::copy(out.x.begin(), out.x.end(), out.keyX.begin());
  std::copy(out.y.begin(), out.y.end(), out.keyY.begin());
  std::copy(out.z.begin(), out.z.end(), out.keyZ.begin());
  for (size_t q = 1; q < keys; ++q) {
    const float* P = keyP[q].data();
    float* kx = &out.keyX[q * n];
    float* ky = &out.keyY[q * n];
    float* kz = &out.keyZ[q * n];
    for (size_t k = 0; k < n; ++k) {
      // ProjectGrid's arithmetic.
      const double x = P[k], y = P[n + k], z = P[2 * n + k];
      const double hx = x * m(0, 0) + y * m(1, 0) + z * m(2, 0) + m(3, 0);
      const double hy = x * m(0, 1) + y * m(1, 1) + z * m(2, 1) + m(3, 1);
      const double hw = x * m(0, 3) + y * m(1, 3) + z * m(2, 3) + m(3, 3);
      const double inv = hw != 0.0 ? 1.0 / hw : 0.0;
      kx[k] = static_cast<float>(hx * inv);
      ky[k] = static_cast<float>(hy * inv);
      kz[k] = static_cast<float>(z);
      if (perspective && !(z > eyeEpsilon)) continue;
      const float reach = out.radius.size() == n ? out.radius[k] : 0.0f;
      *x0 = std::min(*x0, kx[k] - reach);
      *y0 = std::min(*y0, ky[k] - reach);
      *x1 = std::max(*x1, kx[k] + reach);
      *y1 = std::max(*y1, ky[k] + reach);
    }
  }
}

bool AllBackfacing(const Grid& grid, bool perspective) {
  const size_t n = static_cast<size_t>(grid.VertexCount());
  const std::vector<float>& normal = grid.Ng.size() >= 3 * n ? grid.Ng : grid.N;
  if (normal.size() < 3 * n || grid.P.size() < 3 * n) return false;
  const float* N = normal.data();
  const float* P = grid.P.data();
  for (size_t k = 0; k < n; ++k) {
    float d = perspective ? N[k] * P[k] + N[n + k] * P[n + k] + N[2 * n + k] * P[2 * n + k]
                          : N[2 * n + k];
    if (d <= 0.0f) return false;  // faces the eye (or edge-on)
  }
  return true;
}

}  // namespace reyes
