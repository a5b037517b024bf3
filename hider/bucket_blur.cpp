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

  // A grid that stands still: 1/fd - 1/z of vertices v[0, count), which
  // At would compute per sample (the same values, once).
  void StillFocus(const int* v, int count, float* f) const {
    for (int i = 0; i < count; ++i) f[i] = invFocus - 1.0f / z[v[i]];
  }
  // At for a grid that stands still, with StillFocus's values.
  void StillAt(const int* v, int count, const float* f, float lu, float lv, float* X, float* Y, float* Z) const {
    const float ou = lu * lensX, ov = lv * lensY;
    for (int i = 0; i < count; ++i) {
      X[i] = x[v[i]] + ou * f[i];
      Y[i] = y[v[i]] + ov * f[i];
      Z[i] = z[v[i]];
    }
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

  // The bound out = x0 x1 y0 y1 of vertices with reach r over the samples
  // of a bin (range: its least and greatest time, lens u and lens v), grown
  // by `grow` and MayReach's margin: the bounds at the interval's ends and
  // at the keys inside it, shifted by the lens offsets the bin allows.
  void BinBound(const Reach& r, const float* range, float grow, float* out) const {
    int q0, q1;
    float w0, w1;
    Segment(range[0], &q0, &w0);
    Segment(range[1], &q1, &w1);
    auto at = [&](int q, float w, float* b) {
      const float* a = r.bounds + 4 * q;
      for (int k = 0; k < 4; ++k) b[k] = a[k];
      if (keys > 1)
        for (int k = 0; k < 4; ++k) b[k] += w * (a[4 + k] - a[k]);
    };
    float b[4], e[4];
    at(q0, w0, b);
    at(q1, w1, e);
    b[0] = std::min(b[0], e[0]);
    b[1] = std::max(b[1], e[1]);
    b[2] = std::min(b[2], e[2]);
    b[3] = std::max(b[3], e[3]);
    for (int q = q0 + 1; q <= q1 && keys > 1; ++q) {
      const float* k = r.bounds + 4 * q;
      b[0] = std::min(b[0], k[0]);
      b[1] = std::max(b[1], k[1]);
      b[2] = std::min(b[2], k[2]);
      b[3] = std::max(b[3], k[3]);
    }
    if (dof) {
      auto shift = [&](float l0, float l1, float scale, float* lo, float* hi) {
        const float p[4] = {l0 * scale * r.fmin, l0 * scale * r.fmax, l1 * scale * r.fmin, l1 * scale * r.fmax};
        *lo += std::min(std::min(p[0], p[1]), std::min(p[2], p[3]));
        *hi += std::max(std::max(p[0], p[1]), std::max(p[2], p[3]));
      };
      shift(range[2], range[3], lensX, &b[0], &b[1]);
      shift(range[4], range[5], lensY, &b[2], &b[3]);
    }
    const float mx = grow + 2e-3f + 2e-5f * (std::abs(b[0]) + std::abs(b[1]));
    const float my = grow + 2e-3f + 2e-5f * (std::abs(b[2]) + std::abs(b[3]));
    out[0] = b[0] - mx;
    out[1] = b[1] + mx;
    out[2] = b[2] - my;
    out[3] = b[3] + my;
  }
};

// The bucket's samples as the blurred paths read them.
struct SampleSpace {
  const float *x, *y, *time, *lensU, *lensV;
  int strataW = 0, strataH = 0, xs = 1, ys = 1;
  PixelRect pixels;                 // the sample pixels
  const BlurBins* bins = nullptr;   // null: visit the strata range plainly
};

// Blur (in pixels) from which a micropolygon visits its samples bin by bin.
constexpr float kBinnedBlur = 2.0f;

