#include "reyes/pipeline/grid_cull.h"

#include <algorithm>
#include <cmath>

namespace reyes {

void DropBackfacing(const Grid& grid, bool perspective, DroppedMicropolygons& out) {
  const size_t n = static_cast<size_t>(grid.VertexCount());
  const std::vector<float>& normal = grid.Ng.size() >= 3 * n ? grid.Ng : grid.N;
  if (normal.size() < 3 * n || grid.P.size() < 3 * n) return;
  std::vector<uint8_t> away(n);
  for (size_t k = 0; k < n; ++k) {
    float d = perspective ? normal[k] * grid.P[k] + normal[n + k] * grid.P[n + k] +
                                normal[2 * n + k] * grid.P[2 * n + k]
                          : normal[2 * n + k];
    away[k] = d > 0.0f;
  }
  const int row = grid.nu + 1;
  out.drop.resize(static_cast<size_t>(grid.nu) * static_cast<size_t>(grid.nv), 0);
  for (int j = 0; j < grid.nv; ++j)
    for (int i = 0; i < grid.nu; ++i) {
      uint8_t& d = out.drop[static_cast<size_t>(j * grid.nu + i)];
      if (!d && away[j * row + i] && away[j * row + i + 1] && away[(j + 1) * row + i] &&
          away[(j + 1) * row + i + 1]) {
        d = 1;
        ++out.count;
      }
    }
}

void DropTouching(const std::vector<uint8_t>& bad, int nu, int nv, DroppedMicropolygons& out) {
  const int row = nu + 1;
  out.drop.resize(static_cast<size_t>(nu) * static_cast<size_t>(nv), 0);
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      uint8_t& d = out.drop[static_cast<size_t>(j * nu + i)];
      if (!d && (bad[static_cast<size_t>(j * row + i)] || bad[static_cast<size_t>(j * row + i + 1)] ||
                 bad[static_cast<size_t>((j + 1) * row + i)] || bad[static_cast<size_t>((j + 1) * row + i + 1)])) {
        d = 1;
        ++out.count;
      }
    }
}

void DropBehindEye(const Grid& grid, double eyeEpsilon, DroppedMicropolygons& out) {
  const size_t n = static_cast<size_t>(grid.VertexCount());
  if (grid.P.size() < 3 * n) return;
  std::vector<uint8_t> behind(n);
  for (size_t k = 0; k < n; ++k) behind[k] = !(grid.P[2 * n + k] > eyeEpsilon);
  DropTouching(behind, grid.nu, grid.nv, out);
}

std::vector<uint8_t> KeysBehindEye(const hider::ShadedGridStorage& shaded, double eyeEpsilon) {
  const size_t n = shaded.x.size(), keys = shaded.keyTimes.size();
  std::vector<uint8_t> behind;
  if (keys < 2 || shaded.keyZ.size() != keys * n) return behind;
  for (size_t q = 1; q < keys; ++q)
    for (size_t k = 0; k < n; ++k)
      if (!(shaded.keyZ[q * n + k] > eyeEpsilon)) {
        behind.resize(n, 0);
        behind[k] = 1;
      }
  return behind;
}

uint64_t DropNonFinite(const hider::ShadedGridStorage& shaded, DroppedMicropolygons& out) {
  const size_t n = shaded.x.size();
  std::vector<uint8_t> bad(n, 0);
  uint64_t points = 0;
  for (size_t k = 0; k < n; ++k) {
    float sum = shaded.x[k] + shaded.y[k] + shaded.z[k];
    for (int c = 0; c < 3; ++c) sum += shaded.ci[c][k] + shaded.oi[c][k];
    // A sum of finite floats may overflow to infinity: check one by one then.
    if (!std::isfinite(sum)) {
      bool finite = std::isfinite(shaded.x[k]) && std::isfinite(shaded.y[k]) && std::isfinite(shaded.z[k]);
      for (int c = 0; c < 3; ++c) finite = finite && std::isfinite(shaded.ci[c][k]) && std::isfinite(shaded.oi[c][k]);
      if (!finite) {
        bad[k] = 1;
        ++points;
      }
    }
  }
  if (points == 0) return 0;
  DropTouching(bad, shaded.nu, shaded.nv, out);
  return points;
}

