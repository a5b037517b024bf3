#pragma once
// The Reyes pipeline: turns a Scene into pixels.
//
// Every primitive is bounded in camera space (widened by its displacement
// bound), culled against the viewing frustum, Clipping and ClippingPlane,
// split across the eye plane, then split until its grid fits
// Option "limits" "gridsize", diced, shaded and handed to every bucket its
// micropolygons overlap.
//
// Dicing and cracks. Each diceable primitive that comes straight from the
// scene is a "root": a coarse 8x8 test grid of P measured in raster space
// gives the largest micropolygon edge per unit of its own parameters (edges
// with an end near the screen only), and the root's dice density (per unit
// parameter, in u and in v) is that length over sqrt(ShadingRate), rounded
// UP to m * 2^s with m in {1, 3, 5, 7} (a power of two under
// Attribute "dice" "binary" 1), at least 1 and at least enough that the
// surface turns by no more than 22.5 degrees across a micropolygon (the test
// grid's turning; a sphere however small gets 16 x 8). A root spanning the
// eye plane is measured before its eye splits, on its edges with both ends
// near the screen (those reaching towards the eye project without bound).
// Every piece split from the root
// dices at nu = density * (its parameter extent); a piece is halved only
// along an even rate (or at a patch boundary), so nu stays an exact integer
// and two pieces sharing an edge dice it at the same parameters, giving
// bit-identical vertices along it (primitives/primitive.h). An aggregate
// (polygon mesh, or a polygon triangulated into several patches) measures
// all its faces before the first split and gives every face one power-of-two
// density, equal in u and v, since an edge shared by two faces may be the u
// side of one and the v side of the other. No neighbour ever has another rate
// along a shared edge, so there are no T-junctions and no cracks, displaced
// or not (displacement moves equal vertices equally: same P, N, u, v, s, t).
// This method (one rate per root, exact halving) was chosen over stitching
// or edge snapping because it needs no knowledge of neighbours, costs
// nothing per grid and holds for displacement by construction. The price:
// one density per root (per mesh) set by its largest on-screen
// micropolygon over-dices the parts (faces) that project smaller.
//
// The eye plane. A piece whose bound spans the eye plane (a ground plane
// or sky dome reaching behind the camera, a room seen from inside) is not
// measured as a whole: one density for parts near the eye and far away
// would be too coarse near or enormous far. It is halved at parameter
// midpoints (the longer side in camera space) until each part lies in
// front of the eye and reaches no farther than 1.5 times its nearest depth,
// is culled by the frustum (the parts beside and behind the eye are), or
// has been halved kEyeSplitLimit (40) times; each part is
// then a root of its own, diced at a power of two micropolygons per unit
// parameter, at least one per side of itself and of each neighbour part it
// shares an edge with. So along a shared edge the coarser part's vertices
// are vertices of the finer one, at the same parameters (bit-identical,
// displaced alike), and the finer one moves its vertices in between onto
// the coarser one's edge after displacement (EdgeSnap): the parts meet
// without cracks, with T-junctions on straight micropolygon edges. (One
// case is left: a piece that size splits cut smaller than its coarser
// neighbour's micropolygon keeps its vertices there.) An aggregate spanning
// the eye plane shares one density among its faces in front, as below; its
// faces spanning the plane are eye-split on their own. Only a surface
// through the eye point itself still spans the plane after the limit: that
// part is diced whole, and only its micropolygons with all four vertices in
// front of the eye (z > min(near, 1e-4)) are kept (RenderStats::eyeClipped).
// Parts in front have a raster bound, so occlusion culling treats them like
// any piece.
//
// Curves and points. An aggregate whose parts share no edges
// (Primitive::PartsShareDensity false: Curves, Points) is not measured as a
// whole: each part is a root of its own. A curve piece dices one
// micropolygon across (Primitive::FixedRateU) and as many along v as its
// screen length asks, and is not remeasured for its width; one reaching
// over more than two buckets across or down is halved along v (while it
// keeps 4 micropolygons a half), since a grid is held from its first bucket
// to its last: 100,000 hairs held 4.8M micropolygons at once unsplit,
// 0.49M split (make_bench_rib hair 100000). A chunk of
// points (Primitive::FixedDice) is never measured or split: it dices to one
// points grid, whose widths ProjectGrid turns into raster radii for the
// hider's disk path; disks behind the eye or with non-finite values get
// radius 0 (non-finite ones are counted like non-finite vertices), and a
// points grid counts its points as micropolygons (--stats, held counts).
//
// Bounded work. Every root dices at most its micropolygon budget: 64 times
// what the whole image needs at its shading rate (parts measured again
// share their parent's); a root measured denser is diced coarser, by a power
// of two (RenderStats::overBudget). Before a piece is diced, a 4 x 4 test
// grid of it estimates its micropolygons on screen; one longer than 8
// micropolygon sides (+4 pixels) means the root's 8 x 8 test grid missed how
// it bends in raster space (a control point far behind the rest, seen in
// perspective), and its halves are measured again as roots of their own
// (RenderStats::remeasured; at most 12 times down one line, and such parts
// may crack against each other). Eye splitting stops at 40 halvings deep and
// 1024 per root. So splitting, dicing and hiding end after a bounded number
// of steps on any finite input.
//
// Scheduling. Buckets are visited in scan order by one serial "geometry"
// step: pieces wait in the queue of the first bucket (in scan order) that
// their raster bound touches, and only there are they split further. A
// piece small enough to dice gets its rates and a job number (the order of
// the geometry step, the same for any thread count) and goes to that
// bucket's ready list; it is not diced yet. Bucket hiding runs as TBB tasks:
// a bucket is hidden once its geometry step has run and every piece or grid
// that may still reach it has settled (its pending count: one for its
// geometry step, one per piece whose range holds it from a bucket before
// it). Its hide step first inserts the grids earlier buckets shaded for it,
// in job order, then takes its ready pieces nearest first (by the near depth
// of the widened bound, then job number, whatever order they arrived in).
// Occlusion culling: when every sample of the bucket inside a piece's
// raster bound already holds an opaque point (opacity at or above
// othreshold, matte or not; transparent points never occlude) nearer than
// the piece's near depth, the piece cannot show there; it moves to the next
// bucket of its range in scan order (whose pending count already held it),
// and when there is none it is dropped undiced (RenderStats::occluded).
// Otherwise the hide step dices, displaces, shades and projects it right
// there, inserts it, and hands the shaded grid to the later buckets of its
// range (shaded once, shared, freed when the last of them is done). So the
// back of a closed sphere and whatever stands behind a wall are never
// shaded, and, since a piece is dropped only where it could not have left a
// visible point, the image is the one an unculled render makes (an exact
// depth tie between grids is decided by their values, not by the order
// they are inserted in: hider/bucket.h). RenderSettings::occlusionCulling turns it off (tests).
// Parts still spanning the eye plane have no raster bound and are never culled.
// Dicing and shading thus run inside hide tasks; parallelism comes from the
// buckets in flight: a bucket waits for the buckets before it whose pieces
// reach it (the one to its left and those above), a wavefront across rows.
// Within a bucket the ready pieces are diced and shaded in batches of
// RenderSettings::shadeBatch (2), in parallel: a piece joins a batch when
// the pieces before it in the batch miss its raster bound (their insertion
// cannot change its occlusion test, so the same pieces are culled), or when
// it is displaced (a widened bound is seldom culled; its shading is what
// costs, and a displaced surface's large bounds make the wavefront narrow:
// the displaced landscape ran 1.34x on 2 threads, 1.74x in batches).
// The geometry step stays at most one row of buckets plus 2 * threads + 2
// ahead of the oldest unfinished bucket: the row ahead lets the wavefront
// run (with only a few buckets of one row in flight, each waiting for its
// left neighbour, the hides ran one after another: 2 threads were 1.2-1.5x
// one instead of 1.7-2x). Memory follows the buckets in flight: what is held
// is those buckets' grids and pieces and the grids reaching from them into
// later buckets, whatever the size of the scene
// (RenderStats::peakHeldMicropolygons measures it). No deadlock: the oldest
// unhidden bucket waits only on its own geometry step (inside the window)
// and on pieces of hidden buckets, all settled.
//
// Shading (shading.h). Each shader name is found once per render in the
// "shader" search path (NAME.slo, else NAME.sl compiled) and run by the SIMD
// interpreter (slvm/vm) on every grid: displacement (P and N written back to
// the grid; N recomputed by differences when only P was written; leaving the
// displacement bound is counted), then the surface ("defaultsurface" when
// none is bound), whose illuminance/ambient/diffuse run each light of the
// primitive's light list once per grid, then the atmosphere. A shader that
// is missing or does not compile is reported once and its primitives get the
// built-in fallback (shade.h): Ci = Os * Cs * |N.I|, or Os * Cs for
// "constant". Textures, environments and shadows give their fill value for
// now. Area lights (AreaLightSource) run as lights placed by their transform:
// the shader is evaluated like any light shader (an illuminate() from its
// default position shines from the origin of its shader space), Illuminate
// turns them on and off, and the geometry that follows in the attribute
// block renders as ordinary geometry and is registered with the light (its
// count is reported). Approximate: the light is not integrated over that
// geometry (no soft falloff from the surface's extent), and a shader reading
// the light surface's P or N sees the lit point's. Sides 1 culls whole
// backfacing grids and the backfacing micropolygons of mixed ones; Matte and
// ShadingInterpolation pass to the hider.
//
// Motion blur and depth of field. With Shutter open close (close > open), a
// primitive whose transform moves (MotionBegin around transforms, or the
// camera's before WorldBegin) gets motion keys: shutter open, each motion
// time inside the shutter, shutter close (RecordInfo::keyTimes), with the
// transform from camera space at open to camera space then (the moving
// transform interpolated element by element between its times, so every
// point moves linearly between them, as in PRMan). It is bound, culled,
// split, diced and shaded at shutter open ("time" is the open time, dtime
// the shutter's length, dPdtime the mean velocity over the shutter); its
// bounds are the union over the keys, so culling, buckets and occlusion
// hold for the whole shutter; the shaded grid carries its raster position
// at every key and the hider interpolates each vertex to a sample's time.
// A vertex reaching the eye plane at some key is left out with its
// micropolygons. DepthOfField fstop focallength focaldistance (perspective
// only): a thin lens of radius focallength / (2 fstop); a point at depth z
// is blurred over a circle of raster radius lensX * |1/z - 1/focaldistance|
// (SetLens); raster bounds and the frustum test grow by the circle of their
// depth range. A scene with neither runs the static path, bit for bit.
// Deformation blur (MotionBegin around geometry, keys of one topology):
// the primitive is made at each motion time (its transform taken at that
// time), and a piece keeps its keys split in step with it (Piece::keys: the
// direction Auto chose, the same part); the bound is their union. A grid
// dices every key at its parameters (and its plan's lattice), adds the
// first key's displacement to each and snaps seams alike, and the hider
// keys blend the keys either side of each motion time. Shading is done on
// the first key's geometry; the grid then stands at its shutter-open
// position. Deforming points keep their request order (no screen sort),
// so that every key's chunks hold the same points.
//
// Non-finite values. Where a shaded grid is handed to the hider, a vertex
// whose Ci, Oi or projected position is NaN or infinite (a shader dividing
// by zero, sqrt(-1), log(0), ...) is counted, and every micropolygon
// touching it is left out of the image (as Sides 1 leaves out backfacing
// ones): what lies behind shows through, and no NaN reaches the pixel
// filter. One warning per render gives the count and names the first
// primitive concerned; so does one for displacement-bound violations.

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "hider/frame.h"
#include "reyes/core/grid.h"
#include "reyes/scene.h"
#include "rib/request.h"
#include "slvm/vm/profile.h"