// Calls visit(s) for every sample s inside bound b = x0 x1 y0 y1 that the
// vertices with reach r may cover at its time through its lens (a
// superset; visit makes the exact test). A little blur: the strata range
// of b; more: bin by bin, the pixels of the bin's bound (BinBound) only.
template <class Visit>
void ForReachable(const SampleSpace& sp, const Motion& m, const Motion::Reach& r, const float* b, float grow,
                  Visit visit) {
  const float* still = r.bounds;  // the bound at the first key, less the lens
  const float blur = std::max((b[1] - b[0]) - (still[1] - still[0]), (b[3] - b[2]) - (still[3] - still[2])) - 2.0f * grow;
  const float rx0 = float(sp.pixels.x0), ry0 = float(sp.pixels.y0);
  if (!sp.bins || !(blur >= kBinnedBlur)) {
    int c0, c1, r0, r1;
    StrataRangeOf(rx0, ry0, sp.xs, sp.ys, sp.strataW, sp.strataH, b[0], b[1], b[2], b[3], &c0, &c1, &r0, &r1);
    for (int row = r0; row <= r1; ++row)
      for (int col = c0; col <= c1; ++col) {
        const std::size_t s = std::size_t(row) * std::size_t(sp.strataW) + std::size_t(col);
        if (sp.x[s] < b[0] || sp.x[s] > b[1] || sp.y[s] < b[2] || sp.y[s] > b[3]) continue;
        visit(s);
      }
    return;
  }
  const BlurBins& bins = *sp.bins;
  const int width = sp.pixels.Width(), height = sp.pixels.Height();
  const std::size_t pixelCount = std::size_t(width) * std::size_t(height);
  for (int bin = 0; bin < bins.Count(); ++bin) {
    const float* range = &bins.range[std::size_t(bin) * 6];
    if (range[0] > range[1]) continue;  // no sample
    float bb[4];
    m.BinBound(r, range, grow, bb);
    bb[0] = std::max(bb[0], b[0]);
    bb[1] = std::min(bb[1], b[1]);
    bb[2] = std::max(bb[2], b[2]);
    bb[3] = std::min(bb[3], b[3]);
    if (!(bb[0] <= bb[1] && bb[2] <= bb[3])) continue;
    // Sample pixels whose samples may lie in bb: a sample of pixel p lies
    // in [p, p + 1) (PixelSampler keeps it below the edge), so a sample at
    // or beyond bb[0] is in pixel floor(bb[0]) or later (exact in double).
    const int px0 = ClampedIndex(std::floor(double(bb[0]) - rx0), width - 1);
    const int px1 = ClampedIndex(std::floor(double(bb[1]) - rx0), width - 1);
    const int py0 = ClampedIndex(std::floor(double(bb[2]) - ry0), height - 1);
    const int py1 = ClampedIndex(std::floor(double(bb[3]) - ry0), height - 1);
    const std::uint32_t* start = &bins.start[std::size_t(bin) * pixelCount];
    for (int py = py0; py <= py1; ++py)
      for (int px = px0; px <= px1; ++px) {
        const std::size_t p = std::size_t(py) * std::size_t(width) + std::size_t(px);
        for (std::uint32_t e = start[p]; e < start[p + 1]; ++e) {
          const std::size_t s = bins.samples[e];
          if (sp.x[s] < bb[0] || sp.x[s] > bb[1] || sp.y[s] < bb[2] || sp.y[s] > bb[3]) continue;
          visit(s);
        }
      }
  }
}

}  // namespace

