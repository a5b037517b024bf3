#include "reyes/pipeline/dicing.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include <glm/geometric.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include "primitives/parametric.h"

namespace reyes {
namespace {

/// Halvings of one root across the eye plane in all: bounds the work when
/// halving resolves nothing (a displacement bound larger than the distance
/// to the eye keeps every part spanning the plane).
constexpr int kEyeSplitBudget = 1024;
/// Most pieces one Plan holds at once; beyond that its pieces are not
/// halved by size any more and dice larger grids.
constexpr size_t kPlanPieces = 1 << 16;
/// A planned piece of at least this many micropolygons is halved when that
/// saves more than kUnevenGain of them (its rate varies across it: a
/// surface in perspective, a sphere's band near its pole).
constexpr double kMinUnevenSplit = 64.0;
constexpr double kUnevenGain = 0.2;
/// How far (pixels) a micropolygon's chord may stray from the surface seen
/// side on, whatever the shading rate (a sphere's rim): an inscribed chord
/// always lies inside, so a silhouette shrinks by up to this much.
constexpr double kFlatness = 0.01;
/// On a displaced surface an interval needs at least this share of its
/// length seen side on, in micropolygon sides, however foreshortened:
/// displacement along a normal nearly across the view moves its vertices
/// across the screen by their full height (a displaced sphere's rim).
constexpr double kDisplacedGrazing = 0.5;
/// A level of a plan with at least this many pieces is measured in parallel.
constexpr size_t kParallelMeasure = 32;
/// The most micropolygons of a planned piece that blur dices coarser
/// (motion blur, depth of field): PRMan's default grid size.
constexpr double kBlurredGridSize = 256.0;
/// Test grid of a part of a planned root (the root itself uses kTestRate).
constexpr int kPieceTestRate = 4;
/// The most micropolygons a plan's leaves still spanning the eye plane (a
/// surface through the eye point, diced whole and clipped) dice in all.
constexpr double kMaxSpanningMicropolygons = 65536.0;
/// The same for the lattice of a mesh face's side (RootSides), which the
/// mesh's outline and silhouettes follow: at most two micropolygons.
constexpr double kSideLatticeSpacing = 2.0;
/// Largest micropolygon count along one parameter direction of a root.
constexpr double kMaxRootRate = 32768.0;
constexpr double kMinBudget = 4096.0;
/// Re-measurements of under-diced pieces along one line of descent.
constexpr int kRemeasureLimit = 12;
/// A piece is under-diced when a micropolygon of it would be longer on
/// screen than this many micropolygon sides (the square root of the shading
/// rate) plus kUnderDiceSlack pixels, by a kCheckRate test grid.
constexpr double kUnderDiceFactor = 8.0;
constexpr double kUnderDiceSlack = 4.0;
constexpr int kCheckRate = 4;
/// Test grid used to measure a root in raster space.
constexpr int kTestRate = 8;
static_assert(size_t(kTestRate) <= IntervalValues::kMax, "a measure keeps a value per test interval in place");
/// Largest angle (radians) a root's surface may turn across one micropolygon,
/// however small it is on screen: a full circle takes at least 16.
constexpr double kMaxTurnPerMicropolygon = 3.14159265358979323846 / 8.0;

/// How far (radians) the test grid's rows (alongU) or columns turn: the
/// largest over rows of the angles between consecutive non-zero edges, scaled
/// from the rate - 1 turns between edges to the rate edges.
/// `turns` holds, per line, the turn at each of its rate + 1 vertices (0 at
/// its ends) as MeasureRoot's flatness reads them, and `whole` whether every
/// edge of the line has a finite non-zero length: the line's turning is then
/// their sum, else its angles are found again across the edges of no length.
double TestGridTurning(const Grid& grid, bool alongU, const std::vector<double>& turns,
                       const std::vector<uint8_t>& whole) {
  const int rate = alongU ? grid.nu : grid.nv, lines = (alongU ? grid.nv : grid.nu) + 1;
  const size_t n = static_cast<size_t>(grid.VertexCount());
  auto at = [&](int line, int k) {
    const size_t idx = static_cast<size_t>(alongU ? line * (grid.nu + 1) + k : k * (grid.nu + 1) + line);
    return Vec3(grid.P[idx], grid.P[n + idx], grid.P[2 * n + idx]);
  };
  double most = 0.0;
  for (int line = 0; line < lines; ++line) {
    if (whole[size_t(line)]) {
      double turning = 0.0;
      for (int k = 1; k < rate; ++k) turning += turns[size_t(line) * size_t(rate + 1) + size_t(k)];
      most = std::max(most, turning);
      continue;
    }
    double turning = 0.0;
    Vec3 previous(0.0);
    for (int k = 0; k < rate; ++k) {
      Vec3 e = at(line, k + 1) - at(line, k);
      const double len = glm::length(e);
      if (!(len > 0.0) || !std::isfinite(len)) continue;
      e /= len;
      if (previous != Vec3(0.0)) turning += std::acos(std::clamp(glm::dot(previous, e), -1.0, 1.0));
      previous = e;
    }
    most = std::max(most, turning);
  }
  return rate > 1 ? most * rate / (rate - 1) : most;
}

/// Calls f(i) for every i < n: in parallel when there are at least
/// kParallelMeasure (each call independent of the others), else in order.
template <class F>
void ForEachPart(size_t n, F f) {
  if (n < kParallelMeasure) {
    for (size_t i = 0; i < n; ++i) f(i);
    return;
  }
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 16), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t i = r.begin(); i != r.end(); ++i) f(i);
  });
}

/// The smallest power of two >= x (x >= 1).
double PowerOfTwoAtLeast(double x) {
  double p = 1.0;
  while (p < x && p < 1e300) p *= 2.0;
  return p;
}
/// The smallest m * 2^s >= x with m in {1, 3, 5, 7}: halving such a rate s
/// times stays exact, and it overshoots x by at most a third.
double DyadicRateAtLeast(double x) {
  double best = PowerOfTwoAtLeast(x);
  for (double m : {3.0, 5.0, 7.0}) {
    double r = m * PowerOfTwoAtLeast(std::max(1.0, x / m));
    if (r >= x && r < best) best = r;
  }
  return best;
}
/// The largest power of two <= x (x >= 1).
double PowerOfTwoAtMost(double x) {
  double p = 1.0;
  while (p * 2.0 <= x) p *= 2.0;
  return p;
}
/// The largest power of two <= x, for any finite x > 0 (1e-300 otherwise).
double PowerOfTwoBelow(double x) {
  if (!(x > 0.0) || !std::isfinite(x)) return x > 0.0 ? 1e300 : 1e-300;
  return std::ldexp(1.0, std::ilogb(x));
}

/// A leaf of a plan as diced: its surface (null when not parametric) and
/// its densities per unit parameter.
struct LeafDice {
  const primitives::ParametricSurface* surface = nullptr;
  double du = 1.0, dv = 1.0;
  /// The micropolygons it dices at du x dv (0 when not parametric).
  double Micropolygons() const {
    if (!surface) return 0.0;
    const primitives::ParamRange& r = surface->Range();
    return du * (r.u1 - r.u0) * dv * (r.v1 - r.v0);
  }
};

/// The micropolygons a piece asks for at its measure (0 when not parametric).
double Asked(const Piece& piece, const RootDensity& d) {
  const auto* surface = dynamic_cast<const primitives::ParametricSurface*>(piece.prim.get());
  return LeafDice{surface, d.rawU, d.rawV}.Micropolygons();
}

/// Two parts whose sides meet: along u at v = line (or along v at u =
/// line), over [lo, hi] of the other parameter; a's side is the one below.
struct SharedEdge {
  size_t a = 0, b = 0;
  bool alongU = true;
  double lineA = 0.0, lineB = 0.0;  ///< the line on each side: equal but on a closed surface's seam
  double lo = 0.0, hi = 0.0;
};

}  // namespace

/// Which of a root's parameter directions close on themselves: a 360-degree
/// sweep, a periodic mesh, a closed NURBS. Read from the test grid of the
/// root (P only): its first and last column (row) coincide.
struct Dicer::Closure {
  bool u = false, v = false;
  primitives::ParamRange range;
};

namespace {

Dicer::Closure ClosureOf(const primitives::ParametricSurface& surface, const Grid& test) {
  Dicer::Closure c;
  c.range = surface.Range();
  const size_t n = static_cast<size_t>(test.VertexCount());
  if (test.P.size() < 3 * n || n == 0) return c;
  auto at = [&](int i, int j) {
    const size_t k = static_cast<size_t>(test.Index(i, j));
    return Vec3(test.P[k], test.P[n + k], test.P[2 * n + k]);
  };
  double scale = 0.0;
  for (size_t k = 0; k < 3 * n; ++k) scale = std::max(scale, std::fabs(double(test.P[k])));
  const double tolerance = 1e-6 * std::max(scale, 1e-30);
  auto same = [&](bool alongU) {
    const int lines = (alongU ? test.nv : test.nu) + 1;
    for (int l = 0; l < lines; ++l) {
      const Vec3 a = alongU ? at(0, l) : at(l, 0), b = alongU ? at(test.nu, l) : at(l, test.nv);
      if (!(glm::length(a - b) <= tolerance)) return false;
    }
    return true;
  };
  c.u = same(true);
  c.v = same(false);
  return c;
}

/// The power-of-two step (at most `wanted`) that divides [lo, lo + length]
/// into whole steps with lo on a multiple of it; 0 when there is none.
double LatticeStep(double wanted, double lo, double length) {
  double step = std::min(PowerOfTwoBelow(wanted), PowerOfTwoBelow(length));
  while (step > 1e-300 && (std::fmod(length, step) != 0.0 || std::fmod(lo, step) != 0.0)) step *= 0.5;
  return step > 1e-300 ? step : 0.0;
}

}  // namespace