namespace reyes {

/// Counters of one render (--stats).
struct RenderStats {
  /// The display files a successful render wrote: (the name the RIB gave,
  /// the file written, which differs under RenderSettings::displaySuffix).
  std::vector<std::pair<std::string, std::string>> displayFiles;
  uint64_t primitives = 0;       ///< scene primitives that made geometry
  uint64_t splits = 0;           ///< split operations (size, mesh and eye splits)
  uint64_t eyeSplits = 0;        ///< splits made because a piece spanned the eye plane
  uint64_t eyeClipped = 0;       ///< pieces diced across the eye plane (only what lies in front kept)
  uint64_t remeasured = 0;       ///< pieces found under-diced on screen whose parts were measured again
  uint64_t overBudget = 0;       ///< roots diced coarser than measured to stay within their micropolygon budget
  uint64_t culled = 0;           ///< pieces culled (frustum, clipping, backfacing grids)
  uint64_t occluded = 0;         ///< pieces hidden behind opaque depth in every bucket they reach, never diced
  uint64_t grids = 0;            ///< grids diced
  uint64_t micropolygons = 0;    ///< micropolygons diced
  /// Micropolygons of the grids diced wholly in front of the eye (points
  /// not counted), and the number their raster area calls for: that area
  /// over the ShadingRate. Their ratio (DicingRatio) is 1 when every
  /// micropolygon is exactly as large as the shading rate asks.
  uint64_t areaMicropolygons = 0;
  double calledForMicropolygons = 0;
  double DicingRatio() const { return calledForMicropolygons > 0 ? areaMicropolygons / calledForMicropolygons : 0.0; }
  uint64_t shadedPoints = 0;     ///< grid vertices shaded
  /// The most micropolygons held at once in shaded grids waiting for (or
  /// being sampled by) their buckets: what the buckets in flight hold.
  uint64_t peakHeldMicropolygons = 0;
  uint64_t displacementViolations = 0;  ///< grids displaced beyond their bound
  uint64_t nonFinitePoints = 0;         ///< shaded vertices with NaN/Inf colour, opacity or position
  uint64_t nonFiniteMicropolygons = 0;  ///< micropolygons left out because a vertex was non-finite
  uint64_t buckets = 0;          ///< buckets delivered to the displays
  uint64_t bucketsTotal = 0;     ///< buckets in the crop window
  double boundSeconds = 0;       ///< bound, cull and split (serial geometry step)
  double diceSeconds = 0;        ///< dicing (summed over threads)
  double shadeSeconds = 0;       ///< shading and projection (summed over threads)
  double hideSeconds = 0;        ///< sampling, filtering, display (summed over threads)
  double wallSeconds = 0;        ///< the whole render
  long peakRssKb = 0;            ///< peak resident memory of the process (getrusage)
  bool cancelled = false;        ///< stopped by the cancel flag
};

/// How to render, beyond what the scene says.
struct RenderSettings {
  const std::atomic<bool>* cancel = nullptr;  ///< set (e.g. by SIGINT) to stop after buckets in flight
  bool progress = false;        ///< print bucket progress to stderr
  bool writeDisplays = true;    ///< false: open no display (tests read onBlock instead)
  std::string defaultDisplay = "reyes.exr";  ///< used when the scene names no Display
  /// Called (serialised) with every finished bucket after exposure, before the displays.
  std::function<void(const hider::PixelBlock&)> onBlock;
  /// When set, the interpreter counts per instruction (each thread into its
  /// own profile) and the render merges the counts into *profile at its end.
  /// Null: the uncounted dispatch loop runs (no cost).
  slvm::vm::Profile* profile = nullptr;
  /// Called (serialised) with every grid once it is displaced and shaded, in
  /// camera space, before projection (tests check seams with it). Pieces
  /// that occlusion culling drops are never diced and never reach it.
  std::function<void(const Grid&)> onGrid;
  /// Occlusion culling: a piece whose bound lies behind the opaque depth a
  /// bucket already holds is not diced or shaded for it. Off only to check
  /// that it changes nothing visible (tests); the image is the same either way.
  bool occlusionCulling = true;
  /// Each grid's raster area is summed for RenderStats' dicing ratio
  /// (`reyes --stats`); off, the ratio reads 0 and no grid pays for it.
  bool dicingRatio = true;
  /// Pieces a bucket's hide step dices and shades at once, in parallel (at
  /// most kMaxShadeBatch); 1 takes them one at a time (tests compare the two).
  int shadeBatch = 2;
  /// Replaces the scene's CropWindow (xmin xmax ymin ymax, NDC) when set:
  /// `reyes --crop`, a tile of a farm render. Its pixels are those of the
  /// whole render, bit for bit (dicing and splitting ignore the crop).
  bool overrideCrop = false;
  float cropWindow[4] = {0, 1, 0, 1};
  /// Non-empty: each display file NAME.EXT is written as NAME.SUFFIX.EXT
  /// (NAME.SUFFIX without an extension): `reyes --display-suffix`, a farm
  /// tile written beside the frame's final name (DisplayFileName).
  std::string displaySuffix;
};

/// The file a display named `name` writes under RenderSettings::displaySuffix.
std::string DisplayFileName(const std::string& name, const std::string& suffix);

/// The largest RenderSettings::shadeBatch.
inline constexpr int kMaxShadeBatch = 4;

/// Renders one world block. Problems (bad display, unknown filter, ...) go to
/// `sink`; returns false when no image could be made. `stats` may be null.
bool RenderScene(const Scene& scene, const RenderSettings& settings, rib::DiagnosticSink& sink,
                 RenderStats* stats);

/// The --stats report of a render, several lines.
std::string FormatRenderStats(const RenderStats& stats);

}  // namespace reyes
