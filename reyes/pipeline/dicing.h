#pragma once
// The dicing policy: how a primitive becomes the grids it dices as.
//
// A parametric root (a quadric, patch, patch mesh, NURBS, or one face of a
// polygon or subdivision mesh) is planned at once (Dicer::Plan): halved,
// level by level, while it spans the eye plane or while its own measure (a
// small test grid projected to raster space) asks for more than one grid.
// Each leaf then dices at the counts its own size on screen needs, not at
// one density for the whole root, so micropolygons stay close to what the
// shading rate asks (--stats prints the ratio). Within a leaf the rows and
// columns are spaced by what each stretch of it needs: its length on screen
// over the micropolygon side, and enough micropolygons that a chord strays
// at most kFlatness (1/100) pixel from the surface seen side on, so that a
// silhouette stays round where the rows are foreshortened. A piece whose
// need varies so much across it that halving saves a fifth is halved too.
//
// Seams. Two leaves that share an edge dice different counts along it. The
// one with fewer micropolygons along the shared stretch keeps its vertices;
// the other puts a vertex of its boundary line at each of them (the same
// parameters: the same points, displaced alike), spreads its others evenly
// between and, once displaced, moves those onto the straight segments
// between (LeafPlan::seams, SnapToLattice): the two edges become one
// polyline, at the coarser side's own rate. Only the boundary line moves
// (ParametricSurface::Lattice::edges), so neither grid takes the
// other's columns: a tensor grid's column runs through every row, and
// sharing them cost up to twice the micropolygons each way. Both dice the
// stretch's ends (a T-junction's corner). A mesh face's own sides, which
// the face across (planned separately) must agree on, get a power-of-two
// lattice per unit stretch chosen from that stretch alone (RootSides,
// LatticeSnap): both dice its points and snap the vertices between onto
// the straight line between them. Closed directions (a 360-degree sweep)
// pair their seam edges like any other two leaves.
//
// What is not parametric or dices at a rate of its own (curves, points)
// keeps one measured density per root, halved exactly (Dicer::Rates).

#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include <tbb/enumerable_thread_specific.h>

#include "hider/shaded_grid.h"
#include "reyes/core/bound3.h"
#include "reyes/core/grid.h"
#include "reyes/core/matrix4.h"
#include "reyes/options.h"
#include "reyes/pipeline/piece.h"

namespace reyes {

/// A root dices at most this many times the micropolygons the whole image
/// needs at its shading rate (and at least kMinBudget may): a bound on the
/// work of any finite input, far above what a visible surface needs.
constexpr double kBudgetScreens = 64.0;
/// Halvings of a root across the eye plane: what still spans it after that
/// many (a surface through the eye point itself) is diced and clipped.
inline constexpr int kEyeSplitLimit = 40;

/// What the dicer counts, for --stats.
struct DiceCounters {
  std::atomic<uint64_t> splits{0}, eyeSplits{0}, culled{0}, remeasured{0}, overBudget{0};
  /// Splits whose deformation keys did not split like the piece (they are dropped there).
  std::atomic<uint64_t> keysOutOfStep{0};
};

/// The screen a dicer measures against.
struct DiceScreen {
  Matrix4 rasterFromCamera;
  bool perspective = true;
  double nearClip = 1e-10, farClip = 1e38, eyeEpsilon = 1e-10;
  /// The raster region that may see anything: the crop window widened by the
  /// filter margin and a pixel. Culling tests against it.
  double regionX0 = 0, regionY0 = 0, regionX1 = 0, regionY1 = 0;
  /// The same for the whole image, without the crop window: rates are
  /// measured against it, so a crop (a tile of a farm render) dices every
  /// primitive it keeps exactly as the whole image does.
  double imageX0 = 0, imageY0 = 0, imageX1 = 0, imageY1 = 0;
  double maxEdge = 1e4;  ///< longest raster edge a measure believes
  double imagePixels = 1.0;
  int gridSize = kDefaultGridSize;
  std::vector<ClippingPlane> clippingPlanes;
  /// DepthOfField (hider::FrameOptions::lensX, lensY, invFocalDistance):
  /// raster bounds grow by the circle of confusion of their depth range.
  double lensX = 0, lensY = 0, invFocus = 0;
};

/// The dicing policy of one render's geometry step (one at a time: it keeps
/// a test grid; Plan measures a level's pieces in parallel itself, and
/// plans, which keep their test grids per thread, may run at once).
class Dicer {
 public:
  Dicer(DiceScreen screen, DiceCounters& counts) : s_(std::move(screen)), count_(counts) {}

  /// The piece's camera-space bound widened by its displacement bound; for
  /// a primitive that moves or deforms, the union over its motion keys (the motion is
  /// linear between them, so this holds it over the whole shutter).
  Bound3 WidenedBound(const Piece& piece) const;
  /// The shading rate a piece dices at: its primitive's, times 1 +
  /// motionFactor * (its motion on screen) / 16 pixels (PRMan's
  /// motionfactor), and at least focusFactor * (D / 4)^2 for D the
  /// diameter of its least circle of confusion (a quarter of the disk the
  /// image is blurred over, per micropolygon side): blurred pieces are not
  /// diced finer than the blur shows.
  /// The motion is how far the centre of its bound moves on screen between
  /// motion keys; a piece whose depths span the focal plane has no depth of
  /// field blur here. 1 x the primitive's rate for a piece that stands still
  /// in a frame without depth of field.
  double ShadingRate(const Piece& piece) const;
  /// Outside the view (the crop window's region; with wholeImage the whole
  /// image's), the clipping range or a clipping plane.
  bool Culled(const Bound3& b, bool wholeImage = false) const;
  bool SpansEye(const Bound3& b) const { return s_.perspective && b.min.z < s_.eyeEpsilon; }
  /// The raster rectangle of a bound in front of the eye, grown by the
  /// circle of confusion of its depth range (depth of field); false if not.
  bool RasterBound(const Bound3& b, double* x0, double* y0, double* x1, double* y1) const;