/// The lattices of a mesh face's own sides (0: v = v0, 1: v = v1, 2:
/// u = u0, 3: u = u1), per unit stretch of parameter (a whole quad of a
/// subdivision mesh spans two, each the side of a neighbour's sub-face), each
/// chosen from that stretch alone (its points on screen), so that the face
/// across it chooses the same one: every leaf on the side dices it and snaps
/// to it (SnapToLattice), so the two meet without a crack.
struct Dicer::RootSides {
  struct Stretch {
    double lo, hi, step;
  };
  primitives::ParamRange range;
  std::vector<Stretch> stretches[4];  ///< empty: none (not a mesh face, a closed direction, a point)

  /// Appends the lattices of side s over a leaf's range; false when the
  /// leaf lies on the side but a cut of it is off the lattice.
  bool On(int s, const primitives::ParamRange& r, std::vector<LatticeSnap>* out) const {
    if (stretches[s].empty()) return true;
    const bool alongU = s < 2;
    const double line = s == 0 ? range.v0 : s == 1 ? range.v1 : s == 2 ? range.u0 : range.u1;
    const double own = s == 0 ? r.v0 : s == 1 ? r.v1 : s == 2 ? r.u0 : r.u1;
    if (own != line) return true;
    const double lo = alongU ? r.u0 : r.v0, hi = alongU ? r.u1 : r.v1;
    for (const Stretch& st : stretches[s]) {
      const double a = std::max(lo, st.lo), b = std::min(hi, st.hi);
      if (!(b > a)) continue;
      if (std::fmod(a - st.lo, st.step) != 0.0 || std::fmod(b - st.lo, st.step) != 0.0) return false;
      if (out) out->push_back({alongU, line, a, b, st.step});
    }
    return true;
  }
  /// True when every part [first, end) of a cut has its ends on the lattices
  /// of the sides it lies on.
  bool Allow(const std::vector<Piece>& parts, size_t first) const {
    for (size_t i = first; i < parts.size(); ++i)
      if (const auto* surface = dynamic_cast<const primitives::ParametricSurface*>(parts[i].prim.get()))
        for (int s = 0; s < 4; ++s)
          if (!On(s, surface->Range(), nullptr)) return false;
    return true;
  }
  void AddSnaps(const primitives::ParamRange& r, std::vector<LatticeSnap>& out) const {
    for (int s = 0; s < 4; ++s) On(s, r, &out);
  }
};

namespace {

/// A piece's raster length along u (or v) as a function of the parameter:
/// piecewise linear over its test intervals (RootDensity::lengthU), in
/// micropolygon sides; each interval at least a thousandth of the longest,
/// so that the inverse is defined everywhere.
class Spacing {
 public:
  Spacing(const IntervalValues& lengths, double lo, double hi) : lo_(lo), hi_(hi) {
    double most = 0.0;
    for (double l : lengths) most = std::max(most, l);
    if (!(most > 0.0) || !std::isfinite(most) || !(hi > lo)) return;
    cum_[0] = 0.0;
    for (double l : lengths) {
      step_[n_] = std::max(l, 1e-3 * most);
      cum_[n_ + 1] = cum_[n_] + step_[n_];
      ++n_;
    }
  }
  bool Usable() const { return n_ > 0; }
  double At(double t) const {
    const double x = (t - lo_) / (hi_ - lo_) * double(n_);
    const size_t m = std::min(n_ - 1, static_cast<size_t>(std::max(0.0, std::floor(x))));
    return cum_[m] + step_[m] * (x - double(m));
  }
  double Inverse(double y) const {
    const size_t m =
        std::min(n_ - 1, static_cast<size_t>(std::upper_bound(cum_.begin(), cum_.begin() + n_ + 1, y) - cum_.begin()) - 1);
    const double x = double(m) + (y - cum_[m]) / step_[m];
    return lo_ + (hi_ - lo_) * x / double(n_);
  }

 private:
  double lo_, hi_;
  std::array<double, IntervalValues::kMax> step_{};
  std::array<double, IntervalValues::kMax + 1> cum_{};
  size_t n_ = 0;
};
/// Every pair of parts that share a stretch of edge: per line, the sides
/// ending there and the sides starting there, each sorted, swept together
/// (the parts tile their surface, so this is linear in their number).
std::vector<SharedEdge> SharedEdges(const std::vector<LeafDice>& dice, const Dicer::Closure& closure) {
  struct Side {
    double key;   // the line it is sorted by (a seam's end side is keyed at its start)
    int starts;   // 0: the side ending at the line, 1: the side starting there
    double lo, hi;
    size_t leaf;
    double line;  // the side's own line
  };
  // The edges along u, then those along v: the two sweeps in parallel
  // (each its own), joined in that order.
  std::vector<SharedEdge> found[2];
  auto sweep = [&](const bool alongU) {
    std::vector<SharedEdge>& out = found[alongU ? 0 : 1];
    out.reserve(dice.size());
    std::vector<Side> sides;
    sides.reserve(2 * dice.size());
    // Across a closed direction the sides ending at its end meet those
    // starting at its start.
    const bool closed = alongU ? closure.v : closure.u;
    const double first = alongU ? closure.range.v0 : closure.range.u0, last = alongU ? closure.range.v1 : closure.range.u1;
    for (size_t i = 0; i < dice.size(); ++i) {
      if (!dice[i].surface) continue;
      const primitives::ParamRange& r = dice[i].surface->Range();
      const double lo = alongU ? r.u0 : r.v0, hi = alongU ? r.u1 : r.v1;
      const double end = alongU ? r.v1 : r.u1, start = alongU ? r.v0 : r.u0;
      sides.push_back({closed && end == last ? first : end, 0, lo, hi, i, end});
      sides.push_back({start, 1, lo, hi, i, start});
    }
    // Per line, the sides ending there then those starting there, each by
    // lo: the two runs are swept together.
    std::sort(sides.begin(), sides.end(), [](const Side& x, const Side& y) {
      if (x.key != y.key) return x.key < y.key;
      if (x.starts != y.starts) return x.starts < y.starts;
      return x.lo < y.lo || (x.lo == y.lo && x.leaf < y.leaf);
    });
    for (size_t at = 0; at < sides.size();) {
      size_t mid = at;
      while (mid < sides.size() && sides[mid].key == sides[at].key && sides[mid].starts == 0) ++mid;
      size_t end = mid;
      while (end < sides.size() && sides[end].key == sides[at].key) ++end;
      size_t i = at, j = mid;
      while (i < mid && j < end) {
        const Side &x = sides[i], &y = sides[j];
        const double lo = std::max(x.lo, y.lo), hi = std::min(x.hi, y.hi);
        if (hi > lo && x.leaf != y.leaf) out.push_back({x.leaf, y.leaf, alongU, x.line, y.line, lo, hi});
        if (x.hi < y.hi) ++i;
        else ++j;
      }
      at = end;
    }
  };
  if (dice.size() >= kParallelMeasure) tbb::parallel_invoke([&] { sweep(true); }, [&] { sweep(false); });
  else {
    sweep(true);
    sweep(false);
  }
  std::vector<SharedEdge> out = std::move(found[0]);
  out.insert(out.end(), found[1].begin(), found[1].end());
  return out;
}

}  // namespace

namespace {

/// One leaf's side of a shared edge: its lattice, its plan, and which
/// boundary line (the first or last row when alongU, else column).
struct SeamSide {
  primitives::ParametricSurface::Lattice* lattice;
  LeafPlan* plan;
  bool alongU, last;

  /// The columns (rows): the line's parameters outside what seams moved.
  const std::vector<double>& Along() const { return alongU ? lattice->u : lattice->v; }
  /// The line's own parameters, from the columns (rows) the first time.
  std::vector<double>& Line() {
    if (!lattice->edges) lattice->edges = std::make_unique<primitives::ParametricSurface::Lattice::Edges>();
    std::vector<double>& edge = alongU ? lattice->edges->u[last] : lattice->edges->v[last];
    if (edge.empty()) edge = Along();
    return edge;
  }
  /// The grid index of the line's vertex k.
  int Index(size_t k) const {
    const int nu = static_cast<int>(lattice->u.size()) - 1, nv = static_cast<int>(lattice->v.size()) - 1;
    return alongU ? (last ? nv : 0) * (nu + 1) + static_cast<int>(k) : static_cast<int>(k) * (nu + 1) + (last ? nu : 0);
  }
};

/// The vertices of a side's line at lo and hi, the ends of a shared
/// stretch; false when it has none there.
bool SeamSpan(const SeamSide& side, double lo, double hi, size_t* first, size_t* last) {
  const std::vector<double>& t = side.Along();
  const auto f = std::lower_bound(t.begin(), t.end(), lo), l = std::lower_bound(t.begin(), t.end(), hi);
  if (f == t.end() || l == t.end() || *f != lo || *l != hi) return false;
  *first = size_t(f - t.begin());
  *last = size_t(l - t.begin());
  return *last > *first;
}

/// Of two leaves' lines that meet over [lo, hi], the one with more
/// micropolygons there, which moves onto the other's vertices (0: a, 1: b,
/// either when they have as many: b); -1 when a line has no vertex at an end.
int FinerSide(const SeamSide& a, const SeamSide& b, double lo, double hi) {
  size_t a0, a1, b0, b1;
  if (!SeamSpan(a, lo, hi, &a0, &a1) || !SeamSpan(b, lo, hi, &b0, &b1)) return -1;
  return a1 - a0 <= b1 - b0 ? 1 : 0;
}

/// Makes the finer line meet the coarser over [lo, hi]: each of the coarse
/// side's vertices moves the fine side's vertex nearest it (in order) to
/// its parameter, the fine side's vertices between two of them go evenly
/// between, and are snapped, once displaced, onto the segment joining them.
/// Writes the fine side's lattice and plan only.
void Seam(const SeamSide& coarseSide, SeamSide fine, double lo, double hi) {
  size_t c0, c1, f0, f1;
  if (!SeamSpan(coarseSide, lo, hi, &c0, &c1) || !SeamSpan(fine, lo, hi, &f0, &f1)) return;
  const std::vector<double>& coarse = coarseSide.Along();
  const std::vector<double>& own = fine.Along();
  const size_t count = c1 - c0;
  // at[k]: the fine side's vertex that takes the coarse side's vertex k,
  // the nearest, after the one before and leaving one for each after.
  thread_local std::vector<size_t> at;  // per thread: a plan makes thousands of seams
  at.resize(count + 1);
  at[0] = f0;
  at[count] = f1;
  size_t j = f0;
  for (size_t k = 1; k < count; ++k) {
    const double t = coarse[c0 + k];
    while (j + 1 < f1 && own[j + 1] <= t) ++j;
    const size_t nearest = own[j + 1] - t < t - own[j] ? j + 1 : j;
    at[k] = std::clamp(nearest, at[k - 1] + 1, f1 - (count - k));
  }
  std::vector<double>* line = nullptr;
  for (size_t k = 0; k < count; ++k) {
    const size_t p = at[k], q = at[k + 1];
    const double t0 = coarse[c0 + k], t1 = coarse[c0 + k + 1];
    for (size_t s = p; s < q; ++s) {
      const double w = double(s - p) / double(q - p);
      const double t = s == p ? t0 : (1.0 - w) * t0 + w * t1;
      if (s > p) fine.plan->seams.push_back({fine.Index(s), fine.Index(p), fine.Index(q), static_cast<float>(w)});
      if (t == own[s]) continue;
      if (!line) line = &fine.Line();
      (*line)[s] = t;
    }
  }
}

}  // namespace