const BlurBins& Bucket::Bins(bool moving) {
  BlurBins& bins = moving ? motionBins_ : lensBins_;
  if (bins.built) return bins;
  bins.built = true;
  const bool dof = frame_.Options().DepthOfField();
  const int perPixel = xs_ * ys_;
  bins.lensX = dof ? std::min(xs_, 8) : 1;
  bins.lensY = dof ? std::min(ys_, 8) : 1;
  bins.time = moving ? std::max(1, std::min({16, perPixel, 256 / (bins.lensX * bins.lensY)})) : 1;
  const int count = bins.Count();
  const int width = samplePixels_.Width();
  const std::size_t pixelCount = std::size_t(width) * std::size_t(samplePixels_.Height());
  auto binOf = [&](std::size_t s) {
    const int t = std::min(bins.time - 1, int(sampleTime_[s] * float(bins.time)));
    const int u = std::min(bins.lensX - 1, std::max(0, int((sampleLensU_[s] + 1.0f) * 0.5f * float(bins.lensX))));
    const int v = std::min(bins.lensY - 1, std::max(0, int((sampleLensV_[s] + 1.0f) * 0.5f * float(bins.lensY))));
    return (t * bins.lensY + v) * bins.lensX + u;
  };
  auto pixelOf = [&](std::size_t s) {
    const std::size_t row = s / std::size_t(strataW_), col = s % std::size_t(strataW_);
    return (row / std::size_t(ys_)) * std::size_t(width) + col / std::size_t(xs_);
  };
  bins.start.assign(std::size_t(count) * pixelCount + 1, 0);
  bins.range.assign(std::size_t(count) * 6, 0.0f);
  for (int b = 0; b < count; ++b) {
    float* r = &bins.range[std::size_t(b) * 6];
    r[0] = r[2] = r[4] = kInfinity;
    r[1] = r[3] = r[5] = -kInfinity;
  }
  for (std::size_t s = 0; s < sampleCount_; ++s) {
    const int b = binOf(s);
    ++bins.start[std::size_t(b) * pixelCount + pixelOf(s) + 1];
    float* r = &bins.range[std::size_t(b) * 6];
    r[0] = std::min(r[0], sampleTime_[s]);
    r[1] = std::max(r[1], sampleTime_[s]);
    r[2] = std::min(r[2], sampleLensU_[s]);
    r[3] = std::max(r[3], sampleLensU_[s]);
    r[4] = std::min(r[4], sampleLensV_[s]);
    r[5] = std::max(r[5], sampleLensV_[s]);
  }
  for (std::size_t k = 1; k < bins.start.size(); ++k) bins.start[k] += bins.start[k - 1];
  bins.samples.assign(sampleCount_, 0);
  std::vector<std::uint32_t> fill(bins.start.begin(), bins.start.end() - 1);
  for (std::size_t s = 0; s < sampleCount_; ++s)
    bins.samples[fill[std::size_t(binOf(s)) * pixelCount + pixelOf(s)]++] = std::uint32_t(s);
  return bins;
}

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
  if (z == opaqueZ_[s] && !(opaque && OpaqueTieWins(s, val, matte))) return;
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
  const SampleSpace space{sampleX_.data(), sampleY_.data(), sampleTime_.data(), sampleLensU_.data(),
                          sampleLensV_.data(), strataW_, strataH_, xs_, ys_, samplePixels_, &Bins(motion.keys > 1)};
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
      // Standing still through a lens: each corner's 1/fd - 1/z once.
      const bool still = motion.keys == 1 && motion.dof;
      float focus[4];
      if (still) motion.StillFocus(corner, 4, focus);
      ForReachable(space, motion, reach, bound, 0.0f, [&](std::size_t s) {
          const float sx = sampleX_[s], sy = sampleY_[s];
          int q;
          float w;
          motion.Segment(sampleTime_[s], &q, &w);
          const float lu = sampleLensU_[s], lv = sampleLensV_[s];
          if (!motion.MayReach(reach, q, w, lu, lv, 0.0f, sx, sy)) return;
          // The four vertices at the sample's time, through its lens.
          float X[4], Y[4], Z[4];
          if (still) motion.StillAt(corner, 4, focus, lu, lv, X, Y, Z);
          else motion.At(corner, 4, q, w, lu, lv, X, Y, Z);
          if (sx < std::min(std::min(X[0], X[1]), std::min(X[2], X[3])) ||
              sx > std::max(std::max(X[0], X[1]), std::max(X[2], X[3])) ||
              sy < std::min(std::min(Y[0], Y[1]), std::min(Y[2], Y[3])) ||
              sy > std::max(std::max(Y[0], Y[1]), std::max(Y[2], Y[3])))
            return;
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
          if (!tri[0].valid && !tri[1].valid) return;
          float px[2] = {sx, sx}, py[2] = {sy, sy};
          std::uint64_t first = 0;
          if (!CoverMask(edge, tri, px, py, 1, ev, &first)) return;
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
            if (!grid.mask->Keeps(su, sv)) return;
          }
          ++hits;
          const float sz = float(bary[0] * td.z[0] + bary[1] * td.z[1] + bary[2] * td.z[2]);
          if (!(sz >= nearClip && sz <= farClip)) return;
          if (!(sz <= opaqueZ_[s])) return;
          if (!constant) planes.At(gv, bary, val.data());
          any = true;
          Store(s, sz, val.data(), opaque, grid.matte);
      });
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
  const SampleSpace space{sampleX_.data(), sampleY_.data(), sampleTime_.data(), sampleLensU_.data(),
                          sampleLensV_.data(), strataW_, strataH_, xs_, ys_, samplePixels_, &Bins(motion.keys > 1)};
  for (std::size_t k = 0; k < n; ++k) {
    const float radius = grid.radius[k];
    if (!(radius > 0.0f) || !std::isfinite(radius)) continue;
    const int vertex = int(k);
    float bound[6];
    if (!motion.Bound(&vertex, 1, radius, bound)) continue;
    if (!(bound[5] >= opt.nearClip && bound[4] <= opt.farClip)) continue;
    if (!(bound[1] >= rx0 && bound[0] < rx1 && bound[3] >= ry0 && bound[2] < ry1)) continue;
    ++disks;
    planes.Vertex(k, val.data());
    bool opaque = true;
    for (int ch = 0; ch < 3; ++ch)
      if (!(val[std::size_t(3 + ch)] >= thr[ch])) opaque = false;
    const double rr = double(radius) * double(radius);
    bool any = false;
    motion.SetReach(&vertex, 1, reach);
    ForReachable(space, motion, reach, bound, radius, [&](std::size_t s) {
      int q;
      float w;
      motion.Segment(sampleTime_[s], &q, &w);
      const float lu = sampleLensU_[s], lv = sampleLensV_[s];
      if (!motion.MayReach(reach, q, w, lu, lv, radius, sampleX_[s], sampleY_[s])) return;
      float cx, cy, cz;
      motion.At(&vertex, 1, q, w, lu, lv, &cx, &cy, &cz);
      ++tested;
      const double dx = double(sampleX_[s]) - double(cx), dy = double(sampleY_[s]) - double(cy);
      if (!(dx * dx + dy * dy < rr)) return;
      ++hits;
      if (!(cz >= opt.nearClip && cz <= opt.farClip)) return;
      if (!(cz <= opaqueZ_[s])) return;
      any = true;
      Store(s, cz, val.data(), opaque, grid.matte);
    });
    if (any && !opaque) anyTransparent_ = true;
  }
  stats_.micropolygons += disks;
  stats_.samplesTested += tested;
  stats_.samplesHit += hits;
}

}  // namespace hider