std::vector<std::shared_ptr<const hider::ShadedGridStorage>> KeptRuns(const hider::ShadedGridStorage& shaded,
                                                                      const DroppedMicropolygons& dropped) {
  std::vector<std::shared_ptr<const hider::ShadedGridStorage>> runs;
  const int nu = shaded.nu, nv = shaded.nv, row = nu + 1;
  const size_t n = shaded.x.size();
  auto dropped_ = [&](int i, int j) { return dropped.drop[static_cast<size_t>(j * nu + i)] != 0; };
  for (int j = 0; j < nv; ++j) {
    int i = 0;
    while (i < nu) {
      if (dropped_(i, j)) {
        ++i;
        continue;
      }
      int end = i;
      while (end < nu && !dropped_(end, j)) ++end;
      auto part = std::make_shared<hider::ShadedGridStorage>();
      part->Resize(end - i, 1);
      for (size_t a = 0; a < shaded.aovData.size(); ++a) part->AddAov(shaded.aovData[a].first, shaded.aovComponents[a]);
      part->matte = shaded.matte;
      part->interpolation = shaded.interpolation;
      const bool masked = shaded.mask && shaded.maskU.size() == n && shaded.maskV.size() == n;
      if (masked) {
        part->mask = shaded.mask;
        part->maskU.resize(part->x.size());
        part->maskV.resize(part->x.size());
      }
      const int width = end - i + 1;
      const size_t keys = shaded.keyTimes.size();
      if (keys >= 2) {
        part->keyTimes = shaded.keyTimes;
        part->keyX.resize(keys * part->x.size());
        part->keyY.resize(keys * part->x.size());
        part->keyZ.resize(keys * part->x.size());
      }
      for (int r = 0; r < 2; ++r)
        for (int c = 0; c < width; ++c) {
          const size_t from = static_cast<size_t>((j + r) * row + i + c);
          const size_t to = static_cast<size_t>(r * width + c);
          part->x[to] = shaded.x[from];
          part->y[to] = shaded.y[from];
          part->z[to] = shaded.z[from];
          for (size_t q = 0; q < keys && keys >= 2; ++q) {
            part->keyX[q * part->x.size() + to] = shaded.keyX[q * n + from];
            part->keyY[q * part->x.size() + to] = shaded.keyY[q * n + from];
            part->keyZ[q * part->x.size() + to] = shaded.keyZ[q * n + from];
          }
          if (masked) {
            part->maskU[to] = shaded.maskU[from];
            part->maskV[to] = shaded.maskV[from];
          }
          for (int ch = 0; ch < 3; ++ch) {
            part->ci[ch][to] = shaded.ci[ch][from];
            part->oi[ch][to] = shaded.oi[ch][from];
          }
          for (size_t a = 0; a < shaded.aovData.size(); ++a)
            for (int ch = 0; ch < shaded.aovComponents[a]; ++ch)
              part->aovData[a].second[ch * 2 * width + to] = shaded.aovData[a].second[ch * n + from];
        }
      runs.push_back(std::move(part));
      i = end;
    }
  }
  if (runs.empty()) runs.push_back(std::make_shared<hider::ShadedGridStorage>());  // all dropped
  return runs;
}

uint64_t DropPoints(const Grid& grid, double eyeEpsilon, bool perspective, hider::ShadedGridStorage& shaded) {
  const size_t n = shaded.x.size();
  uint64_t bad = 0;
  const std::vector<uint8_t> movesBehind = perspective ? KeysBehindEye(shaded, eyeEpsilon) : std::vector<uint8_t>();
  for (size_t k = 0; k < n && k < shaded.radius.size(); ++k) {
    if (perspective && grid.P.size() >= 3 * n &&
        (!(grid.P[2 * n + k] > eyeEpsilon) || (!movesBehind.empty() && movesBehind[k]))) {
      shaded.radius[k] = 0.0f;
      continue;
    }
    bool finite = std::isfinite(shaded.x[k]) && std::isfinite(shaded.y[k]) && std::isfinite(shaded.z[k]) &&
                  std::isfinite(shaded.radius[k]);
    for (int c = 0; c < 3; ++c) finite = finite && std::isfinite(shaded.ci[c][k]) && std::isfinite(shaded.oi[c][k]);
    if (!finite) {
      shaded.radius[k] = 0.0f;
      ++bad;
    }
  }
  return bad;
}

void FrontRasterBound(const Grid& grid, const hider::ShadedGridStorage& shaded, double eyeEpsilon, float* x0,
                      float* y0, float* x1, float* y1) {
  const size_t n = static_cast<size_t>(grid.VertexCount());
  *x0 = *y0 = INFINITY;
  *x1 = *y1 = -INFINITY;
  for (size_t k = 0; k < n; ++k) {
    if (!(grid.P[2 * n + k] > eyeEpsilon)) continue;
    *x0 = std::min(*x0, shaded.x[k]);
    *y0 = std::min(*y0, shaded.y[k]);
    *x1 = std::max(*x1, shaded.x[k]);
    *y1 = std::max(*y1, shaded.y[k]);
  }
}

void GrowByLens(const hider::FrameOptions& fo, const hider::ShadedGridStorage& shaded, double eyeEpsilon,
                float* x0, float* y0, float* x1, float* y1) {
  double coc = 0.0;
  auto reach = [&](const std::vector<float>& z) {
    for (float d : z)
      if (d > eyeEpsilon) coc = std::max(coc, std::abs(double(fo.invFocalDistance) - 1.0 / d));
  };
  reach(shaded.z);
  reach(shaded.keyZ);
  *x0 -= static_cast<float>(std::abs(fo.lensX) * coc);
  *x1 += static_cast<float>(std::abs(fo.lensX) * coc);
  *y0 -= static_cast<float>(std::abs(fo.lensY) * coc);
  *y1 += static_cast<float>(std::abs(fo.lensY) * coc);
}

}  // namespace reyes