bool Dicer::Culled(const Bound3& b, bool wholeImage) const {
  if (b.IsEmpty() || !std::isfinite(b.min.x + b.min.y + b.min.z + b.max.x + b.max.y + b.max.z))
    return true;
  if (b.max.z < s_.nearClip || b.min.z > s_.farClip) return true;
  Vec3 corners[8];
  for (int c = 0; c < 8; ++c)
    corners[c] = Vec3(c & 1 ? b.max.x : b.min.x, c & 2 ? b.max.y : b.min.y, c & 4 ? b.max.z : b.min.z);
  for (const ClippingPlane& plane : s_.clippingPlanes) {
    bool allOut = true;
    for (const Vec3& p : corners)
      if (glm::dot(p - plane.point, plane.normal) <= 0.0) allOut = false;
    if (allOut) return true;
  }
  // The frustum as four half-spaces in homogeneous raster coordinates;
  // with depth of field, the region grown by the largest circle of
  // confusion of the bound's depth range (blur reaches in from outside),
  // and no side test for a bound reaching the eye (its blur is unbounded).
  double gx = 0.0, gy = 0.0;
  if (s_.lensX != 0.0 || s_.lensY != 0.0) {
    if (!(b.min.z > s_.eyeEpsilon)) return false;
    const double coc = std::max(std::abs(s_.invFocus - 1.0 / b.min.z), std::abs(s_.invFocus - 1.0 / b.max.z));
    gx = std::abs(s_.lensX) * coc;
    gy = std::abs(s_.lensY) * coc;
  }
  const double rx0 = (wholeImage ? s_.imageX0 : s_.regionX0) - gx, rx1 = (wholeImage ? s_.imageX1 : s_.regionX1) + gx,
               ry0 = (wholeImage ? s_.imageY0 : s_.regionY0) - gy, ry1 = (wholeImage ? s_.imageY1 : s_.regionY1) + gy;
  int outside[4] = {0, 0, 0, 0};
  for (const Vec3& p : corners) {
    Vec4 h = s_.rasterFromCamera.TransformHPoint(Vec4(p, 1.0));
    if (h.x - rx0 * h.w < 0.0) ++outside[0];
    if (rx1 * h.w - h.x < 0.0) ++outside[1];
    if (h.y - ry0 * h.w < 0.0) ++outside[2];
    if (ry1 * h.w - h.y < 0.0) ++outside[3];
  }
  for (int side = 0; side < 4; ++side)
    if (outside[side] == 8) return true;
  return false;
}

bool Dicer::RasterBound(const Bound3& b, double* x0, double* y0, double* x1, double* y1) const {
  *x0 = *y0 = INFINITY;
  *x1 = *y1 = -INFINITY;
  for (int c = 0; c < 8; ++c) {
    Vec3 p(c & 1 ? b.max.x : b.min.x, c & 2 ? b.max.y : b.min.y, c & 4 ? b.max.z : b.min.z);
    Vec4 h = s_.rasterFromCamera.TransformHPoint(Vec4(p, 1.0));
    if (!(h.w > 0.0)) return false;
    double x = h.x / h.w, y = h.y / h.w;
    *x0 = std::min(*x0, x);
    *y0 = std::min(*y0, y);
    *x1 = std::max(*x1, x);
    *y1 = std::max(*y1, y);
  }
  if (s_.lensX != 0.0 || s_.lensY != 0.0) {
    // |1/fd - 1/z| is largest at one end of the depth range (both ends lie
    // in front of the eye here).
    const double coc = std::max(std::abs(s_.invFocus - 1.0 / b.min.z), std::abs(s_.invFocus - 1.0 / b.max.z));
    *x0 -= std::abs(s_.lensX) * coc;
    *x1 += std::abs(s_.lensX) * coc;
    *y0 -= std::abs(s_.lensY) * coc;
    *y1 += std::abs(s_.lensY) * coc;
  }
  return std::isfinite(*x0 + *y0 + *x1 + *y1);
}

double Dicer::ShadingRate(const Piece& piece) const {
  const RecordInfo& info = *piece.info;
  const bool moving = !info.keyFromOpen.empty() || !piece.keys.empty();
  const bool lens = s_.lensX != 0.0 || s_.lensY != 0.0;
  double rate = info.shadingRate;
  if (!(moving && info.motionFactor > 0.0) && !(lens && info.focusFactor > 0.0)) return rate;
  Bound3 b = piece.prim->Bound();
  if (b.IsEmpty()) return rate;
  auto raster = [&](const Vec3& p, double* x, double* y) {
    const Vec4 h = s_.rasterFromCamera.TransformHPoint(Vec4(p, 1.0));
    if (!(h.w > s_.eyeEpsilon) && s_.perspective) return false;
    *x = h.x / h.w;
    *y = h.y / h.w;
    return std::isfinite(*x) && std::isfinite(*y);
  };
  if (moving && info.motionFactor > 0.0) {
    const Vec3 centre = 0.5 * (b.min + b.max);
    double x0, y0, x, y, motion = 0.0;
    if (raster(centre, &x0, &y0)) {
      for (size_t q = 1; q < info.keyFromOpen.size(); ++q)
        if (raster(info.keyFromOpen[q].TransformPoint(centre), &x, &y)) motion = std::max(motion, std::hypot(x - x0, y - y0));
      for (const auto& key : piece.keys) {
        const Bound3 k = key->Bound();
        if (!k.IsEmpty() && raster(0.5 * (k.min + k.max), &x, &y)) motion = std::max(motion, std::hypot(x - x0, y - y0));
      }
    }
    rate *= 1.0 + info.motionFactor * std::min(motion, 1e6) / 16.0;
  }
  if (lens && info.focusFactor > 0.0 && b.min.z > s_.eyeEpsilon) {
    // The least |1/fd - 1/z| over the depth range: 0 when it spans the focus.
    const double a = s_.invFocus - 1.0 / b.min.z, c = s_.invFocus - 1.0 / b.max.z;
    const double least = (a > 0.0) == (c > 0.0) ? std::min(std::abs(a), std::abs(c)) : 0.0;
    // The image is the surface seen through a disk of this diameter:
    // micropolygons a quarter of it across show no more than the disk does.
    const double diameter = 2.0 * std::min(std::abs(s_.lensX), std::abs(s_.lensY)) * least;
    const double quarter = 0.25 * std::min(diameter, 1e6);
    rate = std::max(rate, info.focusFactor * quarter * quarter);
  }
  return rate;
}

Bound3 Dicer::WidenedBound(const Piece& piece) const {
  Bound3 b = piece.prim->Bound();
  // Deforming: every key's piece (each vertex moves linearly between them).
  for (const auto& key : piece.keys)
    if (!b.IsEmpty()) b.Extend(key->Bound());
  const double r = piece.info->displacementRadius;
  if (r > 0.0 && !b.IsEmpty()) {
    b.min -= Vec3(r);
    b.max += Vec3(r);
  }
  const std::vector<Matrix4>& keys = piece.info->keyFromOpen;
  if (keys.size() > 1 && !b.IsEmpty()) {
    Bound3 moved = b;
    for (size_t q = 1; q < keys.size(); ++q)
      for (int c = 0; c < 8; ++c)
        moved.Extend(keys[q].TransformPoint(
            Vec3(c & 1 ? b.max.x : b.min.x, c & 2 ? b.max.y : b.min.y, c & 4 ? b.max.z : b.min.z)));
    b = moved;
  }
  return b;
}

namespace {

/// MeasureRoot's per-vertex arrays, kept per thread between calls.
struct MeasureScratch {
  std::vector<double> rx, ry, scale;
  std::vector<double> lengthAlong[2], lineEdges[2], lineTurns[2];
  std::vector<uint8_t> lineWhole[2];
  std::vector<uint8_t> ok;
  std::vector<Vec3> P;
  void Resize(size_t n) {
    rx.resize(n);
    ry.resize(n);
    ok.resize(n);
    P.resize(n);
    scale.resize(n);
  }
};

}  // namespace

