// The bucket's path for grids that move during the shutter and for frames
// with depth of field (bucket.h, "Motion blur and depth of field"): every
// sample sees the micropolygon where it is at the sample's time through
// the sample's lens position.

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "hider/bucket.h"
#include "hider/coverage.h"

namespace hider {
namespace {

using namespace coverage;

// The concentric map of the unit square onto the unit disk (Shirley and
// Chiu): strata of the square stay compact, equal-area regions of the disk.
inline void ConcentricDisk(float u, float v, float* du, float* dv) {
  const float a = 2.0f * u - 1.0f, b = 2.0f * v - 1.0f;
  if (a == 0.0f && b == 0.0f) {
    *du = *dv = 0.0f;
    return;
  }
  constexpr float kQuarterPi = 0.785398163f;
  float r, phi;
  if (std::abs(a) > std::abs(b)) {
    r = a;
    phi = kQuarterPi * (b / a);
  } else {
    r = b;
    phi = 2.0f * kQuarterPi - kQuarterPi * (a / b);
  }
  *du = r * std::cos(phi);
  *dv = r * std::sin(phi);
}

// Where a sample at shutter time t lies between a grid's motion keys: the
// key before it and the weight of the key after.
inline void KeySegment(const float* times, int keys, float t, int* q, float* w) {
  int k = 0;
  while (k + 2 < keys && t >= times[k + 1]) ++k;
  const float span = times[k + 1] - times[k];
  float f = span > 0.0f ? (t - times[k]) / span : 0.0f;
  *q = k;
  *w = std::min(1.0f, std::max(0.0f, f));
}

// The values a covered sample stores (Ci Oi and the frame's AOVs, stride
// floats), read from a grid's planes: planes[q] is plane q, null for an
// AOV the grid lacks (0).
struct Planes {
  std::vector<const float*> planes;
  int stride = 6;
  // The values at barycentrics b of grid vertices v (smooth grids).
  void At(const int* v, const double* b, float* out) const {
    const float b0 = float(b[0]), b1 = float(b[1]), b2 = float(b[2]);
    for (int q = 0; q < stride; ++q) {
      const float* p = planes[std::size_t(q)];
      out[q] = p ? b0 * p[v[0]] + b1 * p[v[1]] + b2 * p[v[2]] : 0.0f;
    }
  }
  // The mean of four vertices (constant grids: the micropolygon's centre).
  void Centre(const int* v, float* out) const {
    for (int q = 0; q < stride; ++q) {
      const float* p = planes[std::size_t(q)];
      out[q] = p ? 0.25f * ((p[v[0]] + p[v[1]]) + (p[v[2]] + p[v[3]])) : 0.0f;
    }
  }
  // Vertex k's own values (points).
  void Vertex(std::size_t k, float* out) const {
    for (int q = 0; q < stride; ++q) {
      const float* p = planes[std::size_t(q)];
      out[q] = p ? p[k] : 0.0f;
    }
  }
};

Planes GridPlanes(const ShadedGrid& grid, const FrameOptions& opt, const std::vector<int>& aovMap, int stride) {
  Planes p;
  p.stride = stride;
  const std::size_t n = grid.VertexCount();
  for (int c = 0; c < 3; ++c) p.planes.push_back(grid.ci[c]);
  for (int c = 0; c < 3; ++c) p.planes.push_back(grid.oi[c]);
  for (std::size_t a = 0; a < opt.aovs.size(); ++a) {
    const int comps = opt.aovs[a].Components();
    const int g = aovMap[a];
    for (int c = 0; c < comps; ++c)
      p.planes.push_back(g < 0 ? nullptr
                               : grid.aovs[std::size_t(g)].data +
                                     std::size_t(std::min(c, grid.aovs[std::size_t(g)].components - 1)) * n);
  }
  return p;
}

// A grid's vertices over the shutter (its keys, or its one position) and
// the frame's lens.
struct Motion {
  int keys = 1;
  std::size_t n = 0;
  const float *x = nullptr, *y = nullptr, *z = nullptr, *times = nullptr;
  bool dof = false;
  float lensX = 0.0f, lensY = 0.0f, invFocus = 0.0f;

  Motion(const ShadedGrid& grid, const FrameOptions& opt)
      : keys(grid.Moving() ? grid.motionKeys : 1),
        n(grid.VertexCount()),
        x(grid.Moving() ? grid.keyX : grid.x),
        y(grid.Moving() ? grid.keyY : grid.y),
        z(grid.Moving() ? grid.keyZ : grid.z),
        times(grid.keyTimes),
        dof(opt.DepthOfField()),
        lensX(opt.lensX),
        lensY(opt.lensY),
        invFocus(opt.invFocalDistance) {}