  /// Before a piece is placed on screen: plans a parametric root (or a face
  /// spanning the eye plane), pushing its leaves onto `stack` (true), or
  /// measures the density of any other root (false: go on with the piece).
  bool Prepare(Piece& piece, bool spansEye, std::vector<Piece>& stack);
  /// True when Prepare plans the piece (a parametric root, or a piece
  /// spanning the eye plane that may still be halved).
  bool Plans(const Piece& piece, bool spansEye) const;
  /// Prepare's plan of a piece Plans says it plans, its leaves pushed onto
  /// `stack` as Prepare pushes them. Several may run at once on different
  /// threads (each plan is its piece's alone: the same leaves either way).
  void PlanRoot(Piece root, std::vector<Piece>& stack) { Plan(std::move(root), stack); }
  /// An aggregate (a mesh) at its first bucket: pushes its parts onto
  /// `stack`, each to be planned on its own, sharing its budget; false when
  /// the piece is not an aggregate.
  bool SplitAggregate(const Piece& piece, std::vector<Piece>& stack);
  /// A piece placed on screen over `range` (buckets of the whole image's
  /// grid, not the crop's): its dice counts (true), or false when it was
  /// split instead (its parts pushed onto `stack`).
  bool Rates(const Piece& piece, const BucketRange& range, bool spansEye, std::vector<Piece>& stack, int* nu,
             int* nv);

  struct Closure;    ///< a root's closed directions (dicing.cpp)
  struct RootSides;  ///< a mesh face's side lattices (dicing.cpp)

 private:
  /// Splits a parametric root (or a face spanning the eye plane) into the
  /// leaves it dices as: halved while it spans the eye plane (up to
  /// kEyeSplitLimit) or while its own measure asks for more than one grid;
  /// pushes the leaves onto `stack`, each with its LeafPlan (the lattice it
  /// dices at and the edges it shares with other leaves).
  void Plan(Piece root, std::vector<Piece>& stack);
  /// Splits a piece and pushes its parts onto `out` (last part first); they
  /// keep its dice density when `keepRoot`.
  void SplitInto(const Piece& piece, primitives::SplitDirection direction, bool keepRoot, int eyeSplits,
                 std::vector<Piece>& out);
  /// The same without counting the split (thread-safe).
  void SplitParts(const Piece& piece, primitives::SplitDirection direction, bool keepRoot, int eyeSplits,
                  std::vector<Piece>& out) const;
  /// The dice density of a piece from a testRate x testRate test grid of it
  /// in raster space; `onScreenOnly`: from edges with both ends on (or near)
  /// the screen only, null when there is none.
  std::shared_ptr<const RootDensity> MeasureRoot(const Piece& piece, bool onScreenOnly, int testRate,
                                                 Grid& test) const;
  /// The side lattices of a mesh face from its test grid (diced at
  /// kPieceTestRate points per unit of parameter) and its closed directions.
  RootSides SideLattices(const Closure& closure, double shadingRate, const Grid& test) const;
  /// True when the piece's micropolygons at nu x nv would be far larger on
  /// screen than its shading rate asks: the root's test grid missed how it
  /// bends in raster space (a control point far behind the rest, seen in
  /// perspective).
  bool UnderDiced(const Piece& piece, double nu, double nv);
  /// True for a strip (a curve piece, Primitive::FixedRateU) reaching over
  /// more than two buckets across or down, that can still be halved exactly
  /// along v into pieces of at least 4 micropolygons: such a piece is halved
  /// so that memory follows the buckets in flight.
  bool LongStrip(const primitives::Primitive& prim, const BucketRange& range, double nv, bool evenV) const;
  /// The most micropolygons one root may dice: its share of kBudgetScreens
  /// times what the whole image needs at the primitive's shading rate (a
  /// scene primitive has it all; parts measured again divide their parent's).
  double MicropolygonBudget(const Piece& piece) const;

  DiceScreen s_;
  DiceCounters& count_;
  Grid testGrid_;
  tbb::enumerable_thread_specific<Grid> testGrids_;  // Plan's and its parallel measures'
};

/// Moves the vertices of a planned leaf's seams onto the coarser
/// neighbour's segments, and those of its mesh face's sides that lie
/// between two lattice points onto the straight line between the vertices
/// at those points (see the file comment); call after displacement.
void SnapToLattice(Grid& grid, const LeafPlan& plan);

/// The raster area of a projected grid's micropolygons (each quad's, by the
/// shoelace formula over its diagonals); non-finite quads count nothing.
double RasterArea(const hider::ShadedGridStorage& g);

}  // namespace reyes