std::shared_ptr<const RootDensity> Dicer::MeasureRoot(const Piece& piece, bool onScreenOnly, int testRate,
                                                     Grid& test) const {
  auto density = std::make_shared<RootDensity>();
  double extentU = 1.0, extentV = 1.0;
  if (const auto* surface = dynamic_cast<const primitives::ParametricSurface*>(piece.prim.get())) {
    extentU = surface->Range().u1 - surface->Range().u0;
    extentV = surface->Range().v1 - surface->Range().v0;
  }
  piece.prim->Dice(testRate, testRate, GridFields(GridField::P), test);
  const int row = testRate + 1;
  const size_t n = static_cast<size_t>(test.VertexCount());
  // Scratch per thread: a plan measures thousands of pieces.
  thread_local MeasureScratch scratch;
  scratch.Resize(n);
  std::vector<double>& rx = scratch.rx;
  std::vector<double>& ry = scratch.ry;
  std::vector<uint8_t>& ok = scratch.ok;
  for (size_t k = 0; k < n; ++k) {
    Vec3 p(test.P[k], test.P[n + k], test.P[2 * n + k]);
    Vec4 h = s_.rasterFromCamera.TransformHPoint(Vec4(p, 1.0));
    ok[k] = !s_.perspective || p.z > s_.eyeEpsilon;
    if (ok[k] && h.w != 0.0) {
      rx[k] = h.x / h.w;
      ry[k] = h.y / h.w;
    } else {
      ok[k] = 0;
      rx[k] = ry[k] = 0.0;
    }
  }
  // Edges with an end on (or near) the screen set the rate: the parts far
  // off screen are culled piece by piece and need no micropolygons.
  const double slackX = 0.25 * (s_.imageX1 - s_.imageX0), slackY = 0.25 * (s_.imageY1 - s_.imageY0);
  auto onScreen = [&](size_t a) {
    return rx[a] >= s_.imageX0 - slackX && rx[a] <= s_.imageX1 + slackX && ry[a] >= s_.imageY0 - slackY &&
           ry[a] <= s_.imageY1 + slackY;
  };
  // A raster edge's length, capped (0 when an end cannot be projected):
  // each edge of the test grid once (lengthAlong[0] the edge from vertex k
  // along u, [1] along v), read by the measures below.
  std::vector<double>* lengthAlong = scratch.lengthAlong;
  for (int d = 0; d < 2; ++d) lengthAlong[d].assign(n, 0.0);
  for (int j = 0; j < row; ++j)
    for (int i = 0; i < row; ++i) {
      const size_t a = size_t(j * row + i);
      for (int d = 0; d < 2; ++d) {
        if (d == 0 ? i + 1 >= row : j + 1 >= row) continue;
        const size_t b = d == 0 ? a + 1 : a + size_t(row);
        if (!ok[a] || !ok[b]) continue;
        const double l = std::hypot(rx[b] - rx[a], ry[b] - ry[a]);
        lengthAlong[d][a] = std::isfinite(l) ? std::min(l, s_.maxEdge) : s_.maxEdge;
      }
    }
  auto len = [&](size_t a, size_t b) { return b == a + 1 ? lengthAlong[0][a] : lengthAlong[1][a]; };
  double longestU = 0.0, longestV = 0.0;
  for (int pass = 0; pass < (onScreenOnly ? 1 : 2) && longestU == 0.0 && longestV == 0.0; ++pass) {
    auto edge = [&](size_t a, size_t b) {
      if (!ok[a] || !ok[b]) return 0.0;
      if (pass == 0 && !onScreen(a) && !onScreen(b)) return 0.0;
      if (onScreenOnly && !(onScreen(a) && onScreen(b))) return 0.0;
      return len(a, b);
    };
    for (int j = 0; j < row; ++j)
      for (int i = 0; i + 1 < row; ++i) {
        longestU = std::max(longestU, edge(j * row + i, j * row + i + 1));
        longestV = std::max(longestV, edge(i * row + j, (i + 1) * row + j));
      }
  }
  // What halving the piece would save: its count goes with the product of
  // its longest edges along u and v; each half has its own.
  {
    const int half = testRate / 2;
    // Longest u and v edges over rows [j0, j1] x columns [i0, i1] of vertices.
    auto longest = [&](int i0, int i1, int j0, int j1, double* u, double* v) {
      *u = *v = 0.0;
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
          if (i < i1) *u = std::max(*u, len(size_t(j * row + i), size_t(j * row + i + 1)));
          if (j < j1) *v = std::max(*v, len(size_t(j * row + i), size_t((j + 1) * row + i)));
        }
    };
    double u, v, ua, va, ub, vb;
    longest(0, testRate, 0, testRate, &u, &v);
    if (u > 0.0 && v > 0.0 && half > 0) {
      longest(0, half, 0, testRate, &ua, &va);
      longest(half, testRate, 0, testRate, &ub, &vb);
      density->gainU = 1.0 - (ua * va + ub * vb) / (2.0 * u * v);
      longest(0, testRate, 0, half, &ua, &va);
      longest(0, testRate, half, testRate, &ub, &vb);
      density->gainV = 1.0 - (ua * va + ub * vb) / (2.0 * u * v);
    }
  }
  const double shadingRate = ShadingRate(piece);
  density->shadingRate = shadingRate;
  const double side = std::sqrt(shadingRate);
  // A blurred piece's silhouettes may stray as much farther as its
  // micropolygons' sides are longer (ShadingRate).
  const double flatness = kFlatness * std::sqrt(shadingRate / piece.info->shadingRate);
  const bool binary = piece.info->binaryDice;
  // Each line of the test grid, once: the camera-space length of each of
  // its edges and the turn at each of its vertices (0 at its ends), which
  // the turning measure and the flatness below both read.
  std::vector<Vec3>& P = scratch.P;
  for (size_t k = 0; k < n; ++k) P[k] = Vec3(test.P[k], test.P[n + k], test.P[2 * n + k]);
  std::vector<double>* lineEdges = scratch.lineEdges;  // [0] u lines (rows), [1] v lines (columns)
  std::vector<double>* lineTurns = scratch.lineTurns;
  std::vector<uint8_t>* lineWhole = scratch.lineWhole;
  for (int d = 0; d < 2; ++d) {
    lineEdges[d].assign(size_t(row) * size_t(testRate), 0.0);
    lineTurns[d].assign(size_t(row) * size_t(row), 0.0);
    lineWhole[d].assign(size_t(row), 1);
    for (int j = 0; j < row; ++j) {
      auto at = [&](int t) { return d == 0 ? size_t(j * row + t) : size_t(t * row + j); };
      double* edges = &lineEdges[d][size_t(j) * size_t(testRate)];
      for (int t = 0; t < testRate; ++t) {
        edges[t] = glm::length(P[at(t + 1)] - P[at(t)]);
        if (!(edges[t] > 0.0) || !std::isfinite(edges[t])) lineWhole[d][size_t(j)] = 0;
      }
      for (int t = 1; t < testRate; ++t) {
        // The turn at vertex t between the edges either side.
        const double l0 = edges[t - 1], l1 = edges[t];
        if (!(l0 > 0.0) || !(l1 > 0.0) || !std::isfinite(l0 + l1)) continue;
        const Vec3 e0 = P[at(t)] - P[at(t - 1)], e1 = P[at(t + 1)] - P[at(t)];
        lineTurns[d][size_t(j) * size_t(row) + size_t(t)] =
            std::acos(std::clamp(glm::dot(e0, e1) / (l0 * l1), -1.0, 1.0));
      }
    }
  }
  // However small on screen, a curved root gets enough micropolygons to
  // follow its shape (a sub-pixel sphere diced 1 x 1 has no area at all).
  const double turnsU = TestGridTurning(test, true, lineTurns[0], lineWhole[0]) / kMaxTurnPerMicropolygon;
  const double turnsV = TestGridTurning(test, false, lineTurns[1], lineWhole[1]) / kMaxTurnPerMicropolygon;
  auto rate = [&](double longest, double extent, double turns, double* raw) {
    double perUnit = std::max(longest * testRate / side, std::ceil(turns - 0.01)) / std::max(extent, 1e-300);
    // At most kMaxRootRate micropolygons along the piece (a part of an eye
    // split may be a tiny share of the original parameter range).
    double cap = std::max(1.0, PowerOfTwoAtMost(std::max(1.0, kMaxRootRate / std::max(extent, 1e-300))));
    *raw = std::min(perUnit, cap);
    double d = binary ? PowerOfTwoAtLeast(std::max(1.0, perUnit)) : DyadicRateAtLeast(std::max(1.0, perUnit));
    return std::min(d, cap);
  };
  if (onScreenOnly && longestU == 0.0 && longestV == 0.0) return nullptr;
  density->u = rate(longestU, extentU, turnsU, &density->rawU);
  density->v = rate(longestV, extentV, turnsV, &density->rawV);
  // What each test interval along u (v) needs, in micropolygons, for a
  // planned leaf's spacing (Plan): its longest raster length over the
  // micropolygon side, and at least enough that a micropolygon's chord
  // strays at most kFlatness pixels from the surface, seen side on (a
  // silhouette): an interval of chord c pixels (not foreshortened) turning
  // by an angle a strays about c a / 8, so it needs sqrt(c a / (8 kFlatness)).
  density->lengthU.assign(size_t(testRate), 0.0);
  density->lengthV.assign(size_t(testRate), 0.0);
  density->flatU.assign(size_t(testRate), 0.0);
  density->flatV.assign(size_t(testRate), 0.0);
  {
    std::vector<double>& scale = scratch.scale;  // raster pixels per camera-space unit across the view at each vertex
    std::fill(scale.begin(), scale.end(), 0.0);
    for (size_t k = 0; k < n; ++k) {
      if (!ok[k]) continue;
      const double d = 1e-3 * std::max(glm::length(P[k]), 1e-30);
      const Vec4 hx = s_.rasterFromCamera.TransformHPoint(Vec4(P[k] + Vec3(d, 0.0, 0.0), 1.0));
      const Vec4 hy = s_.rasterFromCamera.TransformHPoint(Vec4(P[k] + Vec3(0.0, d, 0.0), 1.0));
      if (hx.w == 0.0 || hy.w == 0.0) continue;
      const double sx = std::hypot(hx.x / hx.w - rx[k], hx.y / hx.w - ry[k]) / d;
      const double sy = std::hypot(hy.x / hy.w - rx[k], hy.y / hy.w - ry[k]) / d;
      if (std::isfinite(sx + sy)) scale[k] = std::max(sx, sy);
    }
    const bool displaced = piece.info->displacementRadius > 0.0;
    // Along a line of the test grid, vertex t of `count` + 1 at index at(t),
    // with the length of each of its edges and the turn at each vertex.
    auto line = [&](auto at, int count, const double* edges, const double* turnAt, IntervalValues& need,
                    IntervalValues& flatNeed) {
      for (int t = 0; t < count; ++t) {
        const size_t a = at(t), b = at(t + 1);
        double turn = 0.0;
        if (t > 0) turn += 0.5 * turnAt[size_t(t)];
        if (t + 1 < count) turn += 0.5 * turnAt[size_t(t + 1)];
        if (t == 0 || t + 1 == count) turn *= 2.0;
        const double chord = edges[t] * 0.5 * (scale[a] + scale[b]);
        double flat = std::sqrt(std::max(0.0, chord * turn) / (8.0 * flatness));
        if (!std::isfinite(flat)) flat = 0.0;
        const double grazing = displaced ? std::min(kDisplacedGrazing * chord, s_.maxEdge) / side : 0.0;
        need[size_t(t)] = std::max({need[size_t(t)], len(a, b) / side, std::min(flat, s_.maxEdge), grazing});
        flatNeed[size_t(t)] = std::max(flatNeed[size_t(t)], std::min(flat, s_.maxEdge));
      }
    };
    for (int j = 0; j < row; ++j) {
      line([&](int t) { return size_t(j * row + t); }, testRate, &lineEdges[0][size_t(j) * size_t(testRate)],
           &lineTurns[0][size_t(j) * size_t(row)], density->lengthU, density->flatU);
      line([&](int t) { return size_t(t * row + j); }, testRate, &lineEdges[1][size_t(j) * size_t(testRate)],
           &lineTurns[1][size_t(j) * size_t(row)], density->lengthV, density->flatV);
    }
    double sumU = 0.0, sumV = 0.0;
    for (double l : density->lengthU) sumU += l;
    for (double l : density->lengthV) sumV += l;
    density->rawU = std::max(density->rawU, std::min(sumU, kMaxRootRate) / std::max(extentU, 1e-300));
    density->rawV = std::max(density->rawV, std::min(sumV, kMaxRootRate) / std::max(extentV, 1e-300));
  }
  density->turnsU = std::ceil(turnsU - 0.01) / std::max(extentU, 1e-300);
  density->turnsV = std::ceil(turnsV - 0.01) / std::max(extentV, 1e-300);
  if (const int fixedU = piece.prim->FixedRateU(); fixedU > 0) density->u = fixedU / std::max(extentU, 1e-300);
  // However a root bends in raster space, it dices at most its budget.
  const double budget = MicropolygonBudget(piece);
  const double total = density->u * extentU * density->v * extentV;
  if (total > budget) {
    const double f = std::sqrt(budget / total);
    density->u = PowerOfTwoAtMost(std::max(1.0, density->u * f));
    density->v = PowerOfTwoAtMost(std::max(1.0, density->v * f));
    density->rawU *= f;
    density->rawV *= f;
    for (double& l : density->lengthU) l *= f;
    for (double& l : density->lengthV) l *= f;
    density->turnsU *= f;
    density->turnsV *= f;
    ++count_.overBudget;
  }
  return density;
}