  // The raster bound b = x0 x1 y0 y1 z0 z1 of vertices v[0, count) over
  // the shutter, x and y grown by `grow` and by the largest circle of
  // confusion (a little more, for the per-sample rounding); false when a
  // value is not finite.
  bool Bound(const int* v, int count, float grow, float* b) const {
    float x0 = kInfinity, x1 = -kInfinity, y0 = kInfinity, y1 = -kInfinity;
    float z0 = kInfinity, z1 = -kInfinity, coc = 0.0f;
    for (int q = 0; q < keys; ++q)
      for (int i = 0; i < count; ++i) {
        const std::size_t at = std::size_t(q) * n + std::size_t(v[i]);
        x0 = std::min(x0, x[at]);
        x1 = std::max(x1, x[at]);
        y0 = std::min(y0, y[at]);
        y1 = std::max(y1, y[at]);
        z0 = std::min(z0, z[at]);
        z1 = std::max(z1, z[at]);
        if (dof) coc = std::max(coc, std::abs(invFocus - 1.0f / z[at]));
      }
    if (!(std::isfinite(x0) && std::isfinite(x1) && std::isfinite(y0) && std::isfinite(y1) &&
          std::isfinite(z0) && std::isfinite(z1) && std::isfinite(coc)))
      return false;
    const float gx = grow + (dof ? std::abs(lensX) * coc * 1.0001f + 1e-4f : 0.0f);
    const float gy = grow + (dof ? std::abs(lensY) * coc * 1.0001f + 1e-4f : 0.0f);
    b[0] = x0 - gx;
    b[1] = x1 + gx;
    b[2] = y0 - gy;
    b[3] = y1 + gy;
    b[4] = z0;
    b[5] = z1;
    return true;
  }

  // Where shutter time t lies between the keys: the key before it and the
  // weight of the key after (0 and 0 when the grid stands still).
  void Segment(float t, int* q, float* w) const {
    *q = 0;
    *w = 0.0f;
    if (keys > 1) KeySegment(times, keys, t, q, w);
  }

  // Vertices v[0, count) at segment (q, w) (Segment) seen through lens
  // offset (lu, lv) in the unit disk: raster X, Y and depth Z.
  void At(const int* v, int count, int q, float w, float lu, float lv, float* X, float* Y, float* Z) const {
    if (keys > 1) {
      const std::size_t a = std::size_t(q) * n, b = a + n;
      for (int i = 0; i < count; ++i) {
        const std::size_t k = std::size_t(v[i]);
        X[i] = x[a + k] + w * (x[b + k] - x[a + k]);
        Y[i] = y[a + k] + w * (y[b + k] - y[a + k]);
        Z[i] = z[a + k] + w * (z[b + k] - z[a + k]);
      }
    } else {
      for (int i = 0; i < count; ++i) {
        X[i] = x[v[i]];
        Y[i] = y[v[i]];
        Z[i] = z[v[i]];
      }
    }
    if (dof) {
      const float ou = lu * lensX, ov = lv * lensY;
      for (int i = 0; i < count; ++i) {
        const float f = invFocus - 1.0f / Z[i];
        X[i] += ou * f;
        Y[i] += ov * f;
      }
    }
  }

