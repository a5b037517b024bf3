#include "hider/bucket.h"

#include "hider/coverage.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>

namespace hider {
namespace {

using namespace coverage;

// True when no sample a micropolygon covers can get a depth nearer than
// *zReject (set here): its four depths are finite and each valid triangle
// is well shaped (twice its area at least 1e-4 of the squared bound
// extent), so the barycentrics of a covered sample are >= 0 and sum to 1
// within about 1e-11, and the interpolated depth lies within 1e-7 of the
// largest |z| above the nearest vertex depth.
inline bool DepthRejectable(const Triangle* tri, float w, float h, const float* zq, double* zReject) {
  double zmin = kInfinity, zabs = 0.0;
  for (int k = 0; k < 4; ++k) {
    if (!std::isfinite(zq[k])) return false;
    zmin = std::min(zmin, double(zq[k]));
    zabs = std::max(zabs, std::abs(double(zq[k])));
  }
  const double extent = double(w) + double(h);
  for (int t = 0; t < 2; ++t)
    if (tri[t].valid && !(std::abs(tri[t].area) >= 1e-4 * extent * extent)) return false;
  *zReject = zmin - 1e-7 * zabs;
  return true;
}

// The order of two points at the same depth: negative when (a, aMatte)
// comes first. Matte first (its values are zeros), then the n values by
// their bit patterns; any fixed total order would do, this one has no NaN
// or signed-zero exceptions.
inline int TieOrder(const float* a, bool aMatte, const float* b, bool bMatte, int n) {
  if (aMatte != bMatte) return aMatte ? -1 : 1;
  if (aMatte) return 0;
  for (int k = 0; k < n; ++k) {
    std::uint32_t ua, ub;
    std::memcpy(&ua, a + k, sizeof ua);
    std::memcpy(&ub, b + k, sizeof ub);
    if (ua != ub) return ua < ub ? -1 : 1;
  }
  return 0;
}

// For each pixel offset k = kk - margin (kk < span), the strata i of the
// neighbour pixel that can hold a sample inside the filter's support along
// one axis: stratum i spans [i / strata, (i + 1) / strata) of its pixel,
// widened by 1e-3 for rounding; range[2 kk] > range[2 kk + 1] when none.
void FilterReach(int span, int margin, int strata, float half, std::vector<int>& range) {
  range.assign(std::size_t(span) * 2, 0);
  for (int k = 0; k < span; ++k) {
    // Neighbour pixel q = p + k - margin: its stratum i lies at offsets
    // [k - margin - 0.5 + i / strata, k - margin - 0.5 + (i + 1) / strata) from p's centre.
    int lo = strata, hi = -1;
    for (int i = 0; i < strata; ++i) {
      const double a = double(k - margin) - 0.5 + double(i) / strata, b = a + 1.0 / strata;
      if (b >= -double(half) - 1e-3 && a < double(half) + 1e-3) {
        lo = std::min(lo, i);
        hi = std::max(hi, i);
      }
    }
    range[std::size_t(2 * k)] = lo;
    range[std::size_t(2 * k + 1)] = hi;
  }
}

// Along one axis, the strata at each end of a bucket's sample region that
// no pixel of the bucket can weigh (reach: FilterReach's ranges, `margin`
// sample pixels either side, `strata` per pixel): *lead at the start and
// *trail at the end. Neither reaches into the bucket's own pixels, and
// neither depends on how many pixels the bucket has.
void MarginTrim(const std::vector<int>& reach, int margin, int strata, int* lead, int* trail) {
  *lead = *trail = margin * strata;
  for (int kk = 0; kk <= 2 * margin; ++kk) {
    const int lo = reach[std::size_t(2 * kk)], hi = reach[std::size_t(2 * kk + 1)];
    if (lo > hi) continue;
    // Offset kk - margin: from the first pixel it reads sample pixel kk,
    // from the last the (2 margin - kk)-th pixel before the region's end.
    *lead = std::min(*lead, kk * strata + lo);
    *trail = std::min(*trail, (2 * margin - kk) * strata + strata - 1 - hi);
  }
}

}  // namespace

bool Bucket::OpaqueTieWins(std::size_t s, const float* val, bool matte) const {
  return TieOrder(val, matte, &opaqueData_[s * std::size_t(stride_)], opaqueMatte_[s] != 0, stride_) < 0;
}

Bucket::Bucket(const Frame& frame) : frame_(frame) {
  xs_ = frame.Sampler().XSamples();
  ys_ = frame.Sampler().YSamples();
  stride_ = 6 + frame.AovComponents();
  const PixelFilter& filter = frame.Filter();
  FilterReach(2 * filter.MarginX() + 1, filter.MarginX(), xs_, filter.HalfX(), filterReachX_);
  FilterReach(2 * filter.MarginY() + 1, filter.MarginY(), ys_, filter.HalfY(), filterReachY_);
  MarginTrim(filterReachX_, filter.MarginX(), xs_, &trimX0_, &trimX1_);
  MarginTrim(filterReachY_, filter.MarginY(), ys_, &trimY0_, &trimY1_);
}

void Bucket::Reset(int bx, int by) {
  bx_ = bx;
  by_ = by;
  pixels_ = frame_.BucketPixels(bx, by);
  samplePixels_ = frame_.BucketSamplePixels(bx, by);
  strataW_ = std::max(0, samplePixels_.Width()) * xs_;
  strataH_ = std::max(0, samplePixels_.Height()) * ys_;
  sampleCount_ = std::size_t(strataW_) * std::size_t(strataH_);
  // (The sample region is the pixels and the filter margin, BucketSamplePixels.)
  liveC0_ = trimX0_;
  liveC1_ = strataW_ - 1 - trimX1_;
  liveR0_ = trimY0_;
  liveR1_ = strataH_ - 1 - trimY1_;
  // The samples wait for the first micropolygon or occlusion query: a
  // bucket nothing reaches never generates them.
  materialized_ = false;
  blurMaterialized_ = false;
  lensBins_.built = motionBins_.built = false;
  nodes_.clear();
  listData_.clear();
  seq_ = 0;
  anyTransparent_ = false;
  stats_ = {};
}

void Bucket::Materialize() {
  if (materialized_) return;
  materialized_ = true;
  const std::size_t n = sampleCount_;
  // Every sample's position is written below; only the padding is set
  // here (a reused bucket's arrays are not cleared first: a page or a cache
  // line written twice per bucket is a cost the size of the bucket).
  sampleX_.resize(n + kSamplePad);
  sampleY_.resize(n + kSamplePad);
  std::fill(sampleX_.begin() + std::ptrdiff_t(n), sampleX_.end(), 0.0f);
  std::fill(sampleY_.begin() + std::ptrdiff_t(n), sampleY_.end(), 0.0f);
  for (int py = samplePixels_.y0; py < samplePixels_.y1; ++py) {
    for (int px = samplePixels_.x0; px < samplePixels_.x1; ++px) {
      // No motion blur or depth of field here: positions only.
      const int row0 = (py - samplePixels_.y0) * ys_, col0 = (px - samplePixels_.x0) * xs_;
      const std::size_t s0 = std::size_t(row0) * std::size_t(strataW_) + std::size_t(col0);
      frame_.Sampler().GeneratePositionsPlanar(px, py, &sampleX_[s0], &sampleY_[s0], std::size_t(strataW_));
    }
  }
  opaqueZ_.assign(n + kSamplePad, kInfinity);
  pixelFarZ_.assign(std::size_t(std::max(0, samplePixels_.Width())) * std::size_t(std::max(0, samplePixels_.Height())),
                    kInfinity);
  // Read only where opaqueZ_ is finite, i.e. after a write.
  opaqueData_.resize(n * std::size_t(stride_));
  opaqueMatte_.assign(n, 0);
  listHead_.assign(n, -1);
}

void Bucket::SampleRegion(float* x0, float* y0, float* x1, float* y1) const {
  *x0 = float(samplePixels_.x0);
  *y0 = float(samplePixels_.y0);
  *x1 = float(samplePixels_.x1);
  *y1 = float(samplePixels_.y1);
}

bool Bucket::Samplable(const ShadedGrid& grid) const {
  if (!grid.x || !grid.y || !grid.z || strataW_ == 0 || strataH_ == 0) return false;
  for (int c = 0; c < 3; ++c)
    if (!grid.ci[c] || !grid.oi[c]) return false;
  return true;
}

int Bucket::MapAovs(const ShadedGrid& grid) {
  const std::vector<AovChannel>& aovs = frame_.Options().aovs;
  aovMap_.assign(aovs.size(), -1);
  for (std::size_t a = 0; a < aovs.size(); ++a)
    for (std::size_t g = 0; g < grid.aovs.size(); ++g)
      if (grid.aovs[g].name == aovs[a].name && grid.aovs[g].data) {
        aovMap_[a] = int(g);
        break;
      }
  return int(aovs.size());
}

void Bucket::Insert(const ShadedGrid& grid) {
  if (!Samplable(grid)) return;
  Materialize();
  if (grid.Moving() || frame_.Options().DepthOfField()) {
    if (grid.radius) InsertBlurredPoints(grid);
    else InsertBlurred(grid);
    return;
  }
  if (grid.radius) {
    InsertPoints(grid);
    return;
  }
  // The trim test is chosen once per grid; the unmasked loop has none.
  if (grid.mask && grid.maskU && grid.maskV) InsertGrid<true>(grid);
  else InsertGrid<false>(grid);
}

template <bool kMasked>
void Bucket::InsertGrid(const ShadedGrid& grid) {
  if (grid.nu <= 0 || grid.nv <= 0 || !Samplable(grid)) return;
  const FrameOptions& opt = frame_.Options();
  const std::size_t vertexCount = grid.VertexCount();
  const int aovCount = MapAovs(grid);
  const float* x = grid.x;
  const float* y = grid.y;
  const float* z = grid.z;
  const float rx0 = float(samplePixels_.x0), ry0 = float(samplePixels_.y0);
  const float rx1 = float(samplePixels_.x1), ry1 = float(samplePixels_.y1);
  const double fxs = double(xs_), fys = double(ys_);
  // With power-of-two PixelSamples every sample lies exactly inside its
  // stratum and the stratum range below is exact in double; otherwise a
  // sample may sit a rounding error across its stratum edge, so the range
  // is widened by one stratum on each side.
  const double padX = (xs_ & (xs_ - 1)) == 0 ? 0.0 : 1.0;
  const double padY = (ys_ & (ys_ - 1)) == 0 ? 0.0 : 1.0;
  const float* sampleX = sampleX_.data();
  const float* sampleY = sampleY_.data();
  float* opaqueZ = opaqueZ_.data();
  std::uint64_t tested = 0, hits = 0, micropolygons = 0;
  const float nearClip = opt.nearClip, farClip = opt.farClip;
  const float* thr = opt.opacityThreshold;
  const bool constant = grid.interpolation == ShadingInterpolation::Constant;
  const int rowStride = grid.nu + 1;
  float values[64];
  std::vector<float> bigValues;
  float* val = values;
  if (stride_ > 64) {
    bigValues.resize(std::size_t(stride_));
    val = bigValues.data();
  }

  // Writes the shaded values (Ci Oi aovs) into val, each plane's value
  // given by at(plane).
  auto write = [&](auto at) {
    for (int c = 0; c < 3; ++c) {
      val[c] = at(grid.ci[c]);
      val[3 + c] = at(grid.oi[c]);
    }
    int out = 6;
    for (int a = 0; a < aovCount; ++a) {
      const int comps = opt.aovs[std::size_t(a)].Components();
      const int g = aovMap_[std::size_t(a)];
      if (g < 0) {
        for (int c = 0; c < comps; ++c) val[out++] = 0.0f;
        continue;
      }
      const GridAov& ga = grid.aovs[std::size_t(g)];
      for (int c = 0; c < comps; ++c)
        val[out++] = at(ga.data + std::size_t(std::min(c, ga.components - 1)) * vertexCount);
    }
  };
  // Smooth grids: the values at barycentrics `b` of vertices `v`, into
  // out[0, stride_): write's planes in write's order (planes_, null where
  // the grid lacks the AOV: 0), the same arithmetic, without its per-AOV
  // bookkeeping per sample.
  planes_.clear();
  for (int c = 0; c < 3; ++c) planes_.push_back(grid.ci[c]);
  for (int c = 0; c < 3; ++c) planes_.push_back(grid.oi[c]);
  for (int a = 0; a < aovCount; ++a) {
    const int comps = opt.aovs[std::size_t(a)].Components();
    const int g = aovMap_[std::size_t(a)];
    for (int c = 0; c < comps; ++c)
      planes_.push_back(g < 0 ? nullptr
                              : grid.aovs[std::size_t(g)].data +
                                    std::size_t(std::min(c, grid.aovs[std::size_t(g)].components - 1)) * vertexCount);
  }
  const float* const* planes = planes_.data();
  auto shade = [&](float* out, const int* v, const double* b) {
    const float b0 = float(b[0]), b1 = float(b[1]), b2 = float(b[2]);
    const int v0 = v[0], v1 = v[1], v2 = v[2];
#pragma GCC unroll 6
    for (int q = 0; q < 6; ++q) {
      const float* p = planes[q];
      out[q] = b0 * p[v0] + b1 * p[v1] + b2 * p[v2];
    }
    for (int q = 6; q < stride_; ++q) {
      const float* p = planes[q];
      out[q] = p ? b0 * p[v0] + b1 * p[v1] + b2 * p[v2] : 0.0f;
    }
  };
  // Constant grids: the values at the centre of the micropolygon with
  // corners `v`, the mean of the four (one value for the micropolygon,
  // unbiased, where a corner's would be shifted by half a micropolygon).
  auto shadeCentre = [&](const int* v) {
    write([&](const float* p) { return 0.25f * ((p[v[0]] + p[v[1]]) + (p[v[2]] + p[v[3]])); });
  };

  // Rows of micropolygons whose vertices' bound misses the sample region
  // are skipped whole: each micropolygon's bound lies inside it. Vertex
  // rows holding a non-finite coordinate get no bound (their micropolygons
  // take the per-micropolygon tests, which handle them).
  const int vertexRows = grid.nv + 1;
  rowBound_.resize(std::size_t(vertexRows) * 4);
  for (int j = 0; j < vertexRows; ++j) {
    const float* rx = x + std::size_t(j) * std::size_t(rowStride);
    const float* ry = y + std::size_t(j) * std::size_t(rowStride);
    float bx0 = rx[0], bx1 = rx[0], by0 = ry[0], by1 = ry[0];
    for (int i = 1; i < rowStride; ++i) {
      bx0 = std::min(bx0, rx[i]);
      bx1 = std::max(bx1, rx[i]);
      by0 = std::min(by0, ry[i]);
      by1 = std::max(by1, ry[i]);
    }
    float* rb = &rowBound_[std::size_t(j) * 4];
    // Sums of +-inf or NaN are not finite: one test for the four values
    // and every coordinate of the row.
    float sum = 0.0f;
    for (int i = 0; i < rowStride; ++i) sum += 0.0f * rx[i] + 0.0f * ry[i];
    if (!(sum == 0.0f)) {
      bx0 = by0 = -kInfinity;
      bx1 = by1 = kInfinity;
    }
    rb[0] = bx0;
    rb[1] = bx1;
    rb[2] = by0;
    rb[3] = by1;
  }

  Triangle tri[2];
  // A chunk of the strata range: sample indices and positions of the
  // samples inside the bound, and the edge values there.
  std::uint32_t chunkSample[kChunk];  // (a chunk ends when fewer than four places are left)
  float chunkX[kChunk], chunkY[kChunk];
  double chunkEdge[5][kChunk];
  TriangleDepth triDepth[2];
  std::uint64_t rejected = 0;
  // The five edges of a micropolygon: 0 = v00->v10, 1 = v10->v11,
  // 2 = v11->v01, 3 = v01->v00, 4 = the diagonal v00->v11.
  Edge edge[5] = {};  // set up per micropolygon before use (zeroed: no maybe-uninitialized)
  for (int j = 0; j < grid.nv; ++j) {
    {
      const float* ra = &rowBound_[std::size_t(j) * 4];
      const float* rb = ra + 4;
      const float bx0 = std::min(ra[0], rb[0]), bx1 = std::max(ra[1], rb[1]);
      const float by0 = std::min(ra[2], rb[2]), by1 = std::max(ra[3], rb[3]);
      if (!(bx1 >= rx0 && bx0 < rx1 && by1 >= ry0 && by0 < ry1)) continue;
    }
    for (int i = 0; i < grid.nu; ++i) {
      const int k00 = j * rowStride + i, k10 = k00 + 1, k01 = k00 + rowStride, k11 = k01 + 1;
      const float qx[4] = {x[k00], x[k10], x[k11], x[k01]};
      const float qy[4] = {y[k00], y[k10], y[k11], y[k01]};
      float xmin = qx[0], xmax = qx[0], ymin = qy[0], ymax = qy[0];
      for (int k = 1; k < 4; ++k) {
        xmin = std::min(xmin, qx[k]);
        xmax = std::max(xmax, qx[k]);
        ymin = std::min(ymin, qy[k]);
        ymax = std::max(ymax, qy[k]);
      }
      // The negated comparisons also reject NaN coordinates.
      if (!(xmax >= rx0 && xmin < rx1 && ymax >= ry0 && ymin < ry1)) continue;
      if (!(std::isfinite(xmin) && std::isfinite(xmax) && std::isfinite(ymin) && std::isfinite(ymax)))
        continue;
      const float zmin = std::min(std::min(z[k00], z[k10]), std::min(z[k11], z[k01]));
      const float zmax = std::max(std::max(z[k00], z[k10]), std::max(z[k11], z[k01]));
      if (!(zmax >= nearClip && zmin <= farClip)) continue;
      ++micropolygons;
      // Strata whose sample may lie in the bound. The bound's lower corner
      // may lie left of / above the region (the offset is then <= 0 and
      // clamps to 0); its upper corner does not, so the offsets are >= 0
      // and truncation is floor.
      // Only the strata the filter can weigh here (the rest of the margin
      // is the neighbour's).
      const int c0 = std::max(liveC0_, ClampedIndex((double(xmin) - rx0) * fxs - padX, strataW_ - 1));
      const int c1 = std::min(liveC1_, ClampedIndex((double(xmax) - rx0) * fxs + padX, strataW_ - 1));
      const int r0 = std::max(liveR0_, ClampedIndex((double(ymin) - ry0) * fys - padY, strataH_ - 1));
      const int r1 = std::min(liveR1_, ClampedIndex((double(ymax) - ry0) * fys + padY, strataH_ - 1));
      if (c0 > c1 || r0 > r1) continue;
      // The strata range is taken in chunks of up to kChunk samples, row by
      // row. Per chunk: the samples inside the bound are gathered without
      // branches (with the farthest opaque depth among them), then the five
      // edges are evaluated over them two at a time and the two triangles'
      // tests give a mask of covered samples, which the scalar tail below
      // visits in row-major order.
      bool setUp = false, opaque = true, rejectable = false;
      double zReject = 0.0;
      int r = r0, c = c0;
      while (r <= r1) {
        // Four samples of a row at a time (the arrays hold kSamplePad
        // floats past the last sample); lanes past the range's end are off.
        int m = 0;
        Float4 far4 = {-kInfinity, -kInfinity, -kInfinity, -kInfinity};
        while (r <= r1 && m <= kChunk - 4) {
          const std::size_t s = std::size_t(r) * std::size_t(strataW_) + std::size_t(c);
          Float4 px, py, pz;
          std::memcpy(&px, sampleX + s, sizeof px);
          std::memcpy(&py, sampleY + s, sizeof py);
          std::memcpy(&pz, opaqueZ + s, sizeof pz);
          const Int4 lane = {0, 1, 2, 3};
          const Int4 in = (lane <= (c1 - c)) & ~((px < xmin) | (px > xmax) | (py < ymin) | (py > ymax));
          far4 = in ? (pz > far4 ? pz : far4) : far4;
          for (int l = 0; l < 4; ++l) {
            chunkSample[m] = std::uint32_t(s) + std::uint32_t(l);
            chunkX[m] = px[l];
            chunkY[m] = py[l];
            m += int(in[l] & 1);
          }
          c += 4;
          if (c > c1) {
            c = c0;
            ++r;
          }
        }
        const float farZ = std::max(std::max(far4[0], far4[1]), std::max(far4[2], far4[3]));
        if (m == 0) continue;
        if (!setUp) {
          // Edge and triangle setup and the opacity class wait for the first
          // sample inside the bound (small micropolygons often hold none).
          setUp = true;
          SetupEdge(x, y, k00, k10, edge[0]);
          SetupEdge(x, y, k10, k11, edge[1]);
          SetupEdge(x, y, k11, k01, edge[2]);
          SetupEdge(x, y, k01, k00, edge[3]);
          SetupEdge(x, y, k00, k11, edge[4]);
          // (v00, v10, v11): v10->v11, v11->v00 (the diagonal reversed), v00->v10.
          SetupTriangle(x, y, k00, k10, k11, edge[1].swapped, !edge[4].swapped, edge[0], edge[0].swapped, tri[0]);
          // (v00, v11, v01): v11->v01, v01->v00, v00->v11.
          SetupTriangle(x, y, k00, k11, k01, edge[2].swapped, edge[3].swapped, edge[4], edge[4].swapped, tri[1]);
          if (!tri[0].valid && !tri[1].valid) break;  // covers nothing
          // Triangle 0 reads edges 1, 4, 0 (opposite its vertices), triangle 1 edges 2, 3, 4.
          SetupTriangleDepth(tri[0], z, 1, 4, 0, triDepth[0]);
          SetupTriangleDepth(tri[1], z, 2, 3, 4, triDepth[1]);
          const float zq[4] = {z[k00], z[k10], z[k11], z[k01]};
          rejectable = depthReject_ && DepthRejectable(tri, xmax - xmin, ymax - ymin, zq, &zReject);
          const int corners[4] = {k00, k10, k11, k01};
          if (constant) {
            // One value for the whole micropolygon: computed here, once.
            shadeCentre(corners);
            for (int ch = 0; ch < 3; ++ch)
              if (!(val[3 + ch] >= thr[ch])) opaque = false;
          } else {
            for (int k = 0; k < 4 && opaque; ++k)
              for (int ch = 0; ch < 3; ++ch)
                if (!(grid.oi[ch][corners[k]] >= thr[ch])) opaque = false;
          }
          if (!opaque) anyTransparent_ = true;
        }
        // Early depth reject: every depth this micropolygon gives a sample
        // is at or behind zReject, and no sample here holds a farther opaque
        // point, so none of them can change (equal depth: the first wins).
        if (rejectable && zReject > double(farZ)) {
          ++rejected;
          continue;
        }
        tested += std::uint64_t(m);
        std::uint64_t firstMask = 0;
        std::uint64_t hitsLeft = CoverMask(edge, tri, chunkX, chunkY, m, chunkEdge, &firstMask);
        while (hitsLeft != 0) {
          const int k = __builtin_ctzll(hitsLeft);
          hitsLeft &= hitsLeft - 1;
          const std::size_t s = chunkSample[k];
          // The first triangle when it holds the sample, else the second;
          // their edge values as Inside reads them.
          const int t = int((firstMask >> k) & 1) ^ 1;
          const Triangle* hit = &tri[t];
          const TriangleDepth& td = triDepth[t];
          const double e[3] = {chunkEdge[td.edge[0]][k], chunkEdge[td.edge[1]][k], chunkEdge[td.edge[2]][k]};
          double bary[3];
          for (int q = 0; q < 3; ++q) bary[q] = e[q] * td.scale[q];
          if constexpr (kMasked) {
            // Trimmed surface: (u, v) at the sample, like depth; a removed
            // point is not covered.
            const int* vt = hit->vert;
            const float su = float(bary[0] * double(grid.maskU[vt[0]]) + bary[1] * double(grid.maskU[vt[1]]) +
                                   bary[2] * double(grid.maskU[vt[2]]));
            const float sv = float(bary[0] * double(grid.maskV[vt[0]]) + bary[1] * double(grid.maskV[vt[1]]) +
                                   bary[2] * double(grid.maskV[vt[2]]));
            if (!grid.mask->Keeps(su, sv)) continue;
          }
          ++hits;
          const float sz = float(bary[0] * td.z[0] + bary[1] * td.z[1] + bary[2] * td.z[2]);
          if (!(sz >= nearClip && sz <= farClip)) continue;
          if (!(sz <= opaqueZ[s])) continue;
          // Whether val holds this point's values: a constant grid's, or
          // (smooth shading) shaded there to decide a tie, then copied
          // rather than shaded a second time.
          bool valReady = constant;
          if (sz == opaqueZ[s]) {
            // A tie: only an opaque point can take the sample, and only
            // one that comes first in TieOrder.
            if (!opaque) continue;
            if (!constant) {
              shade(val, hit->vert, bary);
              valReady = true;
            }
            if (!OpaqueTieWins(s, val, grid.matte)) continue;
          }
          if (opaque) {
            opaqueZ[s] = sz;
            opaqueMatte_[s] = grid.matte ? 1 : 0;
            float* dst = &opaqueData_[s * std::size_t(stride_)];
            if (grid.matte) {
              for (int q = 0; q < stride_; ++q) dst[q] = 0.0f;
            } else {
              if (valReady) {
                // Ci Oi without AOVs: a copy of a known size.
                if (stride_ == 6) std::memcpy(dst, val, 6 * sizeof(float));
                else std::memcpy(dst, val, std::size_t(stride_) * sizeof(float));
              } else {
                shade(dst, hit->vert, bary);
              }
            }
          } else {
            if (!constant) shade(val, hit->vert, bary);
            ListNode node;
            node.z = sz;
            node.next = listHead_[s];
            node.seq = seq_++;
            node.matte = grid.matte;
            node.data = std::uint32_t(listData_.size());
            listData_.insert(listData_.end(), val, val + stride_);
            listHead_[s] = std::int32_t(nodes_.size());
            nodes_.push_back(node);
          }
        }
      }
    }
  }
  stats_.micropolygons += micropolygons;
  stats_.samplesTested += tested;
  stats_.samplesHit += hits;
  stats_.depthRejects += rejected;
}

void Bucket::InsertPoints(const ShadedGrid& grid) {
  if (grid.nu < 0 || grid.nv < 0 || !grid.radius || !Samplable(grid)) return;
  const FrameOptions& opt = frame_.Options();
  const std::size_t vertexCount = grid.VertexCount();
  const int aovCount = MapAovs(grid);
  const float rx0 = float(samplePixels_.x0), ry0 = float(samplePixels_.y0);
  const float rx1 = float(samplePixels_.x1), ry1 = float(samplePixels_.y1);
  const float* thr = opt.opacityThreshold;
  std::vector<float> val(static_cast<std::size_t>(stride_));
  std::uint64_t tested = 0, hits = 0, disks = 0;
  for (std::size_t k = 0; k < vertexCount; ++k) {
    const float px = grid.x[k], py = grid.y[k], pz = grid.z[k], r = grid.radius[k];
    // The negated comparisons reject NaN as well.
    if (!(r > 0.0f) || !std::isfinite(r) || !std::isfinite(px) || !std::isfinite(py)) continue;
    if (!(pz >= opt.nearClip && pz <= opt.farClip)) continue;
    const float xmin = px - r, xmax = px + r, ymin = py - r, ymax = py + r;
    if (!(xmax >= rx0 && xmin < rx1 && ymax >= ry0 && ymin < ry1)) continue;
    ++disks;
    int c0, c1, r0, r1;
    StrataRange(xmin, xmax, ymin, ymax, &c0, &c1, &r0, &r1);
    bool opaque = true;
    for (int ch = 0; ch < 3; ++ch) {
      val[std::size_t(ch)] = grid.ci[ch][k];
      val[std::size_t(3 + ch)] = grid.oi[ch][k];
      if (!(grid.oi[ch][k] >= thr[ch])) opaque = false;
    }
    int out = 6;
    for (int a = 0; a < aovCount; ++a) {
      const int comps = opt.aovs[std::size_t(a)].Components();
      const int g = aovMap_[std::size_t(a)];
      for (int c = 0; c < comps; ++c) {
        if (g < 0) {
          val[std::size_t(out++)] = 0.0f;
          continue;
        }
        const GridAov& ga = grid.aovs[std::size_t(g)];
        val[std::size_t(out++)] = ga.data[std::size_t(std::min(c, ga.components - 1)) * vertexCount + k];
      }
    }
    if (!opaque) anyTransparent_ = true;
    const double rr = double(r) * double(r);
    for (int row = r0; row <= r1; ++row) {
      std::size_t s = std::size_t(row) * std::size_t(strataW_) + std::size_t(c0);
      for (int col = c0; col <= c1; ++col, ++s) {
        ++tested;
        const double dx = double(sampleX_[s]) - double(px), dy = double(sampleY_[s]) - double(py);
        if (!(dx * dx + dy * dy < rr)) continue;
        ++hits;
        if (!(pz <= opaqueZ_[s])) continue;
        if (pz == opaqueZ_[s] && !(opaque && OpaqueTieWins(s, val.data(), grid.matte))) continue;
        if (opaque) {
          opaqueZ_[s] = pz;
          opaqueMatte_[s] = grid.matte ? 1 : 0;
          float* dst = &opaqueData_[s * std::size_t(stride_)];
          if (grid.matte) std::fill(dst, dst + stride_, 0.0f);
          else std::copy(val.begin(), val.end(), dst);
        } else {
          ListNode node;
          node.z = pz;
          node.next = listHead_[s];
          node.seq = seq_++;
          node.matte = grid.matte;
          node.data = std::uint32_t(listData_.size());
          listData_.insert(listData_.end(), val.begin(), val.end());
          listHead_[s] = std::int32_t(nodes_.size());
          nodes_.push_back(node);
        }
      }
    }
  }
  stats_.micropolygons += disks;
  stats_.samplesTested += tested;
  stats_.samplesHit += hits;
}

void Bucket::StrataRange(float xmin, float xmax, float ymin, float ymax, int* c0, int* c1, int* r0,
                         int* r1) const {
  StrataRangeOf(float(samplePixels_.x0), float(samplePixels_.y0), xs_, ys_, strataW_, strataH_, xmin, xmax, ymin,
                ymax, c0, c1, r0, r1);
  *c0 = std::max(*c0, liveC0_);
  *c1 = std::min(*c1, liveC1_);
  *r0 = std::max(*r0, liveR0_);
  *r1 = std::min(*r1, liveR1_);
}

bool Bucket::Occluded(float x0, float y0, float x1, float y1, float zmin) {
  if (strataW_ == 0 || strataH_ == 0) return true;
  if (!(x1 >= x0) || !(y1 >= y0) || std::isnan(zmin)) return false;
  const float rx0 = float(samplePixels_.x0), ry0 = float(samplePixels_.y0);
  if (x1 < rx0 || y1 < ry0 || x0 >= float(samplePixels_.x1) || y0 >= float(samplePixels_.y1)) return true;
  Materialize();
  // Strata whose sample may lie in the rectangle, one stratum wider on each
  // side (a sample may sit a rounding error across its stratum edge).
  // Only the strata this bucket hides (the rest of the margin stays empty).
  const int c0 = std::max(liveC0_, ClampedIndex(std::floor((double(x0) - rx0) * xs_) - 1.0, strataW_ - 1));
  const int c1 = std::min(liveC1_, ClampedIndex(std::floor((double(x1) - rx0) * xs_) + 1.0, strataW_ - 1));
  const int r0 = std::max(liveR0_, ClampedIndex(std::floor((double(y0) - ry0) * ys_) - 1.0, strataH_ - 1));
  const int r1 = std::min(liveR1_, ClampedIndex(std::floor((double(y1) - ry0) * ys_) + 1.0, strataH_ - 1));
  if (c0 > c1 || r0 > r1) return true;
  // Four samples at a time (the arrays hold kSamplePad floats past the
  // last sample; lanes past the row's range are off): a sample inside the
  // rectangle whose opaque depth is not strictly nearer than zmin answers.
  const Int4 lane = {0, 1, 2, 3};
  auto open = [&](int r, int ca, int cb) {  // strata row r, columns [ca, cb]
    const std::size_t s0 = std::size_t(r) * std::size_t(strataW_) + std::size_t(ca);
    for (int c = 0; c <= cb - ca; c += 4) {
      Float4 sx, sy, oz;
      std::memcpy(&sx, &sampleX_[s0 + std::size_t(c)], sizeof sx);
      std::memcpy(&sy, &sampleY_[s0 + std::size_t(c)], sizeof sy);
      std::memcpy(&oz, &opaqueZ_[s0 + std::size_t(c)], sizeof oz);
      const Int4 in = (lane <= (cb - ca - c)) & ~((sx < x0) | (sx > x1) | (sy < y0) | (sy > y1)) & ~(oz < zmin);
      if ((in[0] | in[1] | in[2] | in[3]) != 0) return true;
    }
    return false;
  };
  if (!occlusionBounds_) {
    for (int r = r0; r <= r1; ++r)
      if (open(r, c0, c1)) return false;
    return true;
  }
  // Per sample pixel: one whose square lies inside the rectangle has all
  // its samples inside, and is answered by its bound when that is nearer
  // than zmin, else by its farthest opaque depth (found once, kept as its
  // bound). The others' samples are tested one by one, as above.
  const int pc0 = c0 / xs_, pc1 = c1 / xs_, pr0 = r0 / ys_, pr1 = r1 / ys_;
  const int sampleW = samplePixels_.Width();
  for (int pr = pr0; pr <= pr1; ++pr) {
    // The pixel row's strata rows within the range.
    const int ra = std::max(r0, pr * ys_), rb = std::min(r1, pr * ys_ + ys_ - 1);
    const float py = float(samplePixels_.y0 + pr);
    const bool rowInside = py >= y0 && py + 1.0f <= y1;
    for (int pc = pc0; pc <= pc1; ++pc) {
      const int ca = std::max(c0, pc * xs_), cb = std::min(c1, pc * xs_ + xs_ - 1);
      const float px = float(samplePixels_.x0 + pc);
      if (rowInside && px >= x0 && px + 1.0f <= x1) {
        // Inside: the range holds the pixel's live strata (it is the
        // rectangle's, one stratum wider, clamped to the live ones).
        float& bound = pixelFarZ_[std::size_t(pr) * std::size_t(sampleW) + std::size_t(pc)];
        if (bound < zmin) continue;
        Float4 far4 = {-kInfinity, -kInfinity, -kInfinity, -kInfinity};
        for (int r = ra; r <= rb; ++r) {
          const std::size_t s0 = std::size_t(r) * std::size_t(strataW_) + std::size_t(ca);
          for (int c = 0; c <= cb - ca; c += 4) {
            Float4 oz;
            std::memcpy(&oz, &opaqueZ_[s0 + std::size_t(c)], sizeof oz);
            const Int4 in = lane <= (cb - ca - c);
            far4 = in ? (oz > far4 ? oz : far4) : far4;
          }
        }
        bound = std::max(std::max(far4[0], far4[1]), std::max(far4[2], far4[3]));
        if (!(bound < zmin)) return false;
        continue;
      }
      for (int r = ra; r <= rb; ++r)
        if (open(r, ca, cb)) return false;
    }
  }
  return true;
}

void Bucket::ResolveSamples() {
  const std::size_t n = sampleCount_;
  const int aovComps = frame_.AovComponents();
  const int os = 4 + aovComps;
  // Each sample's values and depth are written below, once.
  sampleOut_.resize(n * std::size_t(os));
  sampleDepth_.resize(n);
  const float* thr = frame_.Options().opacityThreshold;
  struct Entry {
    float z;
    std::uint32_t seq;
    std::int32_t node;
  };
  std::vector<Entry> entries;
  for (std::size_t s = 0; s < n; ++s) {
    float* out = &sampleOut_[s * std::size_t(os)];
    const float oz = opaqueZ_[s];
    if (!anyTransparent_ || listHead_[s] < 0) {
      // Fast path: only the nearest opaque point (or nothing).
      sampleDepth_[s] = oz;
      if (oz == kInfinity) {
        std::fill(out, out + os, 0.0f);
        continue;
      }
      const float* d = &opaqueData_[s * std::size_t(stride_)];
      out[0] = d[0];
      out[1] = d[1];
      out[2] = d[2];
      out[3] = (d[3] + d[4] + d[5]) / 3.0f;
      for (int c = 0; c < aovComps; ++c) out[4 + c] = d[6 + c] * out[3];
      continue;
    }
    entries.clear();
    for (std::int32_t k = listHead_[s]; k >= 0; k = nodes_[std::size_t(k)].next) {
      const ListNode& node = nodes_[std::size_t(k)];
      if (node.z < oz) entries.push_back({node.z, node.seq, k});
    }
    std::sort(entries.begin(), entries.end(), [this](const Entry& a, const Entry& b) {
      if (a.z != b.z) return a.z < b.z;
      const ListNode& na = nodes_[std::size_t(a.node)];
      const ListNode& nb = nodes_[std::size_t(b.node)];
      const int order = TieOrder(&listData_[na.data], na.matte, &listData_[nb.data], nb.matte, stride_);
      return order != 0 ? order < 0 : a.seq < b.seq;
    });
    float trans[3] = {1, 1, 1}, color[3] = {0, 0, 0}, alpha[3] = {0, 0, 0};
    float* aov = out + 4;
    std::fill(aov, aov + aovComps, 0.0f);
    auto composite = [&](const float* d, bool matte) {
      float weight = 0;
      for (int c = 0; c < 3; ++c) {
        const float o = d[3 + c];
        if (!matte) {
          color[c] += trans[c] * d[c];
          alpha[c] += trans[c] * o;
          weight += trans[c] * o;
        }
        trans[c] *= 1.0f - o;
      }
      if (!matte)
        for (int c = 0; c < aovComps; ++c) aov[c] += weight * (1.0f / 3.0f) * d[6 + c];
      return 1.0f - trans[0] >= thr[0] && 1.0f - trans[1] >= thr[1] && 1.0f - trans[2] >= thr[2];
    };
    bool done = false;
    sampleDepth_[s] = entries.empty() ? oz : std::min(oz, entries.front().z);
    for (const Entry& e : entries) {
      const ListNode& node = nodes_[std::size_t(e.node)];
      if (composite(&listData_[node.data], node.matte)) {
        done = true;
        break;
      }
    }
    if (!done && oz != kInfinity) composite(&opaqueData_[s * std::size_t(stride_)], opaqueMatte_[s] != 0);
    out[0] = color[0];
    out[1] = color[1];
    out[2] = color[2];
    out[3] = (alpha[0] + alpha[1] + alpha[2]) / 3.0f;
  }
}

void Bucket::Resolve(PixelBlock& block) {
  const int channels = frame_.ChannelCount();
  block.rect = pixels_;
  block.channels = channels;
  block.data.assign(std::size_t(std::max(0, pixels_.Width())) * std::size_t(std::max(0, pixels_.Height())) *
                        std::size_t(channels),
                    0.0f);
  if (pixels_.Empty()) return;
  const PixelFilter& filter = frame_.Filter();
  // A bucket no point reached, with a filter that has no negative weight:
  // every sum below is +0 and every pixel comes out +0 with depth +infinity.
  if (filter.NonNegative() &&
      (!materialized_ || (nodes_.empty() && std::all_of(opaqueZ_.begin(), opaqueZ_.end(),
                                                        [](float z) { return z == kInfinity; })))) {
    for (int py = pixels_.y0; py < pixels_.y1; ++py)
      for (int px = pixels_.x0; px < pixels_.x1; ++px) block.At(px, py, kChanZ) = kInfinity;
    return;
  }
  Materialize();
  ResolveSamples();
  const float hx = filter.HalfX(), hy = filter.HalfY();
  const int mx = filter.MarginX(), my = filter.MarginY();
  const int aovComps = frame_.AovComponents();
  const int os = 4 + aovComps;
  std::vector<float> acc(static_cast<std::size_t>(aovComps));
  const float* sampleX = sampleX_.data();
  const float* sampleY = sampleY_.data();
  const float* sampleOut = sampleOut_.data();
  // Separable filters: each sample's weight along x for the 2*mx+1 pixel
  // columns it can reach (and along y for the rows), computed once, stored
  // by reach so that a pixel reads its samples' weights contiguously.
  const bool separable = filter.Separable();
  const int spanX = 2 * mx + 1, spanY = 2 * my + 1;
  // Footprint: for each pixel offset (kx, ky), the strata columns i (rows
  // j) of the neighbour pixel that can hold a sample inside the filter's
  // support along x (y): stratum i spans [i / xs, (i + 1) / xs) of its
  // pixel, widened by 1e-3 for rounding. Outside that range every sample
  // fails the support test (its weight is 0 and adds nothing), so a pixel
  // visits only its footprint's samples.
  reachX_ = filterReachX_;  // (tightened below, for this bucket's samples)
  reachY_ = filterReachY_;
  const int sampleW = samplePixels_.Width(), sampleH = samplePixels_.Height();
  // The footprint from this bucket's samples: a strata column (row) at
  // either end of an offset's range is dropped when, in every pixel that
  // reads it with that offset, its samples all fail the support test. That
  // test compares the float difference position - centre, which never
  // decreases with the position, so the column's least and greatest sample
  // decide it; a dropped sample has weight 0, and leaving it out leaves
  // every sum the same bits (see add below).
  strataBound_.resize(2 * std::size_t(strataW_) + 2 * std::size_t(strataH_));
  float* colLo = strataBound_.data();
  float* colHi = colLo + strataW_;
  float* rowLo = colHi + strataW_;
  float* rowHi = rowLo + strataH_;
  std::fill(colLo, colLo + strataW_, kInfinity);
  std::fill(colHi, colHi + strataW_, -kInfinity);
  // Four lanes at a time, then the row's tail (no position is NaN, so the
  // order of the minima and maxima does not matter).
  for (int r = 0; r < strataH_; ++r) {
    const float* xr = sampleX + std::size_t(r) * std::size_t(strataW_);
    const float* yr = sampleY + std::size_t(r) * std::size_t(strataW_);
    Float4 lo4 = {kInfinity, kInfinity, kInfinity, kInfinity}, hi4 = -lo4;
    int c = 0;
    for (; c + 4 <= strataW_; c += 4) {
      Float4 x4, y4, cl, ch;
      std::memcpy(&x4, xr + c, sizeof x4);
      std::memcpy(&y4, yr + c, sizeof y4);
      std::memcpy(&cl, colLo + c, sizeof cl);
      std::memcpy(&ch, colHi + c, sizeof ch);
      cl = x4 < cl ? x4 : cl;
      ch = x4 > ch ? x4 : ch;
      std::memcpy(colLo + c, &cl, sizeof cl);
      std::memcpy(colHi + c, &ch, sizeof ch);
      lo4 = y4 < lo4 ? y4 : lo4;
      hi4 = y4 > hi4 ? y4 : hi4;
    }
    float lo = std::min(std::min(lo4[0], lo4[1]), std::min(lo4[2], lo4[3]));
    float hi = std::max(std::max(hi4[0], hi4[1]), std::max(hi4[2], hi4[3]));
    for (; c < strataW_; ++c) {
      colLo[c] = std::min(colLo[c], xr[c]);
      colHi[c] = std::max(colHi[c], xr[c]);
      lo = std::min(lo, yr[c]);
      hi = std::max(hi, yr[c]);
    }
    rowLo[r] = lo;
    rowHi[r] = hi;
  }
  // Offset k along one axis: output pixels [out0, out1) read sample pixel
  // q = p + k - sample0 (of count), whose stratum i is lo/hi[q * strata + i].
  auto tighten = [](int span, int margin, int strata, float half, int out0, int out1, int sample0, int count,
                    const float* lo, const float* hi, std::vector<int>& range) {
    for (int kk = 0; kk < span; ++kk) {
      const int k = kk - margin;
      const int q0 = std::max(0, out0 + k - sample0), q1 = std::min(count, out1 + k - sample0);
      auto dead = [&](int i) {
        for (int q = q0; q < q1; ++q) {
          const float centre = float(sample0 + q - k) + 0.5f;
          const std::size_t s = std::size_t(q) * std::size_t(strata) + std::size_t(i);
          if (!(hi[s] - centre < -half || lo[s] - centre >= half)) return false;
        }
        return true;
      };
      int& i0 = range[std::size_t(2 * kk)];
      int& i1 = range[std::size_t(2 * kk + 1)];
      while (i0 <= i1 && dead(i0)) ++i0;
      while (i1 >= i0 && dead(i1)) --i1;
    }
  };
  tighten(spanX, mx, xs_, hx, pixels_.x0, pixels_.x1, samplePixels_.x0, sampleW, colLo, colHi, reachX_);
  tighten(spanY, my, ys_, hy, pixels_.y0, pixels_.y1, samplePixels_.y0, sampleH, rowLo, rowHi, reachY_);
  // The weights are kept for 2 * my + 1 rows of sample pixels at a time,
  // those the output row being filtered reads (a ring: sample pixel row q
  // in slot q % window), each row's made just before the first output row
  // that reads it: the same weights as for the whole bucket at once, in a
  // table that stays in cache. Four weights at a time (WeightX4 /
  // WeightY4: the same arithmetic per lane); a run's last group may write
  // up to three weights past the run, into places a later run (or row)
  // writes again or the padding after each slot's rows. Reads stay inside
  // the sample arrays' padding.
  const int window = 2 * my + 1;
  const std::size_t slotStride = std::size_t(ys_) * std::size_t(strataW_) + kSamplePad;
  const std::size_t ringStride = std::size_t(window) * slotStride;
  // The ring's place of strata row r (its sample pixel row's slot).
  auto ringRow = [&](int r) {
    return std::size_t((r / ys_) % window) * slotStride + std::size_t(r % ys_) * std::size_t(strataW_);
  };
  int rLo = 0, rHi = -1;  // the strata rows some output pixel's footprint reaches
  if (separable) {
    // Strata rows read: offset k's pixel rows py + k, strata rows j0..j1.
    int rowFirst = strataH_, rowLast = -1;
    for (int ky = 0; ky < spanY; ++ky) {
      const int k = ky - my, j0 = reachY_[std::size_t(2 * ky)], j1 = reachY_[std::size_t(2 * ky + 1)];
      if (j0 > j1) continue;
      rowFirst = std::min(rowFirst, (pixels_.y0 + k - samplePixels_.y0) * ys_ + j0);
      rowLast = std::max(rowLast, (pixels_.y1 - 1 + k - samplePixels_.y0) * ys_ + j1);
    }
    rLo = std::max(0, rowFirst);
    rHi = std::min(strataH_ - 1, rowLast);
    weightX_.resize(ringStride * std::size_t(spanX) + kSamplePad);
    weightY_.resize(ringStride * std::size_t(spanY) + kSamplePad);
    // Per x offset, the sample pixels qx = px + k of output pixels px it
    // is read for, [q0, q1) (weightRunX_), and its weights run by run
    // (i0..i1 of each pixel, four at a time) or, when that takes more groups
    // of four (few strata per pixel), the strata of pixels q0..q1-1 in one
    // run with each lane's own centre (weightCentre_, per offset): the same
    // weights where they are read.
    weightRunX_.assign(3 * std::size_t(spanX), 0);
    weightCentre_.resize(std::size_t(spanX) * (std::size_t(strataW_) + kSamplePad));
    for (int kx = 0; kx < spanX; ++kx) {
      const int k = kx - mx, i0 = reachX_[std::size_t(2 * kx)], i1 = reachX_[std::size_t(2 * kx + 1)];
      const int q0 = std::max(0, pixels_.x0 + k - samplePixels_.x0);
      const int q1 = std::min(sampleW, pixels_.x1 + k - samplePixels_.x0);
      int* run = &weightRunX_[3 * std::size_t(kx)];
      if (i0 > i1 || q0 >= q1) continue;
      run[0] = q0;
      run[1] = q1;
      const int runGroups = (q1 - q0) * ((i1 - i0 + 4) / 4);
      const int denseGroups = ((q1 - q0) * xs_ + 3) / 4;
      if (denseGroups >= runGroups) continue;
      run[2] = 1;
      float* centres = &weightCentre_[std::size_t(kx) * (std::size_t(strataW_) + kSamplePad)];
      const int c0 = q0 * xs_, c1 = q1 * xs_;
      for (int c = c0; c < c1; ++c) centres[c - c0] = float(samplePixels_.x0 + c / xs_ - k) + 0.5f;
      for (int c = c1; c < c1 + int(kSamplePad); ++c) centres[c - c0] = 0.0f;
    }
  }
  // The weights of sample pixel row q (0-based), into its slot.
  auto makeWeights = [&](int q) {
    const int ra = std::max(rLo, q * ys_), rb = std::min(rHi, q * ys_ + ys_ - 1);
    for (int kx = 0; kx < spanX; ++kx) {
      const int k = kx - mx, i0 = reachX_[std::size_t(2 * kx)], i1 = reachX_[std::size_t(2 * kx + 1)];
      const int* run = &weightRunX_[3 * std::size_t(kx)];
      const int q0 = run[0], q1 = run[1];
      if (q0 >= q1) continue;  // (also when the offset reaches no stratum)
      float* w = &weightX_[std::size_t(kx) * ringStride];
      if (run[2]) {
        const float* centres = &weightCentre_[std::size_t(kx) * (std::size_t(strataW_) + kSamplePad)];
        const int c0 = q0 * xs_, c1 = q1 * xs_;
        for (int r = ra; r <= rb; ++r) {
          const std::size_t s0 = std::size_t(r) * std::size_t(strataW_) + std::size_t(c0);
          float* d = w + ringRow(r) + std::size_t(c0);
          for (int c = 0; c < c1 - c0; c += 4) filter.WeightX4(sampleX + s0 + std::size_t(c), centres + c, d + c);
        }
        continue;
      }
      for (int r = ra; r <= rb; ++r) {
        const std::size_t ring = ringRow(r);
        for (int qq = q0; qq < q1; ++qq) {
          // Pixel qx - k has its centre at qx - k + 0.5.
          const int qx = samplePixels_.x0 + qq;
          const float centre = float(qx - k) + 0.5f;
          const float c4[4] = {centre, centre, centre, centre};
          const std::size_t s0 = std::size_t(r) * std::size_t(strataW_) + std::size_t(qq * xs_);
          float* d = w + ring + std::size_t(qq * xs_);
          for (int i = i0; i <= i1; i += 4) filter.WeightX4(sampleX + s0 + std::size_t(i), c4, d + i);
        }
      }
    }
    for (int ky = 0; ky < spanY; ++ky) {
      const int k = ky - my, j0 = reachY_[std::size_t(2 * ky)], j1 = reachY_[std::size_t(2 * ky + 1)];
      // Read only by output row qy - k, when it is one of the bucket's.
      const int qy = samplePixels_.y0 + q, py = qy - k;
      if (py < pixels_.y0 || py >= pixels_.y1) continue;
      float* w = &weightY_[std::size_t(ky) * ringStride];
      const float centre = float(py) + 0.5f;
      const float c4[4] = {centre, centre, centre, centre};
      for (int j = j0; j <= j1; ++j) {
        const int r = q * ys_ + j;
        const std::size_t s0 = std::size_t(r) * std::size_t(strataW_);
        float* d = w + ringRow(r);
        for (int c = 0; c < strataW_; c += 4) filter.WeightY4(sampleY + s0 + std::size_t(c), c4, d + c);
      }
    }
  };
  // With no negative weight, a pixel whose neighbour pixels' samples all
  // hold nothing sums +0 everywhere: it stays +0 with depth +infinity.
  // occupied_: per sample pixel, whether any of its samples holds a point.
  const bool skipEmpty = filter.NonNegative();
  if (skipEmpty) {
    occupied_.assign(std::size_t(sampleW) * std::size_t(sampleH), 0);
    for (int q = 0; q < sampleH; ++q)
      for (int p = 0; p < sampleW; ++p) {
        bool any = false;
        for (int j = 0; j < ys_; ++j) {
          const float* d = &sampleDepth_[std::size_t(q * ys_ + j) * std::size_t(strataW_) + std::size_t(p * xs_)];
          for (int i = 0; i < xs_; ++i) any |= d[i] != kInfinity;
        }
        occupied_[std::size_t(q) * std::size_t(sampleW) + std::size_t(p)] = any ? 1 : 0;
      }
  }
  auto footprintEmpty = [&](int px, int py) {
    for (int qy = py - my; qy <= py + my; ++qy)
      for (int qx = px - mx; qx <= px + mx; ++qx)
        if (occupied_[std::size_t(qy - samplePixels_.y0) * std::size_t(sampleW) + std::size_t(qx - samplePixels_.x0)])
          return false;
    return true;
  };
  acc.resize(std::size_t(4 * aovComps));
  // Filters kP pixels at once, (px, py), (px + 1, py), ... (kP = 1, 2, 4): each pixel's
  // sums are its own, in the order of the one-pixel loop (the pixels are
  // interleaved only so that their independent sums overlap in time);
  // kAov: the frame has AOVs.
  auto filterPixels = [&](auto pixelCount, auto hasAov, int px, int py) {
    constexpr int kP = decltype(pixelCount)::value;
    constexpr bool kAov = decltype(hasAov)::value;
    float wsum[kP];
    Float4 acc4[kP];
    float cx[kP];
    for (int p = 0; p < kP; ++p) {
      wsum[p] = 0.0f;
      acc4[p] = Float4{0, 0, 0, 0};
      cx[p] = float(px + p) + 0.5f;
    }
    if (kAov) std::fill(acc.begin(), acc.end(), 0.0f);
    const float cy = float(py) + 0.5f;
    // r g b a of a sample as one vector: the four sums are the scalar ones,
    // lane by lane. A zero weight adds nothing (the sample's values are
    // masked to 0 rather than branched around: adding +-0 leaves every sum
    // as it was, since none of them is ever -0).
    auto add = [&](int p, float w, std::size_t s) {
      const float* v = &sampleOut[s * std::size_t(os)];
      Float4 v4;
      std::memcpy(&v4, v, sizeof v4);
      const Float4 w4 = Float4{0, 0, 0, 0} + w;
      const Int4 keep = w4 != Float4{0, 0, 0, 0};
      Int4 bits;
      std::memcpy(&bits, &v4, sizeof bits);
      bits &= keep;
      std::memcpy(&v4, &bits, sizeof v4);
      wsum[p] += w;
      acc4[p] += w4 * v4;
      if (kAov && w != 0.0f) {
        float* a = &acc[std::size_t(p * aovComps)];
        for (int c = 0; c < aovComps; ++c) a[c] += w * v[4 + c];
      }
    };
    const std::size_t pixelStep = std::size_t(xs_);
    for (int qy = py - my; qy <= py + my; ++qy) {
      const int row0 = (qy - samplePixels_.y0) * ys_;
      const std::size_t ky = std::size_t(qy - py + my);
      // The ring's place of this sample pixel row's first strata row.
      const std::size_t ring0 = std::size_t((qy - samplePixels_.y0) % window) * slotStride;
      for (int qx = px - mx; qx <= px + mx; ++qx) {
        const int col0 = (qx - samplePixels_.x0) * xs_;
        const std::size_t kx = std::size_t(qx - px + mx);
        const int i0 = reachX_[2 * kx], i1 = reachX_[2 * kx + 1];
        const int j0 = reachY_[2 * ky], j1 = reachY_[2 * ky + 1];
        for (int j = j0; j <= j1; ++j) {
          const std::size_t s0 = std::size_t(row0 + j) * std::size_t(strataW_) + std::size_t(col0);
          if (separable) {
            const std::size_t w0 = ring0 + std::size_t(j) * std::size_t(strataW_) + std::size_t(col0);
            const float* wx = &weightX_[kx * ringStride + w0];
            const float* wy = &weightY_[ky * ringStride + w0];
            for (int i = i0; i <= i1; ++i)
              for (int p = 0; p < kP; ++p) {
                const std::size_t o = std::size_t(i) + std::size_t(p) * pixelStep;
                add(p, wx[o] * wy[o], s0 + o);
              }
          } else {
            for (int i = i0; i <= i1; ++i)
              for (int p = 0; p < kP; ++p) {
                const std::size_t s = s0 + std::size_t(i) + std::size_t(p) * pixelStep;
                const float dx = sampleX[s] - cx[p], dy = sampleY[s] - cy;
                if (dx < -hx || dx >= hx || dy < -hy || dy >= hy) continue;
                add(p, filter.Weight(dx, dy), s);
              }
          }
        }
      }
    }
    for (int p = 0; p < kP; ++p) {
      float* dst = &block.At(px + p, py, 0);
      if (wsum[p] != 0.0f) {
        // A division (not a reciprocal) so that a constant image stays exact.
        dst[kChanR] = acc4[p][0] / wsum[p];
        dst[kChanG] = acc4[p][1] / wsum[p];
        dst[kChanB] = acc4[p][2] / wsum[p];
        dst[kChanA] = acc4[p][3] / wsum[p];
        if (kAov)
          for (int c = 0; c < aovComps; ++c) dst[kFirstAov + c] = acc[std::size_t(p * aovComps + c)] / wsum[p];
      }
    }
  };
  auto filterPixelsAov = [&](auto pixelCount, int px, int py) {
    if (aovComps > 0) filterPixels(pixelCount, std::true_type{}, px, py);
    else filterPixels(pixelCount, std::false_type{}, px, py);
  };
  int madeUpTo = -1;  // the last sample pixel row whose weights are in the ring
  for (int py = pixels_.y0; py < pixels_.y1; ++py) {
    if (separable) {
      // The rows this output row reads, those not made yet.
      const int qLast = py + my - samplePixels_.y0;
      for (int q = std::max(madeUpTo + 1, py - my - samplePixels_.y0); q <= qLast; ++q) makeWeights(q);
      madeUpTo = qLast;
    }
    for (int px = pixels_.x0; px < pixels_.x1;) {
      const bool empty = skipEmpty && footprintEmpty(px, py);
      auto full = [&](int q) { return q < pixels_.x1 && !(skipEmpty && footprintEmpty(q, py)); };
      if (!empty && full(px + 1) && full(px + 2) && full(px + 3)) {
        filterPixelsAov(std::integral_constant<int, 4>{}, px, py);
        px += 4;
      } else if (!empty && full(px + 1)) {
        filterPixelsAov(std::integral_constant<int, 2>{}, px, py);
        px += 2;
      } else {
        if (!empty) filterPixelsAov(std::integral_constant<int, 1>{}, px, py);
        ++px;
      }
    }
    for (int px = pixels_.x0; px < pixels_.x1; ++px) {
      // Depth: nearest visible point among the pixel's own samples. The
      // depths are never NaN (each passed the clipping tests, or is
      // +infinity), so their minimum is one value whatever the order,
      // except that +0 and -0 tie: four lanes at a time, and the scan in
      // order when the minimum is a zero.
      float zmin = kInfinity;
      const int row0 = (py - samplePixels_.y0) * ys_, col0 = (px - samplePixels_.x0) * xs_;
      const float* depth0 = &sampleDepth_[std::size_t(row0) * std::size_t(strataW_) + std::size_t(col0)];
      if (xs_ % 4 == 0) {
        Float4 m4 = {kInfinity, kInfinity, kInfinity, kInfinity};
        for (int j = 0; j < ys_; ++j)
          for (int i = 0; i < xs_; i += 4) {
            Float4 d;
            std::memcpy(&d, depth0 + std::size_t(j) * std::size_t(strataW_) + std::size_t(i), sizeof d);
            m4 = d < m4 ? d : m4;
          }
        zmin = std::min(std::min(m4[0], m4[1]), std::min(m4[2], m4[3]));
      }
      if (xs_ % 4 != 0 || zmin == 0.0f) {
        zmin = kInfinity;
        for (int j = 0; j < ys_; ++j)
          for (int i = 0; i < xs_; ++i) zmin = std::min(zmin, depth0[std::size_t(j) * std::size_t(strataW_) + std::size_t(i)]);
      }
      block.At(px, py, kChanZ) = zmin;
    }
  }
}

}  // namespace hider