void Dicer::SplitInto(const Piece& piece, primitives::SplitDirection direction, bool keepRoot, int eyeSplits,
                      std::vector<Piece>& out) {
  ++count_.splits;
  SplitParts(piece, direction, keepRoot, eyeSplits, out);
}

void Dicer::SplitParts(const Piece& piece, primitives::SplitDirection direction, bool keepRoot, int eyeSplits,
                       std::vector<Piece>& out) const {
  std::vector<std::unique_ptr<primitives::Primitive>> parts;
  piece.prim->Split(direction, parts);
  // Deformation keys split as the piece did: the direction Auto chose (a
  // surface's halves differ from it in u or in v), then part by part.
  std::vector<std::vector<std::unique_ptr<primitives::Primitive>>> keyParts(piece.keys.size());
  if (!piece.keys.empty()) {
    primitives::SplitDirection resolved = direction;
    const auto* surface = dynamic_cast<const primitives::ParametricSurface*>(piece.prim.get());
    if (direction == primitives::SplitDirection::Auto && surface && parts.size() == 2) {
      if (const auto* half = dynamic_cast<const primitives::ParametricSurface*>(parts[0].get()))
        resolved = half->Range().u0 != surface->Range().u0 || half->Range().u1 != surface->Range().u1
                       ? primitives::SplitDirection::U
                       : primitives::SplitDirection::V;
    }
    bool inStep = true;
    for (size_t k = 0; k < piece.keys.size() && inStep; ++k) {
      piece.keys[k]->Split(resolved, keyParts[k]);
      inStep = keyParts[k].size() == parts.size();
      for (size_t i = 0; i < parts.size() && inStep; ++i) inStep = !parts[i] == !keyParts[k][i];
    }
    if (!inStep) {
      ++count_.keysOutOfStep;
      keyParts.clear();
    }
  }
  for (size_t i = parts.size(); i-- > 0;) {
    if (!parts[i]) continue;
    Piece child;
    child.prim = std::move(parts[i]);
    for (auto& key : keyParts) child.keys.push_back(std::move(key[i]));
    child.info = piece.info;
    child.root = keepRoot ? piece.root : nullptr;
    child.eyeSplits = eyeSplits;
    child.remeasures = piece.remeasures;
    child.budgetShare = piece.budgetShare;
    out.push_back(std::move(child));
  }
}

bool Dicer::LongStrip(const primitives::Primitive& prim, const BucketRange& range, double nv, bool evenV) const {
  // A hair spanning a few rows of buckets would be held from its first
  // bucket to its last; pieces of about two buckets are held while those
  // are in flight. Not below 8 micropolygons along (per-grid costs).
  return prim.FixedRateU() > 0 && evenV && nv >= 8.0 && !range.Empty() &&
         (range.by1 - range.by0 >= 2 || range.bx1 - range.bx0 >= 2);
}

bool Dicer::UnderDiced(const Piece& piece, double nu, double nv) {
  // A coarse test grid of the piece itself: each of its edges spans
  // nu / kCheckRate micropolygons; edges whose raster bound meets the
  // screen (with the filter margin) count.
  constexpr int t = kCheckRate;
  piece.prim->Dice(t, t, GridFields(GridField::P), testGrid_);
  const size_t n = static_cast<size_t>(testGrid_.VertexCount());
  double rx[(t + 1) * (t + 1)], ry[(t + 1) * (t + 1)];
  bool ok[(t + 1) * (t + 1)];
  for (size_t k = 0; k < n; ++k) {
    const Vec3 p(testGrid_.P[k], testGrid_.P[n + k], testGrid_.P[2 * n + k]);
    const Vec4 h = s_.rasterFromCamera.TransformHPoint(Vec4(p, 1.0));
    ok[k] = (!s_.perspective || p.z > s_.eyeEpsilon) && h.w != 0.0;
    rx[k] = ok[k] ? h.x / h.w : 0.0;
    ry[k] = ok[k] ? h.y / h.w : 0.0;
    ok[k] = ok[k] && std::isfinite(rx[k] + ry[k]);
  }
  double most = 0.0;
  const bool fixedU = piece.prim->FixedRateU() > 0;  // a strip: its width is not diced
  auto edge = [&](size_t a, size_t b, double micropolygons) {
    if (!ok[a] || !ok[b] || std::max(rx[a], rx[b]) < s_.imageX0 || std::min(rx[a], rx[b]) > s_.imageX1 ||
        std::max(ry[a], ry[b]) < s_.imageY0 || std::min(ry[a], ry[b]) > s_.imageY1)
      return;
    most = std::max(most, std::hypot(rx[b] - rx[a], ry[b] - ry[a]) / micropolygons);
  };
  for (int j = 0; j <= t; ++j)
    for (int i = 0; i < t; ++i) {
      if (!fixedU) edge(size_t(j * (t + 1) + i), size_t(j * (t + 1) + i + 1), nu / t);
      edge(size_t(i * (t + 1) + j), size_t((i + 1) * (t + 1) + j), nv / t);
    }
  return most > kUnderDiceFactor * std::sqrt(ShadingRate(piece)) + kUnderDiceSlack;
}