  // A cheap, conservative first test of a sample against vertices v[0,
  // count): their bound at each key (and the range of 1/fd - 1/z over the
  // keys), from which the bound at a sample's time through its lens
  // follows without moving a vertex.
  struct Reach {
    static constexpr int kInlineKeys = 8;
    float inlineBounds[4 * kInlineKeys];
    std::vector<float> heapBounds;
    float* bounds = inlineBounds;  // per key: x0 x1 y0 y1
    float fmin = 0.0f, fmax = 0.0f;
  };
  void SetReach(const int* v, int count, Reach& r) const {
    if (keys > Reach::kInlineKeys) {
      r.heapBounds.resize(std::size_t(4 * keys));
      r.bounds = r.heapBounds.data();
    }
    r.fmin = kInfinity;
    r.fmax = -kInfinity;
    for (int q = 0; q < keys; ++q) {
      float* b = r.bounds + 4 * q;
      b[0] = b[2] = kInfinity;
      b[1] = b[3] = -kInfinity;
      for (int i = 0; i < count; ++i) {
        const std::size_t at = std::size_t(q) * n + std::size_t(v[i]);
        b[0] = std::min(b[0], x[at]);
        b[1] = std::max(b[1], x[at]);
        b[2] = std::min(b[2], y[at]);
        b[3] = std::max(b[3], y[at]);
        const float f = invFocus - 1.0f / z[at];
        r.fmin = std::min(r.fmin, f);
        r.fmax = std::max(r.fmax, f);
      }
    }
  }
  // False when the vertices cannot reach (sx, sy) at segment (q, w)
  // through lens (lu, lv), grown by `grow`: their bound at that time (the
  // keys' bounds interpolated: each vertex moves linearly between them)
  // shifted by every lens offset their depths allow.
  bool MayReach(const Reach& r, int q, float w, float lu, float lv, float grow, float sx, float sy) const {
    const float* a = r.bounds + 4 * q;
    float b[4] = {a[0], a[1], a[2], a[3]};
    if (keys > 1) {
      const float* c = a + 4;
      for (int k = 0; k < 4; ++k) b[k] += w * (c[k] - a[k]);
    }
    if (dof) {
      const float ou = lu * lensX, ov = lv * lensY;
      b[0] += std::min(ou * r.fmin, ou * r.fmax);
      b[1] += std::max(ou * r.fmin, ou * r.fmax);
      b[2] += std::min(ov * r.fmin, ov * r.fmax);
      b[3] += std::max(ov * r.fmin, ov * r.fmax);
    }
    // A margin for the rounding of the interpolations and offsets.
    const float mx = grow + 1e-3f + 1e-5f * (std::abs(b[0]) + std::abs(b[1]));
    const float my = grow + 1e-3f + 1e-5f * (std::abs(b[2]) + std::abs(b[3]));
    return sx >= b[0] - mx && sx <= b[1] + mx && sy >= b[2] - my && sy <= b[3] + my;
  }
};

}  // namespace

void Bucket::MaterializeBlur() {
  if (blurMaterialized_) return;
  blurMaterialized_ = true;
  const std::size_t n = sampleCount_;
  sampleTime_.assign(n, 0.0f);
  sampleLensU_.assign(n, 0.0f);
  sampleLensV_.assign(n, 0.0f);
  std::vector<PixelSample> ps(std::size_t(xs_) * std::size_t(ys_));
  for (int py = samplePixels_.y0; py < samplePixels_.y1; ++py) {
    for (int px = samplePixels_.x0; px < samplePixels_.x1; ++px) {
      frame_.Sampler().Generate(px, py, ps.data());
      const int row0 = (py - samplePixels_.y0) * ys_, col0 = (px - samplePixels_.x0) * xs_;
      for (int j = 0; j < ys_; ++j)
        for (int i = 0; i < xs_; ++i) {
          const PixelSample& p = ps[std::size_t(j * xs_ + i)];
          const std::size_t s = std::size_t(row0 + j) * std::size_t(strataW_) + std::size_t(col0 + i);
          sampleTime_[s] = p.time;
          ConcentricDisk(p.lensU, p.lensV, &sampleLensU_[s], &sampleLensV_[s]);
        }
    }
  }
}

void Bucket::Store(std::size_t s, float z, const float* val, bool opaque, bool matte) {
  if (opaque) {
    opaqueZ_[s] = z;
    opaqueMatte_[s] = matte ? 1 : 0;
    float* dst = &opaqueData_[s * std::size_t(stride_)];
    if (matte) std::fill(dst, dst + stride_, 0.0f);
    else std::memcpy(dst, val, std::size_t(stride_) * sizeof(float));
    return;
  }
  ListNode node;
  node.z = z;
  node.next = listHead_[s];
  node.seq = seq_++;
  node.matte = matte;
  node.data = std::uint32_t(listData_.size());
  listData_.insert(listData_.end(), val, val + stride_);
  listHead_[s] = std::int32_t(nodes_.size());
  nodes_.push_back(node);
}

void Bucket::InsertBlurred(const ShadedGrid& grid) {
  if (grid.nu <= 0 || grid.nv <= 0 || !Samplable(grid)) return;
  MaterializeBlur();
  const FrameOptions& opt = frame_.Options();
  MapAovs(grid);
  const Planes planes = GridPlanes(grid, opt, aovMap_, stride_);
  const Motion motion(grid, opt);
  const float rx0 = float(samplePixels_.x0), ry0 = float(samplePixels_.y0);
  const float rx1 = float(samplePixels_.x1), ry1 = float(samplePixels_.y1);
  const float nearClip = opt.nearClip, farClip = opt.farClip;
  const float* thr = opt.opacityThreshold;
  const bool constant = grid.interpolation == ShadingInterpolation::Constant;
  const bool masked = grid.mask && grid.maskU && grid.maskV;
  const int rowStride = grid.nu + 1;
  std::vector<float> val(static_cast<std::size_t>(stride_));
  std::uint64_t tested = 0, hits = 0, micropolygons = 0;
  // Triangle 0 reads edges 1, 4, 0 (opposite its vertices), triangle 1 edges 2, 3, 4.
  static constexpr int kTriEdges[2][3] = {{1, 4, 0}, {2, 3, 4}};
  double ev[5][kChunk];
  Motion::Reach reach;
  for (int j = 0; j < grid.nv; ++j) {
    for (int i = 0; i < grid.nu; ++i) {
      const int k00 = j * rowStride + i;
      // The corners in the order v00 v10 v11 v01 (local vertices 0..3).
      const int corner[4] = {k00, k00 + 1, k00 + rowStride + 1, k00 + rowStride};
      // The bound over the shutter and the lens; the negated comparisons
      // below also reject NaN.
      float bound[6];
      if (!motion.Bound(corner, 4, 0.0f, bound)) continue;
      const float xmin = bound[0], xmax = bound[1], ymin = bound[2], ymax = bound[3];
      if (!(bound[5] >= nearClip && bound[4] <= farClip)) continue;
      if (!(xmax >= rx0 && xmin < rx1 && ymax >= ry0 && ymin < ry1)) continue;
      ++micropolygons;
      int c0, c1, r0, r1;
      StrataRange(xmin, xmax, ymin, ymax, &c0, &c1, &r0, &r1);
      bool opaque = true;
      if (constant) {
        planes.Centre(corner, val.data());
        for (int ch = 0; ch < 3; ++ch)
          if (!(val[std::size_t(3 + ch)] >= thr[ch])) opaque = false;
      } else {
        for (int v = 0; v < 4 && opaque; ++v)
          for (int ch = 0; ch < 3; ++ch)
            if (!(grid.oi[ch][corner[v]] >= thr[ch])) opaque = false;
      }
      bool any = false;
      motion.SetReach(corner, 4, reach);
      for (int r = r0; r <= r1; ++r) {
        for (int c = c0; c <= c1; ++c) {
          const std::size_t s = std::size_t(r) * std::size_t(strataW_) + std::size_t(c);
          const float sx = sampleX_[s], sy = sampleY_[s];
          if (sx < xmin || sx > xmax || sy < ymin || sy > ymax) continue;
          int q;
          float w;
          motion.Segment(sampleTime_[s], &q, &w);
          const float lu = sampleLensU_[s], lv = sampleLensV_[s];
          if (!motion.MayReach(reach, q, w, lu, lv, 0.0f, sx, sy)) continue;
          // The four vertices at the sample's time, through its lens.
          float X[4], Y[4], Z[4];
          motion.At(corner, 4, q, w, lu, lv, X, Y, Z);
          if (sx < std::min(std::min(X[0], X[1]), std::min(X[2], X[3])) ||
              sx > std::max(std::max(X[0], X[1]), std::max(X[2], X[3])) ||
              sy < std::min(std::min(Y[0], Y[1]), std::min(Y[2], Y[3])) ||
              sy > std::max(std::max(Y[0], Y[1]), std::max(Y[2], Y[3])))
            continue;
          ++tested;
          Edge edge[5];
          SetupEdge(X, Y, 0, 1, edge[0]);
          SetupEdge(X, Y, 1, 2, edge[1]);
          SetupEdge(X, Y, 2, 3, edge[2]);
          SetupEdge(X, Y, 3, 0, edge[3]);
          SetupEdge(X, Y, 0, 2, edge[4]);
          Triangle tri[2];
          SetupTriangle(X, Y, 0, 1, 2, edge[1].swapped, !edge[4].swapped, edge[0], edge[0].swapped, tri[0]);
          SetupTriangle(X, Y, 0, 2, 3, edge[2].swapped, edge[3].swapped, edge[4], edge[4].swapped, tri[1]);
          if (!tri[0].valid && !tri[1].valid) continue;
          float px[2] = {sx, sx}, py[2] = {sy, sy};
          std::uint64_t first = 0;
          if (!CoverMask(edge, tri, px, py, 1, ev, &first)) continue;
          const int t = (first & 1) ? 0 : 1;
          TriangleDepth td;
          SetupTriangleDepth(tri[t], Z, kTriEdges[t][0], kTriEdges[t][1], kTriEdges[t][2], td);
          double bary[3];
          for (int q = 0; q < 3; ++q) bary[q] = ev[td.edge[q]][0] * td.scale[q];
          const int gv[3] = {corner[tri[t].vert[0]], corner[tri[t].vert[1]], corner[tri[t].vert[2]]};
          if (masked) {
            const float su = float(bary[0] * double(grid.maskU[gv[0]]) + bary[1] * double(grid.maskU[gv[1]]) +
                                   bary[2] * double(grid.maskU[gv[2]]));
            const float sv = float(bary[0] * double(grid.maskV[gv[0]]) + bary[1] * double(grid.maskV[gv[1]]) +
                                   bary[2] * double(grid.maskV[gv[2]]));
            if (!grid.mask->Keeps(su, sv)) continue;
          }
          ++hits;
          const float sz = float(bary[0] * td.z[0] + bary[1] * td.z[1] + bary[2] * td.z[2]);
          if (!(sz >= nearClip && sz <= farClip)) continue;
          if (!(sz < opaqueZ_[s])) continue;
          if (!constant) planes.At(gv, bary, val.data());
          any = true;
          Store(s, sz, val.data(), opaque, grid.matte);
        }
      }
      if (any && !opaque) anyTransparent_ = true;
    }
  }
  stats_.micropolygons += micropolygons;
  stats_.samplesTested += tested;
  stats_.samplesHit += hits;
}

void Bucket::InsertBlurredPoints(const ShadedGrid& grid) {
  if (grid.nu < 0 || grid.nv < 0 || !grid.radius || !Samplable(grid)) return;
  MaterializeBlur();
  const FrameOptions& opt = frame_.Options();
  const std::size_t n = grid.VertexCount();
  MapAovs(grid);
  const Planes planes = GridPlanes(grid, opt, aovMap_, stride_);
  const Motion motion(grid, opt);
  const float rx0 = float(samplePixels_.x0), ry0 = float(samplePixels_.y0);
  const float rx1 = float(samplePixels_.x1), ry1 = float(samplePixels_.y1);
  const float* thr = opt.opacityThreshold;
  std::vector<float> val(static_cast<std::size_t>(stride_));
  std::uint64_t tested = 0, hits = 0, disks = 0;
  Motion::Reach reach;
  for (std::size_t k = 0; k < n; ++k) {
    const float radius = grid.radius[k];
    if (!(radius > 0.0f) || !std::isfinite(radius)) continue;
    const int vertex = int(k);
    float bound[6];
    if (!motion.Bound(&vertex, 1, radius, bound)) continue;
    if (!(bound[5] >= opt.nearClip && bound[4] <= opt.farClip)) continue;
    if (!(bound[1] >= rx0 && bound[0] < rx1 && bound[3] >= ry0 && bound[2] < ry1)) continue;
    ++disks;
    int c0, c1, r0, r1;
    StrataRange(bound[0], bound[1], bound[2], bound[3], &c0, &c1, &r0, &r1);
    planes.Vertex(k, val.data());
    bool opaque = true;
    for (int ch = 0; ch < 3; ++ch)
      if (!(val[std::size_t(3 + ch)] >= thr[ch])) opaque = false;
    const double rr = double(radius) * double(radius);
    bool any = false;
    motion.SetReach(&vertex, 1, reach);
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) {
        const std::size_t s = std::size_t(r) * std::size_t(strataW_) + std::size_t(c);
        int q;
        float w;
        motion.Segment(sampleTime_[s], &q, &w);
        const float lu = sampleLensU_[s], lv = sampleLensV_[s];
        if (!motion.MayReach(reach, q, w, lu, lv, radius, sampleX_[s], sampleY_[s])) continue;
        float cx, cy, cz;
        motion.At(&vertex, 1, q, w, lu, lv, &cx, &cy, &cz);
        ++tested;
        const double dx = double(sampleX_[s]) - double(cx), dy = double(sampleY_[s]) - double(cy);
        if (!(dx * dx + dy * dy < rr)) continue;
        ++hits;
        if (!(cz >= opt.nearClip && cz <= opt.farClip)) continue;
        if (!(cz < opaqueZ_[s])) continue;
        any = true;
        Store(s, cz, val.data(), opaque, grid.matte);
      }
    }
    if (any && !opaque) anyTransparent_ = true;
  }
  stats_.micropolygons += disks;
  stats_.samplesTested += tested;
  stats_.samplesHit += hits;
}

}  // namespace hider
