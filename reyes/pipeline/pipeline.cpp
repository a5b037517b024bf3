#include "reyes/pipeline/pipeline.h"

#include <sys/resource.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <vector>

#include <glm/geometric.hpp>

#include "hider/hider.h"
#include "primitives/parametric.h"
#include "primitives/primitive.h"
#include "reyes/pipeline/aov.h"
#include "reyes/pipeline/shade.h"
#include "reyes/pipeline/shading.h"

namespace reyes {
namespace {

using Clock = std::chrono::steady_clock;

/// Halvings of a root across the eye plane: what still spans it after that
/// many (a surface through the eye point itself) is diced and clipped.
constexpr int kEyeSplitLimit = 40;
/// Halvings of one root across the eye plane in all: bounds the work when
/// halving resolves nothing (a displacement bound larger than the distance
/// to the eye keeps every part spanning the plane).
constexpr int kEyeSplitBudget = 1024;
/// Most pieces one Plan holds at once; beyond that its leaves dice larger
/// grids, split further without measuring.
constexpr size_t kPlanPieces = 1 << 16;
/// Test grid of a part of a planned root (the root itself uses kTestRate).
constexpr int kPieceTestRate = 4;
/// The lattice two planned leaves share along an edge steps at most this
/// many micropolygons of the coarser one, and more than half as many.
constexpr double kLatticeSpacing = 4.0;
/// The same for the lattice of a mesh face's side (RootSides), which the
/// mesh's outline and silhouettes follow: at most two micropolygons.
constexpr double kSideLatticeSpacing = 2.0;
/// Largest micropolygon count along one parameter direction of a root.
constexpr double kMaxRootRate = 32768.0;
/// A root dices at most this many times the micropolygons the whole image
/// needs at its shading rate (and at least kMinBudget may): a bound on the
/// work of any finite input, far above what a visible surface needs.
constexpr double kBudgetScreens = 64.0;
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
/// Largest angle (radians) a root's surface may turn across one micropolygon,
/// however small it is on screen: a full circle takes at least 16.
constexpr double kMaxTurnPerMicropolygon = 3.14159265358979323846 / 8.0;

/// How far (radians) the test grid's rows (alongU) or columns turn: the
/// largest over rows of the angles between consecutive non-zero edges, scaled
/// from the rate - 1 turns between edges to the rate edges.
double TestGridTurning(const Grid& grid, bool alongU) {
  const int rate = alongU ? grid.nu : grid.nv, lines = (alongU ? grid.nv : grid.nu) + 1;
  const size_t n = static_cast<size_t>(grid.VertexCount());
  auto at = [&](int line, int k) {
    const size_t idx = static_cast<size_t>(alongU ? line * (grid.nu + 1) + k : k * (grid.nu + 1) + line);
    return Vec3(grid.P[idx], grid.P[n + idx], grid.P[2 * n + idx]);
  };
  double most = 0.0;
  for (int line = 0; line < lines; ++line) {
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

/// Forwards diagnostics from any thread to a sink, one at a time.
class LockedSink : public rib::DiagnosticSink {
 public:
  explicit LockedSink(rib::DiagnosticSink& target) : target_(target) {}

 protected:
  void Report(rib::Severity severity, const rib::Location& loc, const std::string& message) override {
    std::lock_guard<std::mutex> lock(mutex_);
    if (severity == rib::Severity::Error) target_.Error(loc, message);
    else target_.Warning(loc, message);
  }

 private:
  rib::DiagnosticSink& target_;
  std::mutex mutex_;
};

/// What the pipeline keeps per scene primitive.
struct RecordInfo {
  const Primitive* record = nullptr;
  double displacementRadius = 0.0;  ///< camera-space widening of every bound
  double shadingRate = 1.0;
  bool matte = false;
  bool oneSided = false;
  bool binaryDice = false;  ///< Attribute "dice" "binary": power-of-two rates only
  hider::ShadingInterpolation interpolation = hider::ShadingInterpolation::Constant;
  FallbackSurface surface = FallbackSurface::Facing;
  GridFields fields;
  PrimitiveShading shading;  ///< the SL shaders; a null surface means fallback shading
  bool runShaders = false;   ///< some shader of the primitive runs
};

/// The dice density of a root, per unit of its own parameters.
struct RootDensity {
  double u = 1.0, v = 1.0;
  /// As measured, before rounding to the rates u, v are (per unit parameter).
  double rawU = 1.0, rawV = 1.0;
};

/// Where a planned leaf shares an edge with another leaf: along u at
/// v = line (or along v at u = line) over [lo, hi], both dice the lattice
/// lo + k * step among their vertices there and move the vertices in
/// between onto the straight line between the lattice vertices either side.
struct LatticeSnap {
  bool alongU = true;
  double line = 0.0, lo = 0.0, hi = 0.0, step = 1.0;
};

/// A leaf of Renderer::Plan: the parameters it dices at (also set on its
/// surface) and its shared edges.
struct LeafPlan {
  std::shared_ptr<const primitives::ParametricSurface::Lattice> lattice;
  std::vector<LatticeSnap> snaps;
};

struct Closure;
struct RootSides;

/// A primitive or a piece of one, waiting to be split or diced.
struct Piece {
  std::unique_ptr<primitives::Primitive> prim;
  const RecordInfo* info = nullptr;
  std::shared_ptr<const RootDensity> root;  ///< null until measured
  std::shared_ptr<const LeafPlan> plan;  ///< a leaf of Plan: diced as it says, never split
  bool meshFace = false;  ///< a part of an aggregate (a mesh's face or a half of the mesh): its sides meet others
  int eyeSplits = 0;
  int remeasures = 0;     ///< times an ancestor was found under-diced and its parts measured again
  double budgetShare = 1.0;  ///< the share of its scene primitive's micropolygon budget a new root of it gets
  bool spansEye = false;  ///< diced across the eye plane: keep only what lies in front
};

/// Buckets a raster rectangle touches (inclusive), empty when none.
struct BucketRange {
  int bx0 = 0, by0 = 0, bx1 = -1, by1 = -1;
  bool Empty() const { return bx1 < bx0 || by1 < by0; }
  bool Contains(int bx, int by) const { return bx >= bx0 && bx <= bx1 && by >= by0 && by <= by1; }
};

/// A piece split as far as it goes, with its dice rates: it waits in the
/// ready list of a bucket of its range, whose hide step dices and shades it
/// there unless that bucket's opaque depth hides it, and then passes it on.
struct ReadyPiece {
  Piece piece;
  uint64_t id = 0;  ///< job number: the order of the geometry step (same for any thread count)
  int nu = 1, nv = 1;
  BucketRange range;  ///< the buckets it may reach (those before its geometry bucket excluded)
  float zmin = 0.0f;  ///< nearest camera-space depth of its widened bound, a rounding error nearer
  float x0 = 0.0f, y0 = 0.0f, x1 = 0.0f, y1 = 0.0f;  ///< raster bound of the widened bound, a little wider
  bool occludable = false;  ///< false for pieces spanning the eye plane (no raster bound)
};

/// A diced and shaded piece, ready for the buckets it overlaps.
struct ShadedPiece {
  /// What the buckets sample: the grid, or its kept runs when micropolygons
  /// are left out; empty when there is nothing to show (backfacing, failed).
  std::vector<std::shared_ptr<const hider::ShadedGridStorage>> grids;
  BucketRange actual;  ///< the buckets its projected vertices reach
};

/// Per-bucket state.
struct BucketSlot {
  std::vector<Piece> queue;  ///< pieces whose raster bound starts here (geometry step only)
  std::mutex mutex;          ///< guards grids and ready
  std::vector<std::pair<uint64_t, std::shared_ptr<const hider::ShadedGridStorage>>> grids;
  std::vector<ReadyPiece> ready;  ///< pieces to dice here unless occluded
  /// Geometry step not run yet + pieces and grids that may still be handed to it.
  std::atomic<int> pending{1};
  bool hidden = false;  ///< guarded by the scheduler mutex
};

/// Adds a duration to an atomic nanosecond counter.
void AddTime(std::atomic<int64_t>& counter, Clock::time_point since) {
  counter += std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - since).count();
}

/// Largest factor by which the upper 3x3 of m stretches a vector (its
/// spectral norm: the root of the largest eigenvalue of A^T A, by power
/// iteration; exact for similarity transforms), never below the truth by
/// more than a rounding error.
double MaxStretch(const Matrix4& m) {
  double ata[3][3];
  double frobenius = 0.0;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      ata[r][c] = 0.0;
      for (int k = 0; k < 3; ++k) ata[r][c] += m(r, k) * m(c, k);
      frobenius += m(r, c) * m(r, c);
    }
  if (!(frobenius > 0.0) || !std::isfinite(frobenius)) return std::sqrt(std::max(0.0, frobenius));
  double v[3] = {1.0, 0.7, 0.4}, lambda = 0.0;
  for (int it = 0; it < 100; ++it) {
    double w[3];
    for (int r = 0; r < 3; ++r) w[r] = ata[r][0] * v[0] + ata[r][1] * v[1] + ata[r][2] * v[2];
    const double len = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    if (!(len > 0.0)) break;
    for (int r = 0; r < 3; ++r) v[r] = w[r] / len;
    lambda = len;
  }
  // Power iteration approaches the largest eigenvalue from below: a tiny
  // margin keeps the bound conservative; the Frobenius norm caps it.
  return std::min(std::sqrt(frobenius), std::sqrt(lambda) * (1.0 + 1e-6));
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

hider::DisplaySpec ToDisplaySpec(const Display& d, const Options& options) {
  hider::DisplaySpec spec;
  spec.name = d.name;
  std::string type = d.type;
  for (char& ch : type) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  spec.type = type;
  spec.mode = d.mode.empty() ? "rgba" : d.mode;
  for (const rib::Parameter& p : d.params)
    if (p.name == "type" && !p.strings.empty() && p.strings[0] == "float") spec.floatPixels = true;
  auto quantize = [&](std::string_view key, hider::QuantizeSpec* out) {
    auto it = options.quantize.find(key);
    if (it == options.quantize.end()) return;
    out->one = it->second.one;
    out->min = it->second.min;
    out->max = it->second.max;
    out->ditherAmplitude = it->second.ditherAmplitude;
  };
  quantize("rgba", &spec.colorQuantize);
  quantize("z", &spec.depthQuantize);
  return spec;
}

/// The matrices a "zfile"/"shadow" display stores: world to camera, and
/// world to screen normalised so that the image spans [-1,1] (y up).
void SetDepthMapMatrices(const SpaceTable& spaces, hider::DisplaySpec* spec) {
  const Matrix4 normalFromNdc(2, 0, 0, 0, 0, -2, 0, 0, 0, 0, 1, 0, -1, 1, 0, 1);
  const Matrix4 screen = spaces.cameraFromWorld * spaces.screenFromCamera * spaces.ndcFromScreen * normalFromNdc;
  for (int k = 0; k < 16; ++k) {
    spec->worldToCamera[size_t(k)] = static_cast<float>(spaces.cameraFromWorld.Rows()[size_t(k)]);
    spec->worldToScreen[size_t(k)] = static_cast<float>(screen.Rows()[size_t(k)]);
  }
}

hider::FrameOptions ToFrameOptions(const Options& o) {
  hider::FrameOptions f;
  f.xResolution = o.xResolution;
  f.yResolution = o.yResolution;
  f.cropXMin = static_cast<float>(o.cropWindow.xMin);
  f.cropXMax = static_cast<float>(o.cropWindow.xMax);
  f.cropYMin = static_cast<float>(o.cropWindow.yMin);
  f.cropYMax = static_cast<float>(o.cropWindow.yMax);
  f.xSamples = std::max(1, ClampToInt(std::round(o.xSamples)));
  f.ySamples = std::max(1, ClampToInt(std::round(o.ySamples)));
  f.filter.name = o.pixelFilter;
  f.filter.xWidth = o.filterXWidth;
  f.filter.yWidth = o.filterYWidth;
  f.nearClip = o.nearClip;
  f.farClip = o.farClip;
  Color threshold = o.OpacityThreshold();
  for (int c = 0; c < 3; ++c) f.opacityThreshold[c] = threshold[c];
  std::array<int, 2> bucket = o.BucketSize();
  f.bucketSize = std::max(1, std::max(bucket[0], bucket[1]));
  f.gain = o.gain;
  f.gamma = o.gamma;
  return f;
}


/// The micropolygons of a shaded grid to leave out of the image (nu * nv
/// flags, u fastest), and how many.
struct DroppedMicropolygons {
  std::vector<uint8_t> drop;
  uint64_t count = 0;
};

/// Sides 1 on a grid that partly faces away: flags the micropolygons whose
/// four vertices face away from the eye.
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

/// A grid spanning the eye plane: flags the micropolygons with a vertex on or
/// behind it (z <= eyeEpsilon), which cannot be projected.
void DropBehindEye(const Grid& grid, double eyeEpsilon, DroppedMicropolygons& out) {
  const size_t n = static_cast<size_t>(grid.VertexCount());
  if (grid.P.size() < 3 * n) return;
  std::vector<uint8_t> behind(n);
  for (size_t k = 0; k < n; ++k) behind[k] = !(grid.P[2 * n + k] > eyeEpsilon);
  const int row = grid.nu + 1;
  out.drop.resize(static_cast<size_t>(grid.nu) * static_cast<size_t>(grid.nv), 0);
  for (int j = 0; j < grid.nv; ++j)
    for (int i = 0; i < grid.nu; ++i) {
      uint8_t& d = out.drop[static_cast<size_t>(j * grid.nu + i)];
      if (!d && (behind[j * row + i] || behind[j * row + i + 1] || behind[(j + 1) * row + i] ||
                 behind[(j + 1) * row + i + 1])) {
        d = 1;
        ++out.count;
      }
    }
}

/// Flags the micropolygons with a vertex whose colour, opacity or raster
/// position is NaN or infinite (a shader that divided by zero, took the log
/// of 0, ...): such samples would poison every pixel their filter reaches.
/// Returns the number of such vertices.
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
  const int nu = shaded.nu, nv = shaded.nv, row = nu + 1;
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
  return points;
}

/// The runs of kept micropolygons of each row as one-row grids (copies of
/// the same vertices, so they stay watertight); a single empty grid when
/// every micropolygon is dropped.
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
      for (int r = 0; r < 2; ++r)
        for (int c = 0; c < width; ++c) {
          const size_t from = static_cast<size_t>((j + r) * row + i + c);
          const size_t to = static_cast<size_t>(r * width + c);
          part->x[to] = shaded.x[from];
          part->y[to] = shaded.y[from];
          part->z[to] = shaded.z[from];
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

/// A points grid: the disks that cannot be drawn get radius 0 (cover
/// nothing): behind the eye plane (perspective, z <= eyeEpsilon), or with a
/// non-finite position, radius, colour or opacity. Returns how many had a
/// non-finite value.
uint64_t DropPoints(const Grid& grid, double eyeEpsilon, bool perspective, hider::ShadedGridStorage& shaded) {
  const size_t n = shaded.x.size();
  uint64_t bad = 0;
  for (size_t k = 0; k < n && k < shaded.radius.size(); ++k) {
    if (perspective && grid.P.size() >= 3 * n && !(grid.P[2 * n + k] > eyeEpsilon)) {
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

/// The primitive of the lowest-numbered job that met a problem: the place a
/// once-per-render warning names, the same for any thread count.
class FirstJob {
 public:
  void Note(uint64_t job, const rib::Location& loc) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (job < job_) {
      job_ = job;
      loc_ = loc;
    }
  }
  const rib::Location& Loc() const { return loc_; }

 private:
  std::mutex mutex_;
  uint64_t job_ = UINT64_MAX;
  rib::Location loc_;
};

/// The raster bound of the vertices of a projected grid that lie in front of
/// the eye plane (z > eyeEpsilon); an empty bound when none does.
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

/// One render: the scheduler and its shared state.
class Renderer {
 public:
  Renderer(const Scene& scene, const RenderSettings& settings, rib::DiagnosticSink& sink,
           hider::Hider& hider, std::unique_ptr<ShaderLibrary> library)
      : scene_(scene),
        settings_(settings),
        sink_(sink),
        hider_(hider),
        frame_(hider.GetFrame()),
        rasterFromCamera_(scene.spaces.RasterFromCamera()),
        perspective_(scene.options.projection == ProjectionKind::Perspective),
        library_(std::move(library)) {
    const Options& o = scene.options;
    nearClip_ = std::max(static_cast<double>(o.nearClip), 1e-10);
    farClip_ = o.farClip;
    eyeEpsilon_ = std::min(nearClip_, 1e-4);
    gridSize_ = std::max(1, o.GridSize());
    bucketSize_ = frame_.Options().bucketSize;
    bucketsX_ = frame_.BucketsX();
    bucketsY_ = frame_.BucketsY();
    marginX_ = frame_.Filter().MarginX();
    marginY_ = frame_.Filter().MarginY();
    const hider::PixelRect& crop = frame_.CropPixels();
    cropX0_ = crop.x0;
    cropY0_ = crop.y0;
    regionX0_ = crop.x0 - marginX_ - 1.0;
    regionY0_ = crop.y0 - marginY_ - 1.0;
    regionX1_ = crop.x1 + marginX_ + 1.0;
    regionY1_ = crop.y1 + marginY_ + 1.0;
    maxEdge_ = 2.0 * (o.xResolution + o.yResolution);
    imagePixels_ = double(o.xResolution) * double(o.yResolution);
    int threads = tbb::this_task_arena::max_concurrency();
    window_ = bucketsX_ + 2 * threads + 2;
    slots_ = std::make_unique<BucketSlot[]>(static_cast<size_t>(bucketsX_) * bucketsY_ + 1);
  }

  /// Renders every bucket; false if a task failed (the displays are then aborted).
  bool Run(RenderStats* stats);

 private:
  void Prepare();
  /// Says how each area light is approximated and how much geometry it registered.
  void ReportAreaLights();
  /// Finds and binds the SL shaders of a scene primitive (Prepare only).
  void BindShaders(const Primitive& rec, RecordInfo& info);
  void StartGeometryLocked();
  void Geometry(int k);
  void Process(Piece piece, int k, std::vector<Piece>& stack);
  /// Process for a piece that dices at a size of its own (Primitive::FixedDice: a chunk of points).
  void ProcessFixed(Piece piece, const Bound3& b, bool spansEye, int nu, int nv, int k);
  /// Gives a piece its job number and rates and puts it in bucket k's ready list.
  void MakeReady(Piece piece, int nu, int nv, const BucketRange& range, const Bound3& b, double x0, double y0,
                 double x1, double y1, int k);
  /// Splits a parametric root (or a face spanning the eye plane) into the
  /// leaves it dices as: halved while it spans the eye plane (up to
  /// kEyeSplitLimit) or while its own measure asks for more than one grid;
  /// pushes the leaves onto `stack`, each with its LeafPlan (the lattice it
  /// dices at and the edges it shares with other leaves).
  void Plan(Piece root, std::vector<Piece>& stack);
  /// The side lattices of a root from its test grid (testGrid_, diced at
  /// kTestRate) and its closed directions.
  RootSides SideLattices(const Closure& closure, double shadingRate) const;
  /// Splits a piece and pushes its parts onto `out` (last part first); they
  /// keep its dice density when `keepRoot`.
  void SplitInto(const Piece& piece, primitives::SplitDirection direction, bool keepRoot, int eyeSplits,
                 std::vector<Piece>& out);
  /// True when the piece's micropolygons at nu x nv would be far larger on
  /// screen than its shading rate asks: the root's 8 x 8 test grid missed
  /// how it bends in raster space (a control point far behind the rest,
  /// seen in perspective). Geometry step only (uses testGrid_).
  bool UnderDiced(const Piece& piece, double nu, double nv);
  /// True for a strip (a curve piece, Primitive::FixedRateU) reaching over
  /// more than two buckets across or down, that can still be halved exactly
  /// along v into pieces of at least 4 micropolygons: such a piece is halved
  /// so that memory follows the buckets in flight.
  bool LongStrip(const primitives::Primitive& prim, const BucketRange& range, double nv, bool evenV) const;
  /// A piece still spanning the eye plane, diced whole: its range becomes
  /// every bucket (its projection has no bound). False, counted as culled,
  /// when there is no bucket.
  bool ClipAtEye(Piece& piece, BucketRange* range);
  /// A piece in front of the eye plane: its raster bound and bucket range.
  /// False when it is culled (off screen, counted) or queued at its first
  /// bucket, later than k (then `piece` is moved from).
  bool Place(Piece& piece, const Bound3& b, int k, BucketRange* range, double* x0, double* y0, double* x1, double* y1);
  /// The most micropolygons one root may dice: its share of kBudgetScreens
  /// times what the whole image needs at the primitive's shading rate (a
  /// scene primitive has it all; parts measured again divide their parent's).
  double MicropolygonBudget(const Piece& piece) const {
    return std::max(kMinBudget, kBudgetScreens * imagePixels_ / piece.info->shadingRate) * piece.budgetShare;
  }
  /// The piece's camera-space bound widened by its displacement bound.
  Bound3 WidenedBound(const Piece& piece) const;
  bool SpansEye(const Bound3& b) const { return perspective_ && b.min.z < eyeEpsilon_; }
  bool Culled(const Bound3& b) const;
  BucketRange RangeOf(double x0, double y0, double x1, double y1) const;
  bool RasterBound(const Bound3& b, double* x0, double* y0, double* x1, double* y1) const;
  /// The dice density of a root; `onScreenOnly`: from edges with both ends
  /// on (or near) the screen only, null when there is none.
  std::shared_ptr<const RootDensity> MeasureRoot(const Piece& piece, bool onScreenOnly = false, int testRate = kTestRate);
  /// Dices, displaces, shades and projects a piece (thread-safe).
  ShadedPiece DiceShade(ReadyPiece& ready);
  /// Hands a shaded piece to the buckets of its range after bucket k and
  /// releases them.
  void Attach(uint64_t id, const ShadedPiece& shaded, const BucketRange& range, int k);
  /// Moves a piece occluded in bucket k to the next bucket of its range, or
  /// culls it when there is none.
  void Defer(ReadyPiece& ready, int k);
  /// The first bucket of `range` after k in scan order, -1 when none.
  int NextInRange(const BucketRange& range, int k) const;
  /// The shaded grid, counted in held_ (and peakHeld_) until its last bucket releases it.
  std::shared_ptr<const hider::ShadedGridStorage> Held(std::shared_ptr<const hider::ShadedGridStorage> grid);
  void Release(int k);
  void Hide(int k);
  /// Records the exception being handled (the first one wins) and stops the render; call from a catch block.
  void Fail();

  const Scene& scene_;
  const RenderSettings& settings_;
  LockedSink sink_;
  hider::Hider& hider_;
  const hider::Frame& frame_;
  Matrix4 rasterFromCamera_;
  bool perspective_;
  double nearClip_ = 1e-10, farClip_ = 1e38, eyeEpsilon_ = 1e-10;
  int gridSize_ = 256;
  int bucketSize_ = 16, bucketsX_ = 0, bucketsY_ = 0, marginX_ = 0, marginY_ = 0;
  double cropX0_ = 0, cropY0_ = 0;
  double regionX0_ = 0, regionY0_ = 0, regionX1_ = 0, regionY1_ = 0;
  double maxEdge_ = 1e4;
  double imagePixels_ = 1.0;
  int window_ = 8;

  std::vector<RecordInfo> records_;
  std::unique_ptr<BucketSlot[]> slots_;
  Grid testGrid_;  // geometry step only
  uint64_t nextJob_ = 0;  // geometry step only

  tbb::task_group tasks_;
  tbb::enumerable_thread_specific<std::unique_ptr<hider::Bucket>> buckets_;
  tbb::enumerable_thread_specific<Grid> grids_;
  std::unique_ptr<ShaderLibrary> library_;
  std::unique_ptr<OnceReporter> report_;
  std::unique_ptr<slvm::texture::TextureSystem> textures_;  // the maps of this render
  std::vector<std::unique_ptr<slvm::vm::ShaderInstance>> lightInstances_;  // per Scene::lights, null: none
  tbb::enumerable_thread_specific<std::unique_ptr<GridShader>> gridShaders_;
  tbb::enumerable_thread_specific<slvm::vm::Profile> profiles_;  // --profile: one per thread
  std::mutex schedule_;  // guards the fields below
  int nextGeometry_ = 0;
  bool geometryRunning_ = false;
  int lowestUnhidden_ = 0;
  int lastProgress_ = -1;
  std::mutex blockMutex_;
  std::mutex failureMutex_;
  std::exception_ptr failure_;
  FirstJob firstNonFinite_, firstViolation_;
  std::atomic<bool> failed_{false};
  std::atomic<bool> cancelled_{false};

  std::atomic<uint64_t> primitives_{0}, splits_{0}, eyeSplits_{0}, eyeClipped_{0}, culled_{0},
      gridCount_{0}, micropolygons_{0}, shadedPoints_{0}, violations_{0}, delivered_{0}, occluded_{0},
      nonFinitePoints_{0}, nonFiniteMicropolygons_{0}, remeasured_{0}, overBudget_{0};
  /// Micropolygons of grids wholly in front of the eye, and what their
  /// raster area calls for at the shading rate (in 1/1024 micropolygons).
  std::atomic<uint64_t> measuredMicropolygons_{0}, calledFor1024_{0};
  std::atomic<int64_t> boundNs_{0}, diceNs_{0}, shadeNs_{0}, hideNs_{0};
  std::atomic<int64_t> held_{0}, peakHeld_{0};  // micropolygons in shaded grids not yet released
};

void Renderer::Prepare() {
  const Scene& scene = scene_;
  records_.resize(scene.primitives.size());
  report_ = std::make_unique<OnceReporter>(sink_);
  if (!library_) library_ = std::make_unique<ShaderLibrary>(scene.options, sink_);
  // OpenImageIO is loaded when the first map file is opened; if it cannot
  // be, the render says so once and every map reads as missing.
  textures_ = std::make_unique<slvm::texture::TextureSystem>(
      scene.options.SearchPath("texture"),
      [this](const std::string& message) { report_->Error(scene_.worldBegin, message); });
  lightInstances_.resize(scene.lights.size());
  for (size_t i = 0; i < scene.lights.size(); ++i) {
    const Light& light = scene.lights[i];
    std::shared_ptr<const slvm::vm::Shader> s = library_->Find(light.shader.name, light.shader.loc);
    if (s && s->program().type != slvm::ShaderType::Light) {
      report_->Error(light.shader.loc, "shader \"" + light.shader.name + "\" is not a light shader");
      s = nullptr;
    }
    if (s) lightInstances_[i] = std::make_unique<slvm::vm::ShaderInstance>(MakeInstance(s, light.shader, *report_));
  }
  ReportAreaLights();
  for (size_t i = 0; i < scene.primitives.size(); ++i) {
    const Primitive& rec = scene.primitives[i];
    const Attributes& a = *rec.attributes;
    RecordInfo& info = records_[i];
    info.record = &rec;
    info.shadingRate = a.shadingRate > 1e-6f ? a.shadingRate : 1e-6;
    info.matte = a.matte;
    info.oneSided = a.sides == 1;
    info.binaryDice = a.DiceBinary();
    info.interpolation = a.shadingInterpolation == ShadingInterpolation::Smooth
                             ? hider::ShadingInterpolation::Smooth
                             : hider::ShadingInterpolation::Constant;
    info.surface = a.surface && a.surface->name == "constant" ? FallbackSurface::Constant
                                                              : FallbackSurface::Facing;
    info.fields = FallbackShadingFields();
    if (info.oneSided) info.fields.Add(GridField::Ng);
    const Matrix4& cameraFromObject = rec.cameraFromObject.First();
    BindShaders(rec, info);
    AddAovFields(frame_.Options().aovs, info.fields);
    DisplacementBound db = a.GetDisplacementBound();
    if (db.sphere > 0.0f) {
      LocalSpaces local;
      local.cameraFromObject = cameraFromObject;
      local.cameraFromShader = a.displacement ? a.displacement->cameraFromShader : cameraFromObject;
      local.scoped = a.scopedSpaces.get();
      std::optional<Matrix4> m = scene.spaces.CameraFrom(db.coordinateSystem, local);
      if (!m) {
        sink_.Warning(rec.Loc(), "displacementbound: unknown coordinate system \"" +
                                     db.coordinateSystem + "\"; using object space");
        m = cameraFromObject;
      }
      info.displacementRadius = db.sphere * MaxStretch(*m);
    }

    primitives::PrimitiveSetup setup;
    setup.cameraFromObject = cameraFromObject;
    setup.uBasis = a.uBasis.matrix;
    setup.vBasis = a.vBasis.matrix;
    setup.uStep = a.uBasis.step;
    setup.vStep = a.vBasis.step;
    setup.flipNormals = FlipsCameraSpaceNormals(a, cameraFromObject);
    setup.textureCoordinates = a.textureCoordinates;
    setup.color = a.color;
    setup.opacity = a.opacity;
    setup.name = a.Identifier();
    setup.orthographic = !perspective_;
    setup.trimCurves = a.trimCurves;
    setup.trimKeepsInside = a.user.String("trimcurve", "sense", "inside") != "outside";
    info.shading.flipNormals = setup.flipNormals;
    std::unique_ptr<primitives::Primitive> prim =
        primitives::CreatePrimitive(rec.Request(), setup, sink_);
    if (!prim) continue;
    ++primitives_;
    Piece piece;
    piece.prim = std::move(prim);
    piece.info = &info;
    // Every primitive starts at bucket 0, whose geometry step culls it or
    // moves it to the bucket where its raster bound starts.
    slots_[0].queue.push_back(std::move(piece));
  }
}

void Renderer::ReportAreaLights() {
  const Scene& scene = scene_;
  std::vector<int> geometry(scene.lights.size(), 0);
  for (const Primitive& rec : scene.primitives) {
    const int index = rec.attributes->areaLight;
    if (index >= 0 && static_cast<size_t>(index) < geometry.size()) ++geometry[static_cast<size_t>(index)];
  }
  for (size_t i = 0; i < scene.lights.size(); ++i) {
    const Light& light = scene.lights[i];
    if (!light.isArea) continue;
    sink_.Warning(light.shader.loc,
                  "AreaLightSource \"" + light.shader.name + "\" (handle " + light.handle +
                      "): shaded as a light placed by its transform (its illuminate position in shader "
                      "space), not integrated over its surface; its " + std::to_string(geometry[i]) +
                      " primitive(s) render as ordinary geometry");
  }
}

void Renderer::BindShaders(const Primitive& rec, RecordInfo& info) {
  const Attributes& a = *rec.attributes;
  PrimitiveShading& ps = info.shading;
  ps.cameraFromObject = rec.cameraFromObject.First();
  ps.scoped = a.scopedSpaces.get();
  ps.attributes = &a;
  auto bind = [&](const ShaderBinding& b, slvm::ShaderType type) -> const slvm::vm::ShaderInstance* {
    std::shared_ptr<const slvm::vm::Shader> s = library_->Find(b.name, b.loc);
    if (!s) return nullptr;
    if (s->program().type != type) {
      report_->Error(b.loc, "shader \"" + b.name + "\" is a " +
                                std::string(slvm::ShaderTypeName(s->program().type)) + " shader, not a " +
                                std::string(slvm::ShaderTypeName(type)) + " shader; it is ignored");
      return nullptr;
    }
    ps.owned.push_back(std::make_unique<slvm::vm::ShaderInstance>(MakeInstance(s, b, *report_)));
    return ps.owned.back().get();
  };
  if (a.surface) {
    ps.surface = bind(*a.surface, slvm::ShaderType::Surface);
  } else {
    ShaderBinding def;  // RI: the renderer's default surface when none is bound
    def.name = "defaultsurface";
    def.cameraFromShader = ps.cameraFromObject;
    def.loc = rec.Loc();
    ps.surface = bind(def, slvm::ShaderType::Surface);
  }
  if (a.displacement) ps.displacement = bind(*a.displacement, slvm::ShaderType::Displacement);
  if (a.atmosphere && ps.surface) ps.atmosphere = bind(*a.atmosphere, slvm::ShaderType::Volume);
  if (ps.surface)
    for (int index : a.lights)
      if (index >= 0 && static_cast<size_t>(index) < lightInstances_.size() && lightInstances_[index])
        ps.lights.push_back(lightInstances_[static_cast<size_t>(index)].get());
  info.runShaders = ps.surface || ps.displacement;
  if (info.runShaders) ps.AddFields(info.fields);
}

bool Renderer::Culled(const Bound3& b) const {
  if (b.IsEmpty() || !std::isfinite(b.min.x + b.min.y + b.min.z + b.max.x + b.max.y + b.max.z))
    return true;
  if (b.max.z < nearClip_ || b.min.z > farClip_) return true;
  Vec3 corners[8];
  for (int c = 0; c < 8; ++c)
    corners[c] = Vec3(c & 1 ? b.max.x : b.min.x, c & 2 ? b.max.y : b.min.y, c & 4 ? b.max.z : b.min.z);
  for (const ClippingPlane& plane : scene_.options.clippingPlanes) {
    bool allOut = true;
    for (const Vec3& p : corners)
      if (glm::dot(p - plane.point, plane.normal) <= 0.0) allOut = false;
    if (allOut) return true;
  }
  // The frustum as four half-spaces in homogeneous raster coordinates.
  int outside[4] = {0, 0, 0, 0};
  for (const Vec3& p : corners) {
    Vec4 h = rasterFromCamera_.TransformHPoint(Vec4(p, 1.0));
    if (h.x - regionX0_ * h.w < 0.0) ++outside[0];
    if (regionX1_ * h.w - h.x < 0.0) ++outside[1];
    if (h.y - regionY0_ * h.w < 0.0) ++outside[2];
    if (regionY1_ * h.w - h.y < 0.0) ++outside[3];
  }
  for (int side = 0; side < 4; ++side)
    if (outside[side] == 8) return true;
  return false;
}

bool Renderer::RasterBound(const Bound3& b, double* x0, double* y0, double* x1, double* y1) const {
  *x0 = *y0 = INFINITY;
  *x1 = *y1 = -INFINITY;
  for (int c = 0; c < 8; ++c) {
    Vec3 p(c & 1 ? b.max.x : b.min.x, c & 2 ? b.max.y : b.min.y, c & 4 ? b.max.z : b.min.z);
    Vec4 h = rasterFromCamera_.TransformHPoint(Vec4(p, 1.0));
    if (!(h.w > 0.0)) return false;
    double x = h.x / h.w, y = h.y / h.w;
    *x0 = std::min(*x0, x);
    *y0 = std::min(*y0, y);
    *x1 = std::max(*x1, x);
    *y1 = std::max(*y1, y);
  }
  return std::isfinite(*x0 + *y0 + *x1 + *y1);
}

BucketRange Renderer::RangeOf(double x0, double y0, double x1, double y1) const {
  BucketRange r;
  if (!(x1 >= x0) || !(y1 >= y0) || bucketsX_ == 0 || bucketsY_ == 0) return r;
  auto clampIndex = [](double v, int n) {
    if (v < 0.0) return -1;
    if (v > n) return n;
    return static_cast<int>(v);
  };
  const double b = bucketSize_;
  r.bx0 = std::max(0, clampIndex(std::floor((x0 - cropX0_ - marginX_) / b), bucketsX_));
  r.by0 = std::max(0, clampIndex(std::floor((y0 - cropY0_ - marginY_) / b), bucketsY_));
  r.bx1 = std::min(bucketsX_ - 1, clampIndex(std::floor((x1 - cropX0_ + marginX_) / b), bucketsX_));
  r.by1 = std::min(bucketsY_ - 1, clampIndex(std::floor((y1 - cropY0_ + marginY_) / b), bucketsY_));
  return r;
}

std::shared_ptr<const RootDensity> Renderer::MeasureRoot(const Piece& piece, bool onScreenOnly, int testRate) {
  auto density = std::make_shared<RootDensity>();
  double extentU = 1.0, extentV = 1.0;
  if (const auto* surface = dynamic_cast<const primitives::ParametricSurface*>(piece.prim.get())) {
    extentU = surface->Range().u1 - surface->Range().u0;
    extentV = surface->Range().v1 - surface->Range().v0;
  }
  piece.prim->Dice(testRate, testRate, GridFields(GridField::P), testGrid_);
  const int row = testRate + 1;
  const size_t n = static_cast<size_t>(testGrid_.VertexCount());
  std::vector<double> rx(n), ry(n);
  std::vector<uint8_t> ok(n);
  for (size_t k = 0; k < n; ++k) {
    Vec3 p(testGrid_.P[k], testGrid_.P[n + k], testGrid_.P[2 * n + k]);
    Vec4 h = rasterFromCamera_.TransformHPoint(Vec4(p, 1.0));
    ok[k] = !perspective_ || p.z > eyeEpsilon_;
    if (ok[k] && h.w != 0.0) {
      rx[k] = h.x / h.w;
      ry[k] = h.y / h.w;
    } else {
      ok[k] = 0;
    }
  }
  // Edges with an end on (or near) the screen set the rate: the parts far
  // off screen are culled piece by piece and need no micropolygons.
  const double slackX = 0.25 * (regionX1_ - regionX0_), slackY = 0.25 * (regionY1_ - regionY0_);
  auto onScreen = [&](size_t a) {
    return rx[a] >= regionX0_ - slackX && rx[a] <= regionX1_ + slackX && ry[a] >= regionY0_ - slackY &&
           ry[a] <= regionY1_ + slackY;
  };
  double longestU = 0.0, longestV = 0.0;
  for (int pass = 0; pass < (onScreenOnly ? 1 : 2) && longestU == 0.0 && longestV == 0.0; ++pass) {
    auto edge = [&](size_t a, size_t b) {
      if (!ok[a] || !ok[b]) return 0.0;
      if (pass == 0 && !onScreen(a) && !onScreen(b)) return 0.0;
      if (onScreenOnly && !(onScreen(a) && onScreen(b))) return 0.0;
      double len = std::hypot(rx[b] - rx[a], ry[b] - ry[a]);
      return std::isfinite(len) ? std::min(len, maxEdge_) : maxEdge_;
    };
    for (int j = 0; j < row; ++j)
      for (int i = 0; i + 1 < row; ++i) {
        longestU = std::max(longestU, edge(j * row + i, j * row + i + 1));
        longestV = std::max(longestV, edge(i * row + j, (i + 1) * row + j));
      }
  }
  const double side = std::sqrt(piece.info->shadingRate);
  const bool binary = piece.info->binaryDice;
  // However small on screen, a curved root gets enough micropolygons to
  // follow its shape (a sub-pixel sphere diced 1 x 1 has no area at all).
  const double turnsU = TestGridTurning(testGrid_, true) / kMaxTurnPerMicropolygon;
  const double turnsV = TestGridTurning(testGrid_, false) / kMaxTurnPerMicropolygon;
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
    ++overBudget_;
  }
  return density;
}

void Renderer::SplitInto(const Piece& piece, primitives::SplitDirection direction, bool keepRoot, int eyeSplits,
                         std::vector<Piece>& out) {
  std::vector<std::unique_ptr<primitives::Primitive>> parts;
  piece.prim->Split(direction, parts);
  ++splits_;
  for (size_t i = parts.size(); i-- > 0;) {
    if (!parts[i]) continue;
    Piece child;
    child.prim = std::move(parts[i]);
    child.info = piece.info;
    child.root = keepRoot ? piece.root : nullptr;
    child.eyeSplits = eyeSplits;
    child.remeasures = piece.remeasures;
    child.budgetShare = piece.budgetShare;
    out.push_back(std::move(child));
  }
}

bool Renderer::Place(Piece& piece, const Bound3& b, int k, BucketRange* range, double* x0, double* y0, double* x1,
                     double* y1) {
  if (!RasterBound(b, x0, y0, x1, y1)) {
    ++culled_;
    return false;
  }
  *range = RangeOf(*x0, *y0, *x1, *y1);
  if (range->Empty()) {
    ++culled_;
    return false;
  }
  const int first = range->by0 * bucketsX_ + range->bx0;
  if (first > k) {
    slots_[first].queue.push_back(std::move(piece));
    return false;
  }
  return true;
}

bool Renderer::ClipAtEye(Piece& piece, BucketRange* range) {
  ++eyeClipped_;
  piece.spansEye = true;
  range->bx0 = 0;
  range->by0 = 0;
  range->bx1 = bucketsX_ - 1;
  range->by1 = bucketsY_ - 1;
  if (!range->Empty()) return true;
  ++culled_;
  return false;
}

bool Renderer::LongStrip(const primitives::Primitive& prim, const BucketRange& range, double nv, bool evenV) const {
  // A hair spanning a few rows of buckets would be held from its first
  // bucket to its last; pieces of about two buckets are held while those
  // are in flight. Not below 8 micropolygons along (per-grid costs).
  return prim.FixedRateU() > 0 && evenV && nv >= 8.0 && !range.Empty() &&
         (range.by1 - range.by0 >= 2 || range.bx1 - range.bx0 >= 2);
}

bool Renderer::UnderDiced(const Piece& piece, double nu, double nv) {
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
    const Vec4 h = rasterFromCamera_.TransformHPoint(Vec4(p, 1.0));
    ok[k] = (!perspective_ || p.z > eyeEpsilon_) && h.w != 0.0;
    rx[k] = ok[k] ? h.x / h.w : 0.0;
    ry[k] = ok[k] ? h.y / h.w : 0.0;
    ok[k] = ok[k] && std::isfinite(rx[k] + ry[k]);
  }
  double most = 0.0;
  const bool fixedU = piece.prim->FixedRateU() > 0;  // a strip: its width is not diced
  auto edge = [&](size_t a, size_t b, double micropolygons) {
    if (!ok[a] || !ok[b] || std::max(rx[a], rx[b]) < regionX0_ || std::min(rx[a], rx[b]) > regionX1_ ||
        std::max(ry[a], ry[b]) < regionY0_ || std::min(ry[a], ry[b]) > regionY1_)
      return;
    most = std::max(most, std::hypot(rx[b] - rx[a], ry[b] - ry[a]) / micropolygons);
  };
  for (int j = 0; j <= t; ++j)
    for (int i = 0; i < t; ++i) {
      if (!fixedU) edge(size_t(j * (t + 1) + i), size_t(j * (t + 1) + i + 1), nu / t);
      edge(size_t(i * (t + 1) + j), size_t((i + 1) * (t + 1) + j), nv / t);
    }
  return most > kUnderDiceFactor * std::sqrt(piece.info->shadingRate) + kUnderDiceSlack;
}

Bound3 Renderer::WidenedBound(const Piece& piece) const {
  Bound3 b = piece.prim->Bound();
  const double r = piece.info->displacementRadius;
  if (r > 0.0 && !b.IsEmpty()) {
    b.min -= Vec3(r);
    b.max += Vec3(r);
  }
  return b;
}

namespace {



}  // namespace

/// An eye-split part as diced: its surface (null when not parametric) and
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

/// Two parts whose sides meet: along u at v = line (or along v at u =
/// line), over [lo, hi] of the other parameter; a's side is the one below.
struct SharedEdge {
  size_t a = 0, b = 0;
  bool alongU = true;
  double lineA = 0.0, lineB = 0.0;  ///< the line on each side: equal but on a closed surface's seam
  double lo = 0.0, hi = 0.0;
};

/// Which of a root's parameter directions close on themselves: a 360-degree
/// sweep, a periodic mesh, a closed NURBS. Read from the test grid of the
/// root (P only): its first and last column (row) coincide.
struct Closure {
  bool u = false, v = false;
  primitives::ParamRange range;
};

Closure ClosureOf(const primitives::ParametricSurface& surface, const Grid& test) {
  Closure c;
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

/// Every pair of parts that share a stretch of edge: per line, the sides
/// ending there and the sides starting there, each sorted, swept together
/// (the parts tile their surface, so this is linear in their number).
/// The power-of-two step (at most `wanted`) that divides [lo, lo + length]
/// into whole steps with lo on a multiple of it; 0 when there is none.
double LatticeStep(double wanted, double lo, double length) {
  double step = std::min(PowerOfTwoBelow(wanted), PowerOfTwoBelow(length));
  while (step > 1e-300 && (std::fmod(length, step) != 0.0 || std::fmod(lo, step) != 0.0)) step *= 0.5;
  return step > 1e-300 ? step : 0.0;
}

/// The lattices of a mesh face's own sides (0: v = v0, 1: v = v1, 2:
/// u = u0, 3: u = u1), per unit stretch of parameter (a whole quad of a
/// subdivision mesh spans two, each the side of a neighbour's sub-face), each
/// chosen from that stretch alone (its points on screen), so that the face
/// across it chooses the same one: every leaf on the side dices it and snaps
/// to it (SnapToLattice), so the two meet without a crack.
struct RootSides {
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

std::vector<SharedEdge> SharedEdges(const std::vector<LeafDice>& dice, const Closure& closure) {
  std::vector<SharedEdge> out;
  for (const bool alongU : {true, false}) {
    struct Side {
      double lo, hi;
      size_t leaf;
      double line;  // the side's own line (a seam's end side is keyed at its start)
    };
    // Across a closed direction the sides ending at its end meet those
    // starting at its start.
    const bool closed = alongU ? closure.v : closure.u;
    const double first = alongU ? closure.range.v0 : closure.range.u0, last = alongU ? closure.range.v1 : closure.range.u1;
    std::map<double, std::pair<std::vector<Side>, std::vector<Side>>> lines;  // line: (ending, starting)
    for (size_t i = 0; i < dice.size(); ++i) {
      if (!dice[i].surface) continue;
      const primitives::ParamRange& r = dice[i].surface->Range();
      const double lo = alongU ? r.u0 : r.v0, hi = alongU ? r.u1 : r.v1;
      const double end = alongU ? r.v1 : r.u1;
      lines[closed && end == last ? first : end].first.push_back({lo, hi, i, end});
      lines[alongU ? r.v0 : r.u0].second.push_back({lo, hi, i, alongU ? r.v0 : r.u0});
    }
    for (auto& [line, sides] : lines) {
      auto byLo = [](const Side& x, const Side& y) { return x.lo < y.lo || (x.lo == y.lo && x.leaf < y.leaf); };
      std::sort(sides.first.begin(), sides.first.end(), byLo);
      std::sort(sides.second.begin(), sides.second.end(), byLo);
      size_t i = 0, j = 0;
      while (i < sides.first.size() && j < sides.second.size()) {
        const Side &x = sides.first[i], &y = sides.second[j];
        const double lo = std::max(x.lo, y.lo), hi = std::min(x.hi, y.hi);
        if (hi > lo && x.leaf != y.leaf) out.push_back({x.leaf, y.leaf, alongU, x.line, y.line, lo, hi});
        if (x.hi < y.hi) ++i;
        else ++j;
      }
    }
  }
  return out;
}

RootSides Renderer::SideLattices(const Closure& closure, double shadingRate) const {
  RootSides sides;
  sides.range = closure.range;
  const Grid& g = testGrid_;
  const size_t n = static_cast<size_t>(g.VertexCount());
  if (g.P.size() < 3 * n || n == 0) return sides;
  auto raster = [&](int i, int j, double* x, double* y) {
    const size_t k = static_cast<size_t>(g.Index(i, j));
    const Vec3 p(g.P[k], g.P[n + k], g.P[2 * n + k]);
    const Vec4 h = rasterFromCamera_.TransformHPoint(Vec4(p, 1.0));
    if ((perspective_ && !(p.z > eyeEpsilon_)) || h.w == 0.0) return false;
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

void Renderer::Plan(Piece root, std::vector<Piece>& stack) {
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
  if (const auto* surface = dynamic_cast<const primitives::ParametricSurface*>(root.prim.get())) {
    root.prim->Dice(kTestRate, kTestRate, GridFields(GridField::P), testGrid_);
    closure = ClosureOf(*surface, testGrid_);
    if (root.meshFace) {
      // kTestRate points per unit of parameter along each side.
      const primitives::ParamRange& r = surface->Range();
      const int nu = kTestRate * std::max(1, static_cast<int>(std::lround(r.u1 - r.u0)));
      const int nv = kTestRate * std::max(1, static_cast<int>(std::lround(r.v1 - r.v0)));
      if (nu <= 4 * kTestRate && nv <= 4 * kTestRate) {
        root.prim->Dice(nu, nv, GridFields(GridField::P), testGrid_);
        sides = SideLattices(closure, root.info->shadingRate);
      }
    }
  }
  const bool binary = root.info->binaryDice;
  auto count = [binary](double raw) {
    const double c = std::max(1.0, std::ceil(raw - 1e-9));
    return binary ? PowerOfTwoAtLeast(c) : c;
  };
  level.push_back(std::move(root));
  int splitsLeft = kEyeSplitBudget;
  while (!level.empty()) {
    for (Piece& p : level) {
      const Bound3 b = WidenedBound(p);
      if (Culled(b)) {
        ++culled_;
        continue;
      }
      const bool spans = SpansEye(b);
      if (spans && p.eyeSplits < kEyeSplitLimit && splitsLeft > 0) {
        --splitsLeft;
        ++eyeSplits_;
        SplitInto(p, primitives::SplitDirection::Auto, false, p.eyeSplits + 1, next);
        continue;
      }
      std::shared_ptr<const RootDensity> d = spans ? MeasureRoot(p, true) : nullptr;
      if (!d) d = MeasureRoot(p, false, p.eyeSplits > 0 || leaves.size() + level.size() > 1 ? kPieceTestRate : kTestRate);
      const auto* surface = dynamic_cast<const primitives::ParametricSurface*>(p.prim.get());
      if (!spans && surface && leaves.size() + level.size() + next.size() < kPlanPieces) {
        const primitives::ParamRange& r = surface->Range();
        const double nu = count(d->rawU * (r.u1 - r.u0)), nv = count(d->rawV * (r.v1 - r.v0));
        if (nu * nv > gridSize_ && std::max(nu, nv) >= 2.0) {
          const size_t first = next.size();
          SplitInto(p, nu >= nv ? primitives::SplitDirection::U : primitives::SplitDirection::V, false,
                    p.eyeSplits, next);
          if (sides.Allow(next, first)) continue;
          // A cut off its sides' lattices would leave a neighbour's vertex
          // out: the piece stays whole, larger than a grid.
          next.resize(first);
        }
      }
      if (spans) p.eyeSplits = kEyeSplitLimit;  // diced across the plane, clipped
      p.root = nullptr;
      spanning.push_back(spans);
      measured.push_back(std::move(d));
      leaves.push_back(std::move(p));
    }
    level.swap(next);
    next.clear();
  }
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
  const double budget = leaves.empty() ? 0.0 : MicropolygonBudget(leaves.front());
  if (total > budget) {
    const double f = std::sqrt(budget / total);
    for (LeafDice& l : dice) {
      l.du *= f;
      l.dv *= f;
    }
    ++overBudget_;
  }
  // Where two leaves share an edge both dice, among their vertices along it,
  // one lattice of that edge: a power-of-two step at least kLatticeSpacing
  // micropolygons of the coarser of the two, dividing the shared stretch.
  // Each fills the gaps between lattice points at its own rate and, once
  // displaced, moves the vertices in between onto the straight line between
  // the lattice vertices on either side (SnapToLattice): the lattice
  // vertices are the same parameters, so the same points on both sides, and
  // the two edges become one polyline whatever each leaf's count.
  const std::vector<SharedEdge> edges = SharedEdges(dice, closure);
  std::vector<std::vector<LatticeSnap>> snapsOf(leaves.size());
  for (const SharedEdge& e : edges) {
    const double da = e.alongU ? dice[e.a].du : dice[e.a].dv, db = e.alongU ? dice[e.b].du : dice[e.b].dv;
    const double length = e.hi - e.lo;
    double step = PowerOfTwoBelow(kLatticeSpacing / std::max(std::min(da, db), 1e-300));
    // Exactly divides the stretch, whose ends are on the lattice.
    step = LatticeStep(step, e.lo, length);
    if (!(step > 0.0)) continue;
    snapsOf[e.a].push_back({e.alongU, e.lineA, e.lo, e.hi, step});
    snapsOf[e.b].push_back({e.alongU, e.lineB, e.lo, e.hi, step});
  }
  for (size_t i = 0; i < leaves.size(); ++i)
    if (dice[i].surface) sides.AddSnaps(dice[i].surface->Range(), snapsOf[i]);
  total = 0.0;
  for (const LeafDice& l : dice) total += l.Micropolygons();
  for (size_t i = leaves.size(); i-- > 0;) {
    Piece& leaf = leaves[i];
    const double share = dice[i].surface && total > 0.0 ? dice[i].Micropolygons() / total : 1.0;
    if (!dice[i].surface) {
      // Not parametric: diced as a root of its own.
      auto density = std::make_shared<RootDensity>(*measured[i]);
      leaf.root = std::move(density);
      leaf.budgetShare *= share;
      stack.push_back(std::move(leaf));
      continue;
    }
    const primitives::ParamRange& r = dice[i].surface->Range();
    auto plan = std::make_shared<LeafPlan>();
    auto lattice = std::make_shared<primitives::ParametricSurface::Lattice>();
    for (const bool alongU : {true, false}) {
      std::vector<double> points{alongU ? r.u0 : r.v0, alongU ? r.u1 : r.v1};
      for (const LatticeSnap& s : snapsOf[i]) {
        if (s.alongU != alongU) continue;
        const double m = std::round((s.hi - s.lo) / s.step);
        for (double j = 0; j <= m; ++j) points.push_back(j < m ? s.lo + j * s.step : s.hi);
      }
      std::sort(points.begin(), points.end());
      points.erase(std::unique(points.begin(), points.end()), points.end());
      // Each gap at the leaf's own density (binary: power-of-two counts of
      // power-of-two gaps, an even lattice).
      const double density = alongU ? dice[i].du : dice[i].dv;
      std::vector<double>& out = alongU ? lattice->u : lattice->v;
      for (size_t g = 0; g + 1 < points.size(); ++g) {
        const double p = points[g], q = points[g + 1];
        const int parts = static_cast<int>(std::min(count(density * (q - p)), kMaxRootRate));
        for (int k = 0; k < parts; ++k) {
          const double f = double(k) / parts;
          out.push_back((1.0 - f) * p + f * q);
        }
      }
      out.push_back(points.back());
    }
    plan->snaps = std::move(snapsOf[i]);
    auto* surface = dynamic_cast<primitives::ParametricSurface*>(leaf.prim.get());
    surface->SetLattice(lattice);
    plan->lattice = std::move(lattice);
    leaf.plan = std::move(plan);
    leaf.budgetShare *= share;
    stack.push_back(std::move(leaf));
  }
}

void Renderer::Process(Piece piece, int k, std::vector<Piece>& stack) {
  const Bound3 b = WidenedBound(piece);
  if (Culled(b)) {
    ++culled_;
    return;
  }
  auto split = [&](primitives::SplitDirection direction, bool keepRoot, int eyeSplits) {
    SplitInto(piece, direction, keepRoot, eyeSplits, stack);
  };
  // An aggregate (polygon mesh, concave polygon) measures all its faces at
  // once, so that they share one dice density and edges between faces dice
  // alike; any other root measures itself. A diceable piece spanning the eye
  // plane is eye-split first (its own parts become roots), whatever density
  // it came with: an aggregate's faces that span it are measured there.
  const bool aggregate = !piece.prim->Diceable();
  const bool spansEye = SpansEye(b);
  int fixedNu = 0, fixedNv = 0;
  if (!aggregate && piece.prim->FixedDice(&fixedNu, &fixedNv)) {
    ProcessFixed(std::move(piece), b, spansEye, fixedNu, fixedNv, k);
    return;
  }
  // The parts of an aggregate that shares no edges (curves, points) are
  // measured each on its own, as roots.
  const bool sharedDensity = !aggregate || piece.prim->PartsShareDensity();
  // A parametric root (or a face spanning the eye plane) is planned: split
  // into leaves each measured on its own (Plan).
  const bool parametric = dynamic_cast<const primitives::ParametricSurface*>(piece.prim.get()) != nullptr;
  if (!aggregate && !piece.plan &&
      ((spansEye && piece.eyeSplits < kEyeSplitLimit) ||
       (!piece.root && parametric && piece.prim->FixedRateU() == 0))) {
    Plan(std::move(piece), stack);
    return;
  }
  if (!piece.root && !piece.plan && sharedDensity && !aggregate) {
    {
      // A part left spanning the eye plane is measured on its edges well on
      // screen: those reaching towards the eye plane project without bound.
      if (spansEye) piece.root = MeasureRoot(piece, true);
      if (!piece.root) piece.root = MeasureRoot(piece);
    }
  }
  BucketRange range;
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
  if (!spansEye && !Place(piece, b, k, &range, &x0, &y0, &x1, &y1)) return;
  if (piece.plan) {
    // A leaf of Plan: diced at its lattice, whole.
    if (spansEye && !ClipAtEye(piece, &range)) return;
    const int nu = static_cast<int>(piece.plan->lattice->u.size()) - 1;
    const int nv = static_cast<int>(piece.plan->lattice->v.size()) - 1;
    MakeReady(std::move(piece), nu, nv, range, b, x0, y0, x1, y1, k);
    return;
  }
  if (aggregate) {
    // Its parts (a mesh's faces) are planned each on its own; they share
    // its budget.
    const size_t first = stack.size();
    split(primitives::SplitDirection::Auto, false, piece.eyeSplits);
    for (size_t i = first; i < stack.size(); ++i) {
      stack[i].budgetShare = piece.budgetShare / double(stack.size() - first);
      stack[i].meshFace = true;
    }
    return;
  }
  double extentU = 1.0, extentV = 1.0;
  const auto* surface = dynamic_cast<const primitives::ParametricSurface*>(piece.prim.get());
  if (surface) {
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
  // Of two exact directions, cut the larger rate.
  auto exactSplit = [&] {
    const bool alongU = evenU && (!evenV || nuExact >= nvExact);
    split(alongU ? primitives::SplitDirection::U : primitives::SplitDirection::V, true, piece.eyeSplits);
  };
  if (spansEye) {
    // Still spanning after kEyeSplitLimit halvings (a surface through the
    // eye point): diced whole, and only its micropolygons in front kept.
    // Its projection has no bound: every bucket from here on may see it.
    if (!ClipAtEye(piece, &range)) return;
  }
  if (nuExact * nvExact > gridSize_ && (evenU || evenV)) {
    exactSplit();
    return;
  }
  if (LongStrip(*piece.prim, range, nvExact, evenV)) {
    split(primitives::SplitDirection::V, true, piece.eyeSplits);
    return;
  }
  if (!spansEye && piece.remeasures < kRemeasureLimit && UnderDiced(piece, nuExact, nvExact)) {
    // Its parts become roots of their own, measured again (they may crack
    // against each other: only such pathological surfaces are cut this way).
    const size_t first = stack.size();
    split(primitives::SplitDirection::Auto, false, piece.eyeSplits);
    for (size_t i = first; i < stack.size(); ++i) {
      ++stack[i].remeasures;
      stack[i].budgetShare = piece.budgetShare / double(stack.size() - first);
    }
    ++remeasured_;
    return;
  }
  MakeReady(std::move(piece), static_cast<int>(nuExact), static_cast<int>(nvExact), range, b, x0, y0, x1, y1, k);
}

void Renderer::ProcessFixed(Piece piece, const Bound3& b, bool spansEye, int nu, int nv, int k) {
  BucketRange range;
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
  if (!spansEye) {
    if (!Place(piece, b, k, &range, &x0, &y0, &x1, &y1)) return;
  } else {
    // Diced whole; what lies behind the eye is left out (DiceShade).
    if (!ClipAtEye(piece, &range)) return;
  }
  MakeReady(std::move(piece), nu, nv, range, b, x0, y0, x1, y1, k);
}

void Renderer::MakeReady(Piece piece, int nu, int nv, const BucketRange& range, const Bound3& b, double x0,
                         double y0, double x1, double y1, int k) {
  ReadyPiece ready;
  ready.id = nextJob_++;
  ready.nu = nu;
  ready.nv = nv;
  ready.range = range;
  ready.occludable = !piece.spansEye;
  if (ready.occludable) {
    // Widened by more than the rounding of float projection and depth
    // interpolation, so that the grid's samples lie inside for certain.
    auto pad = [](double v) { return 1e-3 + 1e-5 * std::fabs(v); };
    ready.x0 = static_cast<float>(x0 - pad(x0));
    ready.y0 = static_cast<float>(y0 - pad(y0));
    ready.x1 = static_cast<float>(x1 + pad(x1));
    ready.y1 = static_cast<float>(y1 + pad(y1));
    ready.zmin = static_cast<float>(b.min.z - (1e-6 + 1e-5 * std::fabs(b.min.z)));
  }
  // Bucket k waits for this geometry step; the later buckets of the range
  // wait for the piece itself. Buckets before k have passed their geometry
  // step: never reach back to them.
  for (int by = range.by0; by <= range.by1; ++by)
    for (int bx = range.bx0; bx <= range.bx1; ++bx)
      if (by * bucketsX_ + bx > k) ++slots_[by * bucketsX_ + bx].pending;
  ready.piece = std::move(piece);
  std::lock_guard<std::mutex> lock(slots_[k].mutex);
  slots_[k].ready.push_back(std::move(ready));
}

ShadedPiece Renderer::DiceShade(ReadyPiece& ready) {
  ShadedPiece out;
  Piece& piece = ready.piece;
  const uint64_t id = ready.id;
  const int nu = ready.nu, nv = ready.nv;
  if (!failed_.load()) {
    std::shared_ptr<hider::ShadedGridStorage> storage;
    try {
      Grid& grid = grids_.local();
      Clock::time_point t0 = Clock::now();
      piece.prim->Dice(nu, nv, piece.info->fields, grid);
      AddTime(diceNs_, t0);
      ++gridCount_;
      // A points grid counts its points (one disk each).
      micropolygons_ += grid.points ? static_cast<uint64_t>(grid.VertexCount())
                                    : static_cast<uint64_t>(nu) * static_cast<uint64_t>(nv);
      Clock::time_point t1 = Clock::now();
      if (piece.info->oneSided && AllBackfacing(grid, perspective_)) {
        ++culled_;
      } else {
        storage = std::make_shared<hider::ShadedGridStorage>();
        GridShader* shader = nullptr;
        if (piece.info->runShaders) {
          std::unique_ptr<GridShader>& local = gridShaders_.local();
          if (!local) {
            local = std::make_unique<GridShader>(scene_, *report_, textures_.get());
            if (settings_.profile) local->SetProfile(&profiles_.local());
          }
          shader = local.get();
          if (shader->Shade(grid, piece.info->shading, perspective_, piece.info->displacementRadius)) {
            ++violations_;
            firstViolation_.Note(id, piece.info->record->Loc());
          }
        }
        if (piece.plan) SnapToLattice(grid, *piece.plan);
        if (settings_.onGrid) {
          std::lock_guard<std::mutex> lock(blockMutex_);
          settings_.onGrid(grid);
        }
        float x0, y0, x1, y1;
        ProjectGrid(grid, rasterFromCamera_, *storage, &x0, &y0, &x1, &y1);
        if (piece.spansEye) FrontRasterBound(grid, *storage, eyeEpsilon_, &x0, &y0, &x1, &y1);
        if (shader && piece.info->shading.surface) shader->CopyColors(*storage);
        else ShadeFallback(grid, piece.info->surface, perspective_, *storage);
        if (!frame_.Options().aovs.empty())
          GatherAovs(frame_.Options().aovs, grid, shader, piece.info->shading, perspective_, *storage);
        shadedPoints_ += static_cast<uint64_t>(grid.VertexCount());
        storage->matte = piece.info->matte;
        storage->interpolation = piece.info->interpolation;
        if (grid.points) {
          // Disks behind the eye or with a non-finite value cover nothing.
          const uint64_t bad = DropPoints(grid, eyeEpsilon_, perspective_, *storage);
          if (bad) {
            nonFinitePoints_ += bad;
            nonFiniteMicropolygons_ += bad;
            firstNonFinite_.Note(id, piece.info->record->Loc());
          }
          out.actual = RangeOf(x0, y0, x1, y1);
          out.grids.push_back(Held(std::move(storage)));
          AddTime(shadeNs_, t1);
          piece.prim.reset();
          return out;
        }
        out.actual = RangeOf(x0, y0, x1, y1);
        if (!piece.spansEye) {
          measuredMicropolygons_ += static_cast<uint64_t>(nu) * static_cast<uint64_t>(nv);
          calledFor1024_ += static_cast<uint64_t>(1024.0 * RasterArea(*storage) / piece.info->shadingRate);
        }
        DroppedMicropolygons dropped;
        if (piece.info->oneSided) DropBackfacing(grid, perspective_, dropped);
        if (piece.spansEye) DropBehindEye(grid, eyeEpsilon_, dropped);
        const uint64_t droppedBefore = dropped.count;
        if (const uint64_t bad = DropNonFinite(*storage, dropped)) {
          nonFinitePoints_ += bad;
          nonFiniteMicropolygons_ += dropped.count - droppedBefore;
          firstNonFinite_.Note(id, piece.info->record->Loc());
        }
        if (dropped.count > 0) {
          for (auto& part : KeptRuns(*storage, dropped)) out.grids.push_back(Held(std::move(part)));
        } else {
          out.grids.push_back(Held(std::move(storage)));
        }
      }
      AddTime(shadeNs_, t1);
    } catch (...) {
      Fail();
      out = ShadedPiece();
    }
  }
  piece.prim.reset();
  return out;
}

void Renderer::Attach(uint64_t id, const ShadedPiece& shaded, const BucketRange& range, int k) {
  for (int by = range.by0; by <= range.by1; ++by)
    for (int bx = range.bx0; bx <= range.bx1; ++bx) {
      const int b = by * bucketsX_ + bx;
      if (b <= k) continue;
      if (!shaded.grids.empty() && shaded.actual.Contains(bx, by)) {
        std::lock_guard<std::mutex> lock(slots_[b].mutex);
        for (const auto& grid : shaded.grids) slots_[b].grids.emplace_back(id, grid);
      }
      Release(b);
    }
}

std::shared_ptr<const hider::ShadedGridStorage> Renderer::Held(std::shared_ptr<const hider::ShadedGridStorage> grid) {
  // A points grid holds one disk per vertex.
  const int64_t n = grid->radius.empty() ? static_cast<int64_t>(grid->nu) * grid->nv
                                         : static_cast<int64_t>(grid->x.size());
  const int64_t now = held_ += n;
  int64_t peak = peakHeld_.load();
  while (now > peak && !peakHeld_.compare_exchange_weak(peak, now)) {
  }
  const hider::ShadedGridStorage* raw = grid.get();
  // Aliasing owner: the count drops when the last bucket lets the grid go.
  return std::shared_ptr<const hider::ShadedGridStorage>(
      raw, [this, n, owner = std::move(grid)](const hider::ShadedGridStorage*) mutable {
        held_ -= n;
        owner.reset();
      });
}

int Renderer::NextInRange(const BucketRange& r, int k) const {
  if (r.Empty()) return -1;
  const int bx = k % bucketsX_, by = k / bucketsX_;
  if (by < r.by0) return r.by0 * bucketsX_ + r.bx0;
  if (by > r.by1) return -1;
  if (bx < r.bx0) return by * bucketsX_ + r.bx0;
  if (bx < r.bx1) return k + 1;
  return by < r.by1 ? (by + 1) * bucketsX_ + r.bx0 : -1;
}

void Renderer::Defer(ReadyPiece& ready, int k) {
  const int next = NextInRange(ready.range, k);
  if (next < 0) {
    ++occluded_;
    ready.piece.prim.reset();
    return;
  }
  // Bucket `next` counts this piece in its pending count: it cannot have
  // been hidden yet, and is released once the piece is in its list.
  {
    std::lock_guard<std::mutex> lock(slots_[next].mutex);
    slots_[next].ready.push_back(std::move(ready));
  }
  Release(next);
}

void Renderer::Release(int k) {
  if (--slots_[k].pending == 0) tasks_.run([this, k] { Hide(k); });
}

void Renderer::Fail() {
  std::lock_guard<std::mutex> lock(failureMutex_);
  if (!failure_) failure_ = std::current_exception();
  failed_ = true;
}

void Renderer::Hide(int k) {
  Clock::time_point t0 = Clock::now();
  int64_t shadingNs = 0;  // spent dicing and shading here: counted as dice and shade time
  BucketSlot& slot = slots_[k];
  const int bx = k % bucketsX_, by = k / bucketsX_;
  std::vector<std::pair<uint64_t, std::shared_ptr<const hider::ShadedGridStorage>>> grids;
  std::vector<ReadyPiece> ready;
  {
    std::lock_guard<std::mutex> lock(slot.mutex);
    grids.swap(slot.grids);
    ready.swap(slot.ready);
  }
  hider::Bucket* bucket = nullptr;
  if (!failed_.load()) {
    try {
      // First the grids shaded by earlier buckets, in job order.
      std::stable_sort(grids.begin(), grids.end(),
                       [](const auto& a, const auto& b) { return a.first < b.first; });
      std::unique_ptr<hider::Bucket>& local = buckets_.local();
      if (!local) local = std::make_unique<hider::Bucket>(frame_);
      bucket = local.get();
      bucket->Reset(bx, by);
      for (const auto& g : grids) bucket->Insert(g.second->View());
    } catch (...) {
      Fail();
      bucket = nullptr;
    }
  }
  grids.clear();
  // Then the pieces waiting here, nearest first (job order on equal depth,
  // whatever order they arrived in): each is diced and shaded unless what
  // the bucket already holds hides it.
  std::sort(ready.begin(), ready.end(), [](const ReadyPiece& a, const ReadyPiece& b) {
    return a.zmin < b.zmin || (a.zmin == b.zmin && a.id < b.id);
  });
  for (ReadyPiece& r : ready) {
    if (bucket && settings_.occlusionCulling && r.occludable && !failed_.load() &&
        bucket->Occluded(r.x0, r.y0, r.x1, r.y1, r.zmin)) {
      Defer(r, k);
      continue;
    }
    Clock::time_point ts = Clock::now();
    ShadedPiece shaded = bucket ? DiceShade(r) : ShadedPiece();
    shadingNs += std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - ts).count();
    r.piece.prim.reset();
    if (bucket && !shaded.grids.empty() && r.range.Contains(bx, by) && shaded.actual.Contains(bx, by)) {
      try {
        for (const auto& grid : shaded.grids) bucket->Insert(grid->View());
      } catch (...) {
        Fail();
        bucket = nullptr;
      }
    }
    Attach(r.id, shaded, r.range, k);
  }
  ready.clear();
  if (bucket && !failed_.load()) {
    try {
      hider::PixelBlock block;
      bucket->Resolve(block);
      hider_.DeliverBlock(block);
      if (settings_.onBlock) {
        std::lock_guard<std::mutex> lock(blockMutex_);
        settings_.onBlock(block);
      }
      ++delivered_;
    } catch (...) {
      Fail();
    }
  }
  hideNs_ -= shadingNs;
  AddTime(hideNs_, t0);
  std::lock_guard<std::mutex> lock(schedule_);
  slot.hidden = true;
  const int total = bucketsX_ * bucketsY_;
  while (lowestUnhidden_ < total && slots_[lowestUnhidden_].hidden) ++lowestUnhidden_;
  if (settings_.progress) {
    int done = static_cast<int>(delivered_.load());
    int percent = total > 0 ? done * 100 / total : 100;
    // A terminal's line is redrawn at each percent; a file or a pipe gets a
    // line at each tenth (a log would hold hundreds of carriage returns).
    const bool terminal = isatty(STDERR_FILENO);
    const int step = terminal ? percent : percent / 10 * 10;
    if (step != lastProgress_ && (terminal || step > 0)) {
      lastProgress_ = step;
      if (terminal) {
        std::fprintf(stderr, "\rreyes: %d/%d buckets (%d%%)", done, total, percent);
        if (done == total) std::fprintf(stderr, "\n");
      } else {
        std::fprintf(stderr, "reyes: %d%% (%d/%d buckets)\n", step, done, total);
      }
      std::fflush(stderr);
    }
  }
  StartGeometryLocked();
}

void Renderer::StartGeometryLocked() {
  const int total = bucketsX_ * bucketsY_;
  if (geometryRunning_ || nextGeometry_ >= total || failed_.load()) return;
  if (settings_.cancel && settings_.cancel->load()) {
    cancelled_ = true;
    return;
  }
  if (nextGeometry_ >= lowestUnhidden_ + window_) return;
  geometryRunning_ = true;
  const int k = nextGeometry_;
  tasks_.run([this, k] { Geometry(k); });
}

void Renderer::Geometry(int k) {
  Clock::time_point t0 = Clock::now();
  std::vector<Piece> stack;
  std::vector<Piece> queue;
  queue.swap(slots_[k].queue);
  for (size_t i = queue.size(); i-- > 0;) stack.push_back(std::move(queue[i]));
  queue.clear();
  try {
    while (!stack.empty() && !failed_.load()) {
      Piece piece = std::move(stack.back());
      stack.pop_back();
      Process(std::move(piece), k, stack);
    }
  } catch (...) {
    Fail();
  }
  AddTime(boundNs_, t0);
  Release(k);
  std::lock_guard<std::mutex> lock(schedule_);
  geometryRunning_ = false;
  nextGeometry_ = k + 1;
  StartGeometryLocked();
}

bool Renderer::Run(RenderStats* stats) {
  Clock::time_point start = Clock::now();
  Prepare();
  {
    std::lock_guard<std::mutex> lock(schedule_);
    StartGeometryLocked();
  }
  tasks_.wait();
  const int total = bucketsX_ * bucketsY_;
  bool ok = true;
  if (failure_) {
    ok = false;
    hider_.Abort();
    try {
      std::rethrow_exception(failure_);
    } catch (const std::exception& e) {
      sink_.Error(scene_.worldBegin, std::string("render failed: ") + e.what());
    } catch (...) {
      sink_.Error(scene_.worldBegin, "render failed");
    }
  } else {
    try {
      hider_.Close();
    } catch (const std::exception& e) {
      sink_.Error(scene_.worldBegin, std::string("cannot write the image: ") + e.what());
      ok = false;
    }
    if (static_cast<int>(delivered_.load()) < total) {
      cancelled_ = true;
      if (settings_.progress && isatty(STDERR_FILENO)) std::fprintf(stderr, "\n");
      sink_.Warning(scene_.worldBegin, "render interrupted: " + std::to_string(delivered_.load()) +
                                           " of " + std::to_string(total) +
                                           " buckets finished; the rest of the image is empty");
    }
  }
  // Reported once per render, at the first primitive (in job order) concerned.
  if (violations_ > 0)
    sink_.Warning(firstViolation_.Loc(),
                  std::to_string(violations_.load()) +
                      " grids were displaced beyond their displacement bound (Attribute \"displacementbound\"; the first "
                      "from this "
                      "primitive); parts of them may be missing from buckets they were not bound to");
  if (nonFinitePoints_ > 0)
    sink_.Warning(firstNonFinite_.Loc(),
                  std::to_string(nonFinitePoints_.load()) +
                      " shaded points had a NaN or infinite colour, opacity or position (the first on this "
                      "primitive); the " +
                      std::to_string(nonFiniteMicropolygons_.load()) +
                      " micropolygons touching them were left out of the image");
  if (settings_.profile) {
    // Merged by shader name and code (not by thread), so the counts do not
    // depend on which thread shaded which grid.
    for (const slvm::vm::Profile& p : profiles_) settings_.profile->Merge(p);
  }
  if (stats) {
    stats->primitives = primitives_;
    stats->splits = splits_;
    stats->eyeSplits = eyeSplits_;
    stats->eyeClipped = eyeClipped_;
    stats->remeasured = remeasured_;
    stats->overBudget = overBudget_;
    stats->areaMicropolygons = measuredMicropolygons_;
    stats->calledForMicropolygons = double(calledFor1024_.load()) / 1024.0;
    stats->culled = culled_;
    stats->grids = gridCount_;
    stats->micropolygons = micropolygons_;
    stats->shadedPoints = shadedPoints_;
    stats->peakHeldMicropolygons = static_cast<uint64_t>(peakHeld_.load());
    stats->occluded = occluded_;
    stats->displacementViolations = violations_;
    stats->nonFinitePoints = nonFinitePoints_;
    stats->nonFiniteMicropolygons = nonFiniteMicropolygons_;
    stats->buckets = delivered_;
    stats->bucketsTotal = static_cast<uint64_t>(total);
    stats->boundSeconds = boundNs_.load() * 1e-9;
    stats->diceSeconds = diceNs_.load() * 1e-9;
    stats->shadeSeconds = shadeNs_.load() * 1e-9;
    stats->hideSeconds = hideNs_.load() * 1e-9;
    stats->wallSeconds = std::chrono::duration<double>(Clock::now() - start).count();
    struct rusage usage {};
    if (getrusage(RUSAGE_SELF, &usage) == 0) stats->peakRssKb = usage.ru_maxrss;
    stats->cancelled = cancelled_;
  }
  return ok;
}

}  // namespace

bool RenderScene(const Scene& scene, const RenderSettings& settings, rib::DiagnosticSink& sink,
                 RenderStats* stats) {
  const Options& o = scene.options;
  hider::FrameOptions frameOptions = ToFrameOptions(o);
  auto library = std::make_unique<ShaderLibrary>(o, sink);
  std::vector<Display> displays;
  std::vector<std::string> modes;  // per display: the mode for the hider, "" = refused
  if (settings.writeDisplays) {
    displays = o.displays;
    if (displays.empty()) {
      Display d;
      d.name = settings.defaultDisplay;
      d.type = "openexr";
      d.mode = "rgba";
      d.loc = scene.worldBegin;
      displays.push_back(d);
    }
    // The AOVs of every display, typed (aov.h) before the frame is laid out.
    std::vector<const ShaderBinding*> bound;  // one binding per shader name, found on first need
    auto outputType = [&](const std::string& name) -> std::string {
      if (bound.empty()) {
        std::set<std::string> names;
        for (const Primitive& rec : scene.primitives) {
          const Attributes& a = *rec.attributes;
          for (const ShaderBinding* b : {a.surface.get(), a.atmosphere.get(), a.displacement.get()})
            if (b && names.insert(b->name).second) bound.push_back(b);
        }
      }
      for (const ShaderBinding* b : bound) {
        std::shared_ptr<const slvm::vm::Shader> s = library->Find(b->name, b->loc);
        if (!s) continue;
        const slvm::Program& prog = s->program();
        const int idx = prog.FindParameter(name);
        if (idx < 0) continue;
        const slvm::Register& reg = prog.registers[static_cast<size_t>(prog.parameters[static_cast<size_t>(idx)].reg)];
        if (reg.output) return AovTypeName(static_cast<int>(reg.type.base), reg.type.arrayLen);
      }
      return "";
    };
    for (const Display& d : displays) {
      std::vector<hider::AovChannel> aovs = frameOptions.aovs;
      try {
        modes.push_back(ResolveDisplayMode(d, o, outputType, &aovs));
        frameOptions.aovs = std::move(aovs);
      } catch (const std::exception& e) {
        modes.emplace_back();
        sink.Error(d.loc.file ? d.loc : scene.worldBegin,
                   "Display \"" + d.name + "\": " + e.what() + "; this display is skipped");
      }
    }
  }
  std::unique_ptr<hider::Frame> frame;
  try {
    frame = std::make_unique<hider::Frame>(frameOptions);
  } catch (const std::exception& e) {
    sink.Error(scene.worldBegin, std::string("cannot render: ") + e.what());
    return false;
  }
  std::vector<hider::DisplaySpec> specs;
  if (settings.writeDisplays) {
    for (size_t i = 0; i < displays.size(); ++i) {
      const Display& d = displays[i];
      if (modes[i].empty()) continue;
      hider::DisplaySpec spec = ToDisplaySpec(d, o);
      spec.mode = modes[i];
      SetDepthMapMatrices(scene.spaces, &spec);
      try {
        hider::CreateDisplay(spec);
        hider::SelectChannels(*frame, spec.mode);
        specs.push_back(spec);
      } catch (const std::exception& e) {
        sink.Error(d.loc.file ? d.loc : scene.worldBegin,
                   "Display \"" + d.name + "\": " + e.what() + "; this display is skipped");
      }
    }
    if (specs.empty()) return false;
  }
  try {
    hider::Hider hider(frameOptions, specs);
    hider.Open();
    Renderer renderer(scene, settings, sink, hider, std::move(library));
    return renderer.Run(stats);
  } catch (const std::exception& e) {
    sink.Error(scene.worldBegin, std::string("cannot render: ") + e.what());
    return false;
  }
}

std::string FormatRenderStats(const RenderStats& s) {
  char buffer[2048];
  std::snprintf(buffer, sizeof buffer,
                "  primitives               %llu\n"
                "  splits                   %llu (eye splits %llu)\n"
                "  culled                   %llu\n"
                "  occlusion culled         %llu (pieces hidden behind opaque depth, never diced)\n"
                "  diced across eye plane   %llu (only what lies in front of the eye kept)\n"
                "  measured again           %llu (pieces far coarser on screen than the shading rate)\n"
                "  over budget              %llu (roots diced coarser to stay within %g screens of micropolygons)\n"
                "  grids                    %llu\n"
                "  micropolygons            %llu (at most %llu held at once, in buckets in flight)\n"
                "  dicing ratio             %.3f (micropolygons per raster area / ShadingRate, grids in front)\n"
                "  shaded points            %llu\n"
                "  displacement violations  %llu\n"
                "  non-finite shaded points %llu (micropolygons left out %llu)\n"
                "  buckets                  %llu of %llu%s\n"
                "  time bound/split         %.3f s (serial)\n"
                "  time dice                %.3f s (summed over threads)\n"
                "  time shade               %.3f s (summed over threads)\n"
                "  time hide                %.3f s (summed over threads)\n"
                "  time total               %.3f s\n"
                "  peak memory              %.1f MB\n",
                static_cast<unsigned long long>(s.primitives), static_cast<unsigned long long>(s.splits),
                static_cast<unsigned long long>(s.eyeSplits), static_cast<unsigned long long>(s.culled),
                static_cast<unsigned long long>(s.occluded),
                static_cast<unsigned long long>(s.eyeClipped), static_cast<unsigned long long>(s.remeasured),
                static_cast<unsigned long long>(s.overBudget), kBudgetScreens,
                static_cast<unsigned long long>(s.grids),
                static_cast<unsigned long long>(s.micropolygons),
                static_cast<unsigned long long>(s.peakHeldMicropolygons), s.DicingRatio(),
                static_cast<unsigned long long>(s.shadedPoints),
                static_cast<unsigned long long>(s.displacementViolations),
                static_cast<unsigned long long>(s.nonFinitePoints),
                static_cast<unsigned long long>(s.nonFiniteMicropolygons),
                static_cast<unsigned long long>(s.buckets),
                static_cast<unsigned long long>(s.bucketsTotal), s.cancelled ? " (interrupted)" : "",
                s.boundSeconds, s.diceSeconds, s.shadeSeconds, s.hideSeconds, s.wallSeconds,
                s.peakRssKb / 1024.0);
  return buffer;
}

}  // namespace reyes