Dicer::RootSides Dicer::SideLattices(const Closure& closure, double shadingRate, const Grid& g) const {
  RootSides sides;
  sides.range = closure.range;
  const size_t n = static_cast<size_t>(g.VertexCount());
  if (g.P.size() < 3 * n || n == 0) return sides;
  auto raster = [&](int i, int j, double* x, double* y) {
    const size_t k = static_cast<size_t>(g.Index(i, j));
    const Vec3 p(g.P[k], g.P[n + k], g.P[2 * n + k]);
    const Vec4 h = s_.rasterFromCamera.TransformHPoint(Vec4(p, 1.0));
    if ((s_.perspective && !(p.z > s_.eyeEpsilon)) || h.w == 0.0) return false;
    *x = h.x / h.w;
    *y = h.y / h.w;
    return std::isfinite(*x + *y);
  };
  const primitives::ParamRange& r = closure.range;
  const double micropolygon = std::sqrt(shadingRate);
  double scale = 0.0;
  for (size_t k = 0; k < 3 * n; ++k) scale = std::max(scale, std::fabs(double(g.P[k])));
  for (int s = 0; s < 4; ++s) {
    if (s < 2 ? closure.v : closure.u) continue;
    const bool alongU = s < 2;
    const int count = alongU ? g.nu : g.nv, line = s == 0 || s == 2 ? 0 : (alongU ? g.nv : g.nu);
    const double lo = alongU ? r.u0 : r.v0, length = alongU ? r.u1 - r.u0 : r.v1 - r.v0;
    const int units = std::max(1, static_cast<int>(std::lround(length)));
    if (count % units != 0) continue;
    const int per = count / units;  // test points per unit stretch
    auto vertex = [&](int t, int* i, int* j) {
      *i = alongU ? t : line;
      *j = alongU ? line : t;
    };
    for (int unit = 0; unit < units; ++unit) {
      const double a = units == 1 ? lo : lo + unit, b = units == 1 ? lo + length : lo + unit + 1;
      // Its length on screen along the test points on it (the same points
      // seen from the other side), summed in sorted order so that traversed
      // either way it comes out the same. A stretch that is one point (a
      // sphere's pole, a triangle's third corner) cannot crack.
      std::vector<double> pieces;
      bool ok = true, point = true;
      double xa = 0.0, ya = 0.0;
      int i0, j0;
      vertex(unit * per, &i0, &j0);
      const size_t first = static_cast<size_t>(g.Index(i0, j0));
      for (int t = unit * per; t <= (unit + 1) * per && ok; ++t) {
        int i, j;
        vertex(t, &i, &j);
        const size_t k = static_cast<size_t>(g.Index(i, j));
        for (size_t c = 0; c < 3; ++c)
          point = point && std::fabs(double(g.P[c * n + k]) - g.P[c * n + first]) <= 1e-7 * scale;
        double xb, yb;
        ok = raster(i, j, &xb, &yb);
        if (ok && t > unit * per) pieces.push_back(std::hypot(xb - xa, yb - ya));
        xa = xb;
        ya = yb;
      }
      if (point) continue;
      double wanted = b - a;  // behind the eye: its ends only
      if (ok) {
        std::sort(pieces.begin(), pieces.end());
        double onScreen = 0.0;
        for (double d : pieces) onScreen += d;
        const double steps = onScreen / (micropolygon * kSideLatticeSpacing);
        if (steps > 1.0) wanted = (b - a) / std::min(steps, kMaxRootRate);
      }
      const double step = LatticeStep(wanted, a, b - a);
      if (step > 0.0) sides.stretches[s].push_back({a, b, step});
    }
  }
  return sides;
}

