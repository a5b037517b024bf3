#pragma once
// The exact coverage test the bucket's insertion paths share (internal to
// the hider): canonical edges, triangle setup, depth interpolation and the
// chunked edge test. See bucket.h, "Micropolygon coverage".

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace hider {
namespace coverage {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

// One edge of a micropolygon, canonical: from the lexicographically smaller
// endpoint a to the larger one b. Evaluated at a point it gives the value
// every triangle sharing the edge uses (bit-identical, whichever grid).
struct Edge {
  double ax, ay;  // canonical start point
  double dx, dy;  // canonical end minus start
  bool swapped;   // the edge was given as b -> a
};

// v clamped to [0, hi] before the conversion (huge raster values would
// overflow an int).
inline int ClampedIndex(double v, int hi) {
  if (!(v > 0.0)) return 0;
  if (v >= double(hi)) return hi;
  return int(v);
}

// The strata columns [*c0, *c1] and rows [*r0, *r1] of a sample region
// whose top-left corner is (rx0, ry0), xs x ys strata per pixel, strataW x
// strataH in all, whose samples may lie in [xmin, xmax] x [ymin, ymax].
// With power-of-two PixelSamples every sample lies exactly inside its
// stratum; otherwise one stratum more on each side.
inline void StrataRangeOf(float rx0, float ry0, int xs, int ys, int strataW, int strataH, float xmin, float xmax,
                          float ymin, float ymax, int* c0, int* c1, int* r0, int* r1) {
  const double padX = (xs & (xs - 1)) == 0 ? 0.0 : 1.0;
  const double padY = (ys & (ys - 1)) == 0 ? 0.0 : 1.0;
  *c0 = ClampedIndex((double(xmin) - rx0) * double(xs) - padX, strataW - 1);
  *c1 = ClampedIndex((double(xmax) - rx0) * double(xs) + padX, strataW - 1);
  *r0 = ClampedIndex((double(ymin) - ry0) * double(ys) - padY, strataH - 1);
  *r1 = ClampedIndex((double(ymax) - ry0) * double(ys) + padY, strataH - 1);
}

inline bool CanonicalLess(float px, float py, float qx, float qy) {
  return px < qx || (px == qx && py < qy);
}

// Sets up the edge from grid vertex p to grid vertex q.
inline void SetupEdge(const float* x, const float* y, int p, int q, Edge& e) {
  int a = p, b = q;
  e.swapped = !CanonicalLess(x[p], y[p], x[q], y[q]);
  if (e.swapped) {
    a = q;
    b = p;
  }
  e.ax = double(x[a]);
  e.ay = double(y[a]);
  e.dx = double(x[b]) - double(x[a]);
  e.dy = double(y[b]) - double(y[a]);
}

// The edge function at (sx, sy).
inline double EdgeValue(const Edge& e, double sx, double sy) {
  return e.dx * (sy - e.ay) - e.dy * (sx - e.ax);
}

// One triangle of a micropolygon, set up for exact edge tests against
// edge values computed once per sample for the whole micropolygon.
struct Triangle {
  // Edge k is opposite vertex k: e0 = v1->v2, e1 = v2->v0, e2 = v0->v1.
  double sigma[3] = {1, 1, 1};     // +1 / -1: sign that makes the inside positive
  double travSign[3] = {1, 1, 1};  // canonical -> traversal direction
  double area = 0;                 // twice the signed area
  double invArea = 0;
  int vert[3] = {0, 0, 0};         // grid vertex indices
  bool valid = false;
};

// Sets up triangle (v0, v1, v2) whose traversal edges v1->v2, v2->v0 and
// v0->v1 run against their canonical direction when r0, r1, r2 are set;
// e2 is the canonical edge v0-v1.
inline void SetupTriangle(const float* x, const float* y, int v0, int v1, int v2, bool r0, bool r1,
                          const Edge& e2, bool r2, Triangle& t) {
  t.vert[0] = v0;
  t.vert[1] = v1;
  t.vert[2] = v2;
  t.travSign[0] = r0 ? -1.0 : 1.0;
  t.travSign[1] = r1 ? -1.0 : 1.0;
  t.travSign[2] = r2 ? -1.0 : 1.0;
  // Twice the signed area: edge v0->v1 (edge 2) evaluated at v2.
  const double area = t.travSign[2] * EdgeValue(e2, double(x[v2]), double(y[v2]));
  t.valid = area != 0.0 && std::isfinite(area);
  if (!t.valid) return;
  const double orient = area > 0 ? 1.0 : -1.0;
  for (int k = 0; k < 3; ++k) t.sigma[k] = orient * t.travSign[k];
  t.area = area;
  t.invArea = 1.0 / area;
}

// Per triangle of a micropolygon, what its depth at a sample needs:
// barycentric k = e_k * scale[k] with scale[k] = travSign[k] * invArea (the
// sign flip is exact, so this is travSign * e_k * invArea, the same bits), the vertex depths in double, and which of the micropolygon's
// five edge values are its e_0, e_1, e_2.
struct TriangleDepth {
  double scale[3];
  double z[3];
  int edge[3];
};

inline void SetupTriangleDepth(const Triangle& t, const float* z, int e0, int e1, int e2, TriangleDepth& d) {
  for (int k = 0; k < 3; ++k) {
    d.scale[k] = t.travSign[k] * t.invArea;
    d.z[k] = double(z[t.vert[k]]);
  }
  d.edge[0] = e0;
  d.edge[1] = e1;
  d.edge[2] = e2;
}

// Samples per chunk of a micropolygon's strata range (a bit each in a mask).
constexpr int kChunk = 32;

typedef double Double2 __attribute__((vector_size(16)));
typedef float Float4 __attribute__((vector_size(16)));
typedef std::int32_t Int4 __attribute__((vector_size(16)));

// Floats the sample arrays hold past their last sample (four-wide loads).
constexpr std::size_t kSamplePad = 4;
typedef std::int64_t Long2 __attribute__((vector_size(16)));

// The sign bit of each lane of a two-lane mask, in bits 0 and 1.
inline unsigned LaneBits(Long2 mask) {
#if defined(__SSE2__)
  return unsigned(_mm_movemask_pd(reinterpret_cast<__m128d>(mask)));
#else
  return unsigned(mask[0] & 1) | (unsigned(mask[1] & 1) << 1);
#endif
}

// The coverage test of samples (sx[k], sy[k]), k < m <= kChunk, against a
// micropolygon's triangles: bit k of the result is set when tri[0] or
// tri[1] holds sample k, bit k of *first when tri[0] does. ev[i][k] receives
// edge i's value at sample k (EdgeValue, lane by lane the same arithmetic).
// sx, sy have room for one sample past m (an odd m is padded).
//
// Edge k of a triangle passes when the sample is on its inside, or exactly
// on it and the edge's inside is its canonical positive side: with s =
// sigma * e, not (s < 0 or (s == 0 and sigma < 0)). The edge values are
// never NaN (the micropolygon's vertices are finite floats, checked before
// this, and so are the samples: every difference and product of such
// numbers is finite in double), so this is: e >= 0 when sigma > 0, e < 0
// when sigma < 0; that is, (e < 0) xor (sigma > 0), one comparison per edge
// value shared by the triangles that use it (the diagonal's).
__attribute__((always_inline)) inline std::uint64_t CoverMask(const Edge* edge, const Triangle* tri, float* sx,
                                                              float* sy, int m, double (*ev)[kChunk],
                                                              std::uint64_t* first) {
  if (m & 1) {
    sx[m] = sx[m - 1];
    sy[m] = sy[m - 1];
  }
  auto laneMask = [](bool b) { return b ? Long2{-1, -1} : Long2{0, 0}; };
  // Triangle 0 reads edges 1, 4, 0 (opposite its vertices 0, 1, 2), triangle 1 edges 2, 3, 4.
  const Long2 valid0 = laneMask(tri[0].valid), valid1 = laneMask(tri[1].valid);
  const Long2 p00 = laneMask(tri[0].sigma[0] > 0), p01 = laneMask(tri[0].sigma[1] > 0),
              p02 = laneMask(tri[0].sigma[2] > 0);
  const Long2 p10 = laneMask(tri[1].sigma[0] > 0), p11 = laneMask(tri[1].sigma[1] > 0),
              p12 = laneMask(tri[1].sigma[2] > 0);
  const Double2 zero = {0.0, 0.0};
  std::uint64_t any = 0, in0 = 0;
  for (int k = 0; k < m; k += 2) {
    // The positions converted to double here, two at a time (exact).
    typedef float Float2 __attribute__((vector_size(8)));
    Float2 fx, fy;
    std::memcpy(&fx, sx + k, sizeof fx);
    std::memcpy(&fy, sy + k, sizeof fy);
    const Double2 px = __builtin_convertvector(fx, Double2), py = __builtin_convertvector(fy, Double2);
    Double2 e[5];
    Long2 neg[5];
    for (int i = 0; i < 5; ++i) {
      e[i] = edge[i].dx * (py - edge[i].ay) - edge[i].dy * (px - edge[i].ax);
      std::memcpy(&ev[i][k], &e[i], sizeof e[i]);
      neg[i] = e[i] < zero;
    }
    const Long2 t0 = valid0 & (neg[1] ^ p00) & (neg[4] ^ p01) & (neg[0] ^ p02);
    const Long2 t1 = valid1 & (neg[2] ^ p10) & (neg[3] ^ p11) & (neg[4] ^ p12);
    any |= std::uint64_t(LaneBits(t0 | t1)) << k;
    in0 |= std::uint64_t(LaneBits(t0)) << k;
  }
  const std::uint64_t valid = m >= 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << m) - 1;
  *first = in0 & valid;
  return any & valid;
}

}  // namespace coverage
}  // namespace hider
