#pragma once
// What the pipeline's stages hand each other: the per-primitive record, a
// piece of a primitive on its way to be split or diced, and the dicing plan
// of a leaf (reyes/pipeline/dicing.h).

#include <algorithm>
#include <array>
#include <memory>
#include <vector>

#include "hider/shaded_grid.h"
#include "primitives/parametric.h"
#include "primitives/primitive.h"
#include "reyes/core/grid.h"
#include "reyes/pipeline/shade.h"
#include "reyes/pipeline/shading.h"
#include "reyes/scene.h"

namespace reyes {

/// What the pipeline keeps per scene primitive.
struct RecordInfo {
  const Primitive* record = nullptr;
  double displacementRadius = 0.0;  ///< camera-space widening of every bound
  double shadingRate = 1.0;
  bool matte = false;
  bool oneSided = false;
  bool binaryDice = false;  ///< Attribute "dice" "binary": power-of-two rates only
  /// Blurred primitives dice coarser: the shading rate times 1 + factor *
  /// blur / 16 pixels (Attributes::MotionFactor, FocusFactor; Dicer::ShadingRate).
  double motionFactor = 1.0, focusFactor = 1.0;
  hider::ShadingInterpolation interpolation = hider::ShadingInterpolation::Constant;
  FallbackSurface surface = FallbackSurface::Facing;
  GridFields fields;
  PrimitiveShading shading;  ///< the SL shaders; a null surface means fallback shading
  bool runShaders = false;   ///< some shader of the primitive runs
  /// Motion blur: per motion key, its time across the shutter (0 at open,
  /// 1 at close, increasing) and the transform from camera space at
  /// shutter open to camera space then (identity first). Empty when the
  /// primitive stands still while the shutter is open. Diced and shaded at
  /// shutter open, a grid's vertices at key q are its shaded P times
  /// keyFromOpen[q].
  std::vector<float> keyTimes;
  std::vector<Matrix4> keyFromOpen;
  /// Deformation blur (MotionBegin around geometry; then keyFromOpen is
  /// empty): the primitive's motion times, and for each motion key the
  /// deformation keys either side and the later one's weight: a vertex at
  /// key q is (1 - w) P_j + w P_j+1 of the grids diced from key j and j + 1
  /// (Piece::keys) at the same parameters.
  std::vector<float> deformTimes;
  std::vector<std::pair<int, float>> keyBlend;
};

/// A value per test interval of a measure (at most kMax of them), held in
/// place: a plan measures thousands of pieces.
struct IntervalValues {
  static constexpr size_t kMax = 8;
  void assign(size_t count, double value) {
    n_ = std::min(count, kMax);
    std::fill(v_.begin(), v_.begin() + n_, value);
  }
  size_t size() const { return n_; }
  bool empty() const { return n_ == 0; }
  double& operator[](size_t k) { return v_[k]; }
  double operator[](size_t k) const { return v_[k]; }
  double* begin() { return v_.data(); }
  double* end() { return v_.data() + n_; }
  const double* begin() const { return v_.data(); }
  const double* end() const { return v_.data() + n_; }

 private:
  std::array<double, kMax> v_{};
  size_t n_ = 0;
};

/// The dice density of a root, per unit of its own parameters.
struct RootDensity {
  double u = 1.0, v = 1.0;
  /// As measured, before rounding to the rates u, v are (per unit parameter).
  double rawU = 1.0, rawV = 1.0;
  /// The share of its micropolygons halving it along u (v) would save.
  double gainU = 0.0, gainV = 0.0;
  /// Along u (v): the longest raster length of each test interval, in
  /// micropolygon sides, and the count per unit parameter the curvature asks.
  IntervalValues lengthU, lengthV;
  /// Of those, what the flatness alone asks (kFlatness in dicing.cpp).
  IntervalValues flatU, flatV;
  double turnsU = 0.0, turnsV = 0.0;
  /// The shading rate it was measured at (Dicer::ShadingRate: raised by blur).
  double shadingRate = 1.0;
};

/// Where a planned leaf lies on a side of its mesh face (the face across is
/// planned on its own): along u at
/// v = line (or along v at u = line) over [lo, hi], both dice the lattice
/// lo + k * step among their vertices there and move the vertices in
/// between onto the straight line between the lattice vertices either side.
struct LatticeSnap {
  bool alongU = true;
  double line = 0.0, lo = 0.0, hi = 0.0, step = 1.0;
};

/// A boundary vertex of a planned leaf (its grid index `at`) that a seam
/// moves, once displaced, onto the straight segment between vertices a and
/// b, at w along it: those are the coarser neighbour's vertices there.
struct SeamSnap {
  int at = 0, a = 0, b = 0;
  float w = 0.0f;
};

/// A leaf of Dicer::Plan: the parameters it dices at (also set on its
/// surface), its mesh face's side lattices and its seams.
struct LeafPlan {
  std::shared_ptr<const primitives::ParametricSurface::Lattice> lattice;
  std::vector<LatticeSnap> snaps;
  std::vector<SeamSnap> seams;
};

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
  /// Deformation blur: the same piece of the primitive at its second and
  /// later motion times, split in step with prim (the same direction, the
  /// same part); empty when the primitive does not deform.
  std::vector<std::unique_ptr<primitives::Primitive>> keys;
};

/// Buckets a raster rectangle touches (inclusive), empty when none.
struct BucketRange {
  int bx0 = 0, by0 = 0, bx1 = -1, by1 = -1;
  bool Empty() const { return bx1 < bx0 || by1 < by0; }
  bool Contains(int bx, int by) const { return bx >= bx0 && bx <= bx1 && by >= by0 && by <= by1; }
};

}  // namespace reyes