void Dicer::Plan(Piece root, std::vector<Piece>& stack) {
  // Halve (at parameter midpoints, so every range stays dyadic) whatever
  // still spans the eye plane; the frustum test culls the parts beside the
  // eye, behind it, or outside the view. Bounded: kEyeSplitLimit halvings
  // deep, kEyeSplitBudget in all.
  // Level by level, so that when a displacement bound keeps every part
  // spanning the plane (no halving resolves it) the split budget is spent
  // evenly, not down one branch.
  // A part in front is measured on its own and halved (across its larger
  // count) while it would dice more than one grid: each leaf then dices at
  // the rate its own size on screen needs, not the root's densest one.
  std::vector<Piece> level, next, leaves;
  std::vector<std::shared_ptr<const RootDensity>> measured;
  std::vector<uint8_t> spanning;
  Closure closure;
  RootSides sides;
  // A mesh face (one of many, mostly small) is measured on the coarser test
  // grid and has no closed direction of its own; any other root is tested
  // for closure on kTestRate x kTestRate.
  const bool face = root.meshFace;
  // This thread's test grid: plans of different roots may run at once.
  // (Nothing in it is read across the parallel measures below, which may
  // run on this thread too.)
  Grid& test = testGrids_.local();
  if (const auto* surface = dynamic_cast<const primitives::ParametricSurface*>(root.prim.get())) {
    if (face) {
      // kPieceTestRate points per unit of parameter along each side.
      closure.range = surface->Range();
      const primitives::ParamRange& r = closure.range;
      const int nu = kPieceTestRate * std::max(1, static_cast<int>(std::lround(r.u1 - r.u0)));
      const int nv = kPieceTestRate * std::max(1, static_cast<int>(std::lround(r.v1 - r.v0)));
      if (nu <= 4 * kPieceTestRate && nv <= 4 * kPieceTestRate) {
        root.prim->Dice(nu, nv, GridFields(GridField::P), test);
        sides = SideLattices(closure, ShadingRate(root), test);
      }
    } else {
      root.prim->Dice(kTestRate, kTestRate, GridFields(GridField::P), test);
      closure = ClosureOf(*surface, test);
    }
  }
  const bool binary = root.info->binaryDice;
  auto count = [binary](double raw) {
    const double c = std::max(1.0, std::ceil(raw - 1e-9));
    return binary ? PowerOfTwoAtLeast(c) : c;
  };
  // The most micropolygons the plan's leaves dice together: the budget of
  // its root, and at most kBudgetScreens screens at 16 micropolygons per
  // pixel, whatever tiny shading rate asks for more.
  const double budget =
      std::min(MicropolygonBudget(root), std::max(kMinBudget, kBudgetScreens * 16.0 * s_.imagePixels));
  double leavesAsk = 0.0;  // what the leaves so far ask, before the budget scales them
  level.push_back(std::move(root));
  int splitsLeft = kEyeSplitBudget;
  std::vector<std::shared_ptr<const RootDensity>> measures;
  std::vector<uint8_t> culledAt, spansAt, halve, allowed;
  std::vector<std::vector<Piece>> halves;
  for (int depth = 0; !level.empty(); ++depth) {
    // The pieces of a level are bounded and measured in parallel (each
    // measure is of its piece alone), then decided on in order, so the
    // plan is the same for any thread count.
    const int rate = depth == 0 && !face ? kTestRate : kPieceTestRate;
    measures.assign(level.size(), nullptr);
    culledAt.assign(level.size(), 0);
    spansAt.assign(level.size(), 0);
    halve.assign(level.size(), 0);
    allowed.assign(level.size(), 0);
    halves.resize(level.size());
    // Each piece's measure and, in front of the eye, whether it asks to be
    // halved (its halves made here too, in parallel), at `scale` of the
    // rate it measures along u and v.
    auto decide = [&](size_t i, double scale) {
      halve[i] = allowed[i] = 0;
      halves[i].clear();
      if (!measures[i]) return;
      const RootDensity& d = *measures[i];
      const auto* surface = dynamic_cast<const primitives::ParametricSurface*>(level[i].prim.get());
      if (!surface) return;
      const primitives::ParamRange& r = surface->Range();
      const double nu = count(d.rawU * scale * (r.u1 - r.u0)), nv = count(d.rawV * scale * (r.v1 - r.v0));
      // Halved while it asks for more than a grid, or while its rate
      // varies so much across it that halving saves a good share. A piece
      // that blur dices coarser takes grids of at most kBlurredGridSize:
      // its rate follows its least blur, which a large piece takes from
      // its sharpest part (and its cost is the blur's samples, not the
      // grid's fixed costs).
      const double most = d.shadingRate > level[i].info->shadingRate
                              ? std::min<double>(s_.gridSize, kBlurredGridSize)
                              : double(s_.gridSize);
      const bool uneven = nu * nv >= kMinUnevenSplit && std::max(d.gainU, d.gainV) > kUnevenGain;
      if ((nu * nv > most && std::max(nu, nv) >= 2.0) || uneven) {
        const bool alongU = nu * nv > most ? nu >= nv : d.gainU >= d.gainV;
        halve[i] = 1;
        SplitParts(level[i], alongU ? primitives::SplitDirection::U : primitives::SplitDirection::V, false,
                   level[i].eyeSplits, halves[i]);
        // A cut off its sides' lattices would leave a neighbour's vertex
        // out: the piece then stays whole, larger than a grid.
        allowed[i] = sides.Allow(halves[i], 0);
      }
    };
    auto measure = [&](size_t i) {
      const Bound3 b = WidenedBound(level[i]);
      // Against the whole image, not the crop window: what a plan splits
      // and how its leaves meet must not depend on the crop (a farm tile
      // dices as the whole render does); leaves off the crop are culled
      // when they are processed.
      culledAt[i] = Culled(b, true);
      spansAt[i] = !culledAt[i] && SpansEye(b);
      if (!culledAt[i] && !spansAt[i]) measures[i] = MeasureRoot(level[i], false, rate, testGrids_.local());
      decide(i, 1.0);
    };
    ForEachPart(level.size(), measure);
    // Past the budget, every leaf is diced coarser in the end (planScale
    // below): a piece is halved only while it asks for more than a grid at
    // the scale the plan's ask so far already implies. (A piece whose halves
    // each ask as much as it does, as a flatness need capped at the longest
    // edge does, would otherwise be halved to kPlanPieces leaves.)
    {
      double ask = leavesAsk;
      for (size_t i = 0; i < level.size(); ++i)
        if (measures[i]) ask += Asked(level[i], *measures[i]);
      if (ask > budget) {
        const double scale = std::sqrt(budget / ask);
        ForEachPart(level.size(), [&](size_t i) {
          if (halve[i]) decide(i, scale);
        });
      }
    }
    {
      size_t halfCount = 0, leafCount = 0;
      for (size_t i = 0; i < level.size(); ++i) {
        halfCount += halves[i].size();
        leafCount += halve[i] ? 0 : 1;
      }
      next.reserve(halfCount);
      leaves.reserve(leaves.size() + leafCount);
    }
    spanning.reserve(leaves.capacity());
    measured.reserve(leaves.capacity());
    for (size_t at = 0; at < level.size(); ++at) {
      Piece& p = level[at];
      if (culledAt[at]) {
        ++count_.culled;
        continue;
      }
      const bool spans = spansAt[at];
      if (spans && p.eyeSplits < kEyeSplitLimit && splitsLeft > 0) {
        --splitsLeft;
        ++count_.eyeSplits;
        SplitInto(p, primitives::SplitDirection::Auto, false, p.eyeSplits + 1, next);
        continue;
      }
      std::shared_ptr<const RootDensity> d = std::move(measures[at]);
      if (spans) d = MeasureRoot(p, true, kTestRate, test);
      if (!d) d = MeasureRoot(p, false, rate, test);
      if (halve[at] && leaves.size() + level.size() + next.size() < kPlanPieces) {
        ++count_.splits;
        if (allowed[at]) {
          for (Piece& half : halves[at]) next.push_back(std::move(half));
          continue;
        }
      }
      if (spans) p.eyeSplits = kEyeSplitLimit;  // diced across the plane, clipped
      p.root = nullptr;
      spanning.push_back(spans);
      leavesAsk += Asked(p, *d);
      measured.push_back(std::move(d));
      leaves.push_back(std::move(p));
    }
    level.swap(next);
    next.clear();
  }
  std::vector<std::vector<Piece>>().swap(halves);  // the last level's buffers, before the lattices are made
  // Each leaf dices at the counts its own measure asks: the parts near the
  // eye are far larger on screen than those far away, and one density for
  // all would be too coarse near or enormous far.
  std::vector<LeafDice> dice(leaves.size());
  for (size_t i = 0; i < leaves.size(); ++i) {
    LeafDice& l = dice[i];
    l.surface = dynamic_cast<const primitives::ParametricSurface*>(leaves[i].prim.get());
    l.du = measured[i]->rawU;
    l.dv = measured[i]->rawV;
  }
  // All the parts together dice at most the budget of one root.
  double total = 0.0;
  for (const LeafDice& l : dice) total += l.Micropolygons();
  double planScale = 1.0;
  if (total > budget) {
    planScale = std::sqrt(budget / total);
    for (LeafDice& l : dice) {
      l.du *= planScale;
      l.dv *= planScale;
    }
    ++count_.overBudget;
  }
  // Where two leaves share an edge, the one with fewer micropolygons along
  // the shared stretch keeps its vertices there; the other puts a vertex on
  // each of them, spreads the rest of its own evenly between, and once
  // displaced moves those onto the straight segments between (Seam,
  // SnapToLattice): the same parameters are the same points displaced
  // alike, so the two edges become one polyline. Each leaf dices the ends
  // of every stretch it shares (a neighbour's corner) and nothing else of
  // its neighbours: a tensor grid's column runs through every row, and a
  // neighbour's vertices on one edge would be columns across the whole grid.
  // The leaves still spanning the eye plane are diced whole (their
  // projection has no bound): at most kMaxSpanningMicropolygons of them in all.
  double spanningTotal = 0.0;
  for (size_t i = 0; i < leaves.size(); ++i)
    if (spanning[i]) spanningTotal += dice[i].Micropolygons() * planScale * planScale;
  const double spanningScale =
      spanningTotal > kMaxSpanningMicropolygons ? std::sqrt(kMaxSpanningMicropolygons / spanningTotal) : 1.0;
  const std::vector<SharedEdge> edges = SharedEdges(dice, closure);
  std::vector<std::array<std::vector<double>, 2>> endsOf(leaves.size());  // [0] along u, [1] along v
  for (const SharedEdge& e : edges)
    for (const size_t leaf : {e.a, e.b}) {
      std::vector<double>& ends = endsOf[leaf][e.alongU ? 0 : 1];
      ends.push_back(e.lo);
      ends.push_back(e.hi);
    }
  std::vector<std::vector<LatticeSnap>> snapsOf(leaves.size());
  for (size_t i = 0; i < leaves.size(); ++i)
    if (dice[i].surface) sides.AddSnaps(dice[i].surface->Range(), snapsOf[i]);
  total = 0.0;
  for (const LeafDice& l : dice) total += l.Micropolygons();
  // Each leaf's lattice from its own measure, the stretch ends and its
  // mesh face's side lattices (in parallel: they are independent), then the
  // seams, then the leaves onto the stack in order.
  std::vector<std::shared_ptr<primitives::ParametricSurface::Lattice>> lattices(leaves.size());
  std::vector<std::shared_ptr<LeafPlan>> plans(leaves.size());
  auto finish = [&](size_t i) {
    Piece& leaf = leaves[i];
    const double scale = spanning[i] ? planScale * spanningScale : planScale;
    const double share = dice[i].surface && total > 0.0 ? dice[i].Micropolygons() / total : 1.0;
    leaf.budgetShare *= share;
    if (!dice[i].surface) {
      // Not parametric: diced as a root of its own.
      leaf.root = std::make_shared<RootDensity>(*measured[i]);
      return;
    }
    const primitives::ParamRange& r = dice[i].surface->Range();
    auto plan = std::make_shared<LeafPlan>();
    auto lattice = std::make_shared<primitives::ParametricSurface::Lattice>();
    for (const bool alongU : {true, false}) {
      std::vector<double> points{alongU ? r.u0 : r.v0, alongU ? r.u1 : r.v1};
      for (const double t : endsOf[i][alongU ? 0 : 1])
        if (t > points[0] && t < points[1]) points.push_back(t);
      for (const LatticeSnap& s : snapsOf[i]) {
        if (s.alongU != alongU) continue;
        const double m = std::round((s.hi - s.lo) / s.step);
        for (double j = 0; j <= m; ++j) points.push_back(j < m ? s.lo + j * s.step : s.hi);
      }
      std::sort(points.begin(), points.end());
      points.erase(std::unique(points.begin(), points.end()), points.end());
      // Each gap at the leaf's own rate, its vertices spaced evenly on screen
      // (by the test intervals' lengths: a plane in perspective gets rows
      // closer together far away). Binary: power-of-two counts of
      // power-of-two gaps, an even lattice.
      const RootDensity& d = *measured[i];
      const double lo = alongU ? r.u0 : r.v0, hi = alongU ? r.u1 : r.v1;
      const double density = (alongU ? dice[i].du : dice[i].dv) * scale / planScale;
      const double turns = (alongU ? d.turnsU : d.turnsV) * scale;
      std::vector<double>& out = alongU ? lattice->u : lattice->v;
      const Spacing spacing(alongU ? d.lengthU : d.lengthV, lo, hi);
      const Spacing flatSpacing(alongU ? d.flatU : d.flatV, lo, hi);
      for (size_t g = 0; g + 1 < points.size(); ++g) {
        const double p = points[g], q = points[g + 1];
        if (binary || !spacing.Usable()) {
          const int parts = static_cast<int>(std::min(count(density * (q - p)), kMaxRootRate));
          for (int k = 0; k < parts; ++k) {
            const double f = double(k) / parts;
            out.push_back((1.0 - f) * p + f * q);
          }
          continue;
        }
        const double lp = spacing.At(p), lq = spacing.At(q);
        // ShadingRate is an area (RISpec 3.2): the gap takes the count
        // nearest what its length on screen asks, so its micropolygons'
        // sides average the rate's side; never fewer than its flatness and
        // its curvature ask (silhouettes stay round).
        const double flatNeed = flatSpacing.Usable() ? (flatSpacing.At(q) - flatSpacing.At(p)) * scale : 0.0;
        const int parts = static_cast<int>(std::min(
            std::max({std::max(1.0, std::round((lq - lp) * scale)), count(flatNeed), count(turns * (q - p))}),
            kMaxRootRate));
        out.push_back(p);
        for (int k = 1; k < parts; ++k) {
          double t = spacing.Inverse(lp + (lq - lp) * k / parts);
          // Strictly inside the gap and increasing, whatever the rounding.
          if (!(t > out.back()) || !(t < q)) t = out.back() + (q - out.back()) / (parts - k + 1);
          out.push_back(t);
        }
      }
      out.push_back(points.back());
    }
    plan->snaps = std::move(snapsOf[i]);
    if (spanning[i]) {
      // A leaf still spanning the eye plane after every eye split (a surface
      // through the eye point) dices at most one grid, evenly: there are up
      // to kEyeSplitBudget of them.
      const double cells = double(lattice->u.size() - 1) * double(lattice->v.size() - 1);
      if (cells > s_.gridSize) {
        const double f = std::sqrt(double(s_.gridSize) / cells);
        for (const bool alongU : {true, false}) {
          std::vector<double>& out = alongU ? lattice->u : lattice->v;
          const double lo = out.front(), hi = out.back();
          const int parts = std::max(1, static_cast<int>(double(out.size() - 1) * f));
          out.clear();
          for (int k = 0; k < parts; ++k) {
            const double g = double(k) / parts;
            out.push_back((1.0 - g) * lo + g * hi);
          }
          out.push_back(hi);
        }
        plan->snaps.clear();
      }
    }
    lattices[i] = std::move(lattice);
    plans[i] = std::move(plan);
  };
  ForEachPart(leaves.size(), finish);
  // The seams: which side of each edge moves (reading the columns and rows
  // alone), then, in parallel, each leaf's own in the order of its edges
  // (a seam writes only its finer side).
  auto sideA = [&](const SharedEdge& e) { return SeamSide{lattices[e.a].get(), plans[e.a].get(), e.alongU, true}; };
  auto sideB = [&](const SharedEdge& e) { return SeamSide{lattices[e.b].get(), plans[e.b].get(), e.alongU, false}; };
  std::vector<int8_t> finer(edges.size(), -1);
  std::vector<size_t> firstSeam(leaves.size() + 1, 0), seamEdges;  // per leaf its edges as the finer side
  for (size_t k = 0; k < edges.size(); ++k) {
    const SharedEdge& e = edges[k];
    if (spanning[e.a] || spanning[e.b] || !lattices[e.a] || !lattices[e.b]) continue;
    finer[k] = static_cast<int8_t>(FinerSide(sideA(e), sideB(e), e.lo, e.hi));
    if (finer[k] >= 0) ++firstSeam[(finer[k] ? e.b : e.a) + 1];
  }
  for (size_t i = 0; i < leaves.size(); ++i) firstSeam[i + 1] += firstSeam[i];
  seamEdges.resize(firstSeam.back());
  {
    std::vector<size_t> fill(firstSeam.begin(), firstSeam.end() - 1);
    for (size_t k = 0; k < edges.size(); ++k)
      if (finer[k] >= 0) seamEdges[fill[finer[k] ? edges[k].b : edges[k].a]++] = k;
  }
  auto seamsOf = [&](size_t i) {
    for (size_t s = firstSeam[i]; s < firstSeam[i + 1]; ++s) {
      const SharedEdge& e = edges[seamEdges[s]];
      if (finer[seamEdges[s]]) Seam(sideA(e), sideB(e), e.lo, e.hi);
      else Seam(sideB(e), sideA(e), e.lo, e.hi);
    }
  };
  ForEachPart(leaves.size(), seamsOf);
  for (size_t i = 0; i < leaves.size(); ++i) {
    if (!lattices[i]) continue;
    auto* surface = dynamic_cast<primitives::ParametricSurface*>(leaves[i].prim.get());
    surface->SetLattice(lattices[i]);
    plans[i]->lattice = std::move(lattices[i]);
    leaves[i].plan = std::move(plans[i]);
  }
  stack.reserve(stack.size() + leaves.size());
  for (size_t i = leaves.size(); i-- > 0;) stack.push_back(std::move(leaves[i]));
}

bool Dicer::Plans(const Piece& piece, bool spansEye) const {
  const bool aggregate = !piece.prim->Diceable();
  if (aggregate || piece.plan) return false;
  const bool parametric = dynamic_cast<const primitives::ParametricSurface*>(piece.prim.get()) != nullptr;
  return (spansEye && piece.eyeSplits < kEyeSplitLimit) ||
         (!piece.root && parametric && piece.prim->FixedRateU() == 0);
}

bool Dicer::Prepare(Piece& piece, bool spansEye, std::vector<Piece>& stack) {
  // A parametric root (or a face spanning the eye plane) is planned: split
  // into leaves each measured on its own. An aggregate (a mesh) waits for
  // its first bucket (SplitAggregate); its faces are roots of their own.
  if (Plans(piece, spansEye)) {
    Plan(std::move(piece), stack);
    return true;
  }
  if (!piece.prim->Diceable() || piece.plan) return false;
  if (!piece.root) {
    // A part left spanning the eye plane is measured on its edges well on
    // screen: those reaching towards the eye plane project without bound.
    if (spansEye) piece.root = MeasureRoot(piece, true, kTestRate, testGrid_);
    if (!piece.root) piece.root = MeasureRoot(piece, false, kTestRate, testGrid_);
  }
  return false;
}

bool Dicer::SplitAggregate(const Piece& piece, std::vector<Piece>& stack) {
  if (piece.prim->Diceable()) return false;
  const size_t first = stack.size();
  SplitInto(piece, primitives::SplitDirection::Auto, false, piece.eyeSplits, stack);
  for (size_t i = first; i < stack.size(); ++i) {
    stack[i].budgetShare = piece.budgetShare / double(stack.size() - first);
    stack[i].meshFace = true;
  }
  return true;
}

bool Dicer::Rates(const Piece& piece, const BucketRange& range, bool spansEye, std::vector<Piece>& stack, int* nu,
                  int* nv) {
  if (piece.plan) {
    // A leaf of Plan: diced at its lattice, whole.
    *nu = static_cast<int>(piece.plan->lattice->u.size()) - 1;
    *nv = static_cast<int>(piece.plan->lattice->v.size()) - 1;
    return true;
  }
  auto split = [&](primitives::SplitDirection direction, bool keepRoot) {
    SplitInto(piece, direction, keepRoot, piece.eyeSplits, stack);
  };
  double extentU = 1.0, extentV = 1.0;
  if (const auto* surface = dynamic_cast<const primitives::ParametricSurface*>(piece.prim.get())) {
    extentU = surface->Range().u1 - surface->Range().u0;
    extentV = surface->Range().v1 - surface->Range().v0;
  }
  const double nuExact = std::max(1.0, std::round(piece.root->u * extentU));
  const double nvExact = std::max(1.0, std::round(piece.root->v * extentV));
  // Halve an even rate only (rates are m * 2^s): the halves stay exact.
  // (A patch mesh piece of two or more whole patches is cut at a patch
  // boundary, which is exact for any rate.)
  const bool evenU = std::fmod(nuExact, 2.0) == 0.0 || extentU >= 2.0;
  const bool evenV = std::fmod(nvExact, 2.0) == 0.0 || extentV >= 2.0;
  if (nuExact * nvExact > s_.gridSize && (evenU || evenV)) {
    // Of two exact directions, cut the larger rate.
    const bool alongU = evenU && (!evenV || nuExact >= nvExact);
    split(alongU ? primitives::SplitDirection::U : primitives::SplitDirection::V, true);
    return false;
  }
  if (LongStrip(*piece.prim, range, nvExact, evenV)) {
    split(primitives::SplitDirection::V, true);
    return false;
  }
  if (!spansEye && piece.remeasures < kRemeasureLimit && UnderDiced(piece, nuExact, nvExact)) {
    // Its parts become roots of their own, measured again (they may crack
    // against each other: only such pathological surfaces are cut this way).
    const size_t first = stack.size();
    split(primitives::SplitDirection::Auto, false);
    for (size_t i = first; i < stack.size(); ++i) {
      ++stack[i].remeasures;
      stack[i].budgetShare = piece.budgetShare / double(stack.size() - first);
    }
    ++count_.remeasured;
    return false;
  }
  *nu = static_cast<int>(nuExact);
  *nv = static_cast<int>(nvExact);
  return true;
}

double Dicer::MicropolygonBudget(const Piece& piece) const {
  return std::max(kMinBudget, kBudgetScreens * s_.imagePixels / piece.info->shadingRate) * piece.budgetShare;
}

/// Moves the vertices of a planned leaf's shared edges (LeafPlan) that lie
/// between two lattice points onto the straight line between the vertices
/// at those points: the neighbour does the same, and both evaluated and
/// displaced the lattice vertices alike, so the two edges are one polyline.
void SnapToLattice(Grid& grid, const LeafPlan& plan) {
  const size_t n = static_cast<size_t>(grid.VertexCount());
  const primitives::ParametricSurface::Lattice& lattice = *plan.lattice;
  if (grid.P.size() < 3 * n || lattice.u.size() != size_t(grid.nu) + 1 || lattice.v.size() != size_t(grid.nv) + 1)
    return;
  for (const LatticeSnap& snap : plan.snaps) {
    const std::vector<double>& along = snap.alongU ? lattice.u : lattice.v;
    const std::vector<double>& across = snap.alongU ? lattice.v : lattice.u;
    int line;
    if (snap.line == across.front()) line = 0;
    else if (snap.line == across.back()) line = snap.alongU ? grid.nv : grid.nu;
    else continue;
    auto index = [&](size_t k) {
      return static_cast<size_t>(snap.alongU ? grid.Index(int(k), line) : grid.Index(line, int(k)));
    };
    auto find = [&](double t) {
      auto it = std::lower_bound(along.begin(), along.end(), t);
      return it != along.end() && *it == t ? size_t(it - along.begin()) : along.size();
    };
    for (size_t k = 1; k + 1 < along.size(); ++k) {
      const double t = along[k];
      if (t <= snap.lo || t >= snap.hi) continue;
      const double t0 = snap.lo + std::floor((t - snap.lo) / snap.step) * snap.step, t1 = t0 + snap.step;
      if (t0 == t) continue;
      const size_t k0 = find(t0), k1 = find(t1);
      if (k0 >= along.size() || k1 >= along.size()) continue;
      const float w = static_cast<float>((t - t0) / snap.step);
      const size_t at = index(k), a = index(k0), b = index(k1);
      for (size_t c = 0; c < 3; ++c) grid.P[c * n + at] = (1.0f - w) * grid.P[c * n + a] + w * grid.P[c * n + b];
    }
  }
  for (const SeamSnap& seam : plan.seams) {
    const size_t at = size_t(seam.at), a = size_t(seam.a), b = size_t(seam.b);
    if (at >= n || a >= n || b >= n) continue;
    for (size_t c = 0; c < 3; ++c)
      grid.P[c * n + at] = (1.0f - seam.w) * grid.P[c * n + a] + seam.w * grid.P[c * n + b];
  }
}

/// The raster area of a projected grid's micropolygons (each quad's, by the
/// shoelace formula over its diagonals); non-finite quads count nothing.
double RasterArea(const hider::ShadedGridStorage& g) {
  double area = 0.0;
  const int row = g.nu + 1;
  for (int j = 0; j < g.nv; ++j)
    for (int i = 0; i < g.nu; ++i) {
      const size_t a = size_t(j * row + i), b = a + 1, c = a + size_t(row) + 1, d = a + size_t(row);
      const double q = 0.5 * std::fabs((double(g.x[c]) - g.x[a]) * (double(g.y[d]) - g.y[b]) -
                                       (double(g.x[d]) - g.x[b]) * (double(g.y[c]) - g.y[a]));
      if (std::isfinite(q)) area += q;
    }
  return area;
}

}  // namespace reyes
