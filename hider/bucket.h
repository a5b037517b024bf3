#pragma once
// A bucket: the samples over a rectangle of pixels plus the filter margin,
// the visible points found there, and the filtered pixels they resolve to.
//
// Use: Bucket b(frame); b.Reset(bx, by); for each grid overlapping
// b.SampleRegion(): b.Insert(grid); then b.Resolve(block). A Bucket can be
// Reset and reused (one per worker thread keeps its memory warm).
//
// Micropolygon coverage. Micropolygon (i, j) is split along the fixed
// diagonal v00-v11 into triangles (v00, v10, v11) and (v00, v11, v01); it
// covers a sample when either triangle does (so a bowtie or a non-convex
// quad covers the union of its two triangles, and a zero-area triangle
// covers nothing). Edge functions are evaluated in double, always from the
// lexicographically smaller endpoint (x, then y) to the larger, so the two
// triangles sharing an edge — in this grid or a neighbouring one with the
// same vertices — compute the bit-identical value. A sample exactly on an
// edge belongs to the triangle on the positive side of that canonical edge
// (equivalently: to the triangle that holds the sample nudged by
// (-delta, +epsilon), delta << epsilon), which assigns points on shared
// edges and shared vertices to exactly one triangle.
//
// Interpolation. Depth is interpolated linearly in raster space with the
// triangle's barycentric coordinates; so are Ci, Oi and AOVs for Smooth
// grids. Constant grids take, for the whole micropolygon, the values at its
// centre: the mean of its four vertices' Ci, Oi and AOVs (a vertex's value
// would shift the image by half a micropolygon); its opacity class is that
// mean's.
//
// Points. A points grid (ShadedGrid::radius) is a set of raster-space disks,
// one per vertex, sampled by InsertPoints: a sample strictly inside a disk
// is covered with that vertex's values.
// Trimming. A grid with a mask (ShadedGrid::mask) keeps a covered sample
// only where mask->Keeps(u, v), (u, v) interpolated from maskU, maskV with
// the triangle's barycentric coordinates like depth, so a trimmed edge is as
// sharp as a silhouette; removed samples do not count as hits.
//
// Sampling cost. A micropolygon tests only the samples of the strata its
// raster bound touches, in chunks of up to 32: those inside the bound are
// gathered without branches, and the five edges are evaluated over them two
// at a time (the same double arithmetic per lane as one at a time).
// Early depth reject: a chunk is skipped when the micropolygon's nearest
// vertex depth, less a margin covering the rounding of the interpolation
// (1e-7 of its largest |z|; only for well-shaped triangles, twice the area
// >= 1e-4 of the squared bound extent, and finite depths), is at or behind
// strictly behind the farthest opaque depth its samples already hold: it
// could win none of them. Stats().samplesTested and
// samplesHit count only the samples of chunks not skipped.
//
// Motion blur and depth of field. A sample also has a time (stratified over
// the pixel's samples, shuffled against position) and a lens position
// (stratified over the unit square, shuffled against both, mapped to the
// unit disk by the concentric map); PixelSampler::Generate makes them,
// and a bucket computes them only when a grid moves (ShadedGrid::Moving)
// or the frame has depth of field (FrameOptions::DepthOfField). Such a
// grid takes InsertBlurred: a micropolygon's bound is the union of its
// vertices over the motion keys, grown by their largest circle of
// confusion; each sample inside it sees the four vertices interpolated to
// its time and moved by its lens offset, and then the same exact test as
// above (canonical edges, the same tie rule, depth by barycentrics), set
// up per sample. A grid that stands still in a frame without depth of
// field never reaches that path: static images keep their bits.
//
// Filtering. Resolve visits, for each pixel, only the strata of its
// neighbour pixels that hold a sample inside the filter's support somewhere
// in the bucket (the other samples' weights are exactly 0, so the sums come
// out the same bits); separable filters' weights are computed once per
// bucket, per sample and pixel offset, and kept only for the rows of sample
// pixels the output row being filtered reads.
//
// Visibility. Micropolygons with every opacity channel >= othreshold (and
// matte ones that are opaque) go to the opaque fast path: per sample, the
// nearest one wins. Others append a visible point to the sample's list,
// kept only if strictly in front of the nearest opaque point. Resolve sorts
// a sample's list by depth, composites front to back (premultiplied colour) until every
// channel's accumulated opacity reaches othreshold, then the opaque point.
// Matte points occlude with their opacity but add no colour and no alpha.
// Alpha is the mean of the three opacity channels; AOVs are weighted by each
// point's alpha contribution; z is the nearest visible depth among the
// pixel's own samples (+infinity when none).
// Exact depth ties between points (two grids meeting along a seam, which
// one bucket layout inserts in one order and another in the other) are
// decided by the points' values, never by their order: matte before not,
// then the stored values' bit patterns, lowest first (TieOrder). So the
// image does not depend on the bucket size, the crop window or the order
// grids reach a bucket.

#include <cstdint>
#include <vector>

#include "hider/frame.h"
#include "hider/shaded_grid.h"

namespace hider {

/// Counters a bucket keeps for statistics and benchmarks.
struct BucketStats {
  std::uint64_t micropolygons = 0;   ///< micropolygons whose bound met the sample region
  std::uint64_t samplesTested = 0;   ///< point-in-micropolygon tests
  std::uint64_t samplesHit = 0;      ///< tests that found the sample inside
  std::uint64_t depthRejects = 0;    ///< chunks of a micropolygon's samples skipped by the depth reject
};

/// The samples of a bucket grouped for blurred micropolygons (internal to
/// the hider): by bins of shutter time and of lens position, then by
/// sample pixel, so that a micropolygon visits, per bin, only the pixels
/// it can reach at those times through those parts of the lens.
struct BlurBins {
  int time = 1, lensX = 1, lensY = 1;  ///< bins along the shutter and across the lens
  bool built = false;
  std::vector<std::uint32_t> start;    ///< per bin and sample pixel: first entry in samples; one more at the end
  std::vector<std::uint32_t> samples;  ///< sample indices, grouped
  std::vector<float> range;            ///< per bin: least, greatest time, lens u, lens v of its samples
  int Count() const { return time * lensX * lensY; }
};

/// Sampling, visibility and filtering for one bucket at a time.
class Bucket {
 public:
  /// The frame must outlive the bucket.
  explicit Bucket(const Frame& frame);
  /// Starts bucket (bx, by): its samples and their cleared visibility are
  /// made when first needed (a bucket nothing reaches costs no samples).
  void Reset(int bx, int by);
  /// The output pixels of the current bucket.
  const PixelRect& Pixels() const { return pixels_; }
  /// The pixels whose samples the bucket holds (output pixels plus the filter margin).
  const PixelRect& SamplePixels() const { return samplePixels_; }
  /// Raster-space rectangle a grid must overlap to matter: [x0, x1) x [y0, y1).
  void SampleRegion(float* x0, float* y0, float* x1, float* y1) const;
  /// Samples and records the micropolygons of a grid that overlap the sample
  /// region (the disks of a points grid: InsertPoints).
  void Insert(const ShadedGrid& grid);
  /// True when nothing lying in the raster rectangle [x0, x1] x [y0, y1] at
  /// depth zmin or farther can show in this bucket: every sample of the
  /// bucket (filter margin included) inside the rectangle already holds an
  /// opaque point (opacity at or above the threshold, matte or not) strictly
  /// nearer than zmin. Transparent points never occlude. A rectangle that
  /// holds no sample of the bucket is occluded (it cannot reach a sample).
  bool Occluded(float x0, float y0, float x1, float y1, float zmin);
  /// Filters the samples into the bucket's output pixels (block is resized).
  void Resolve(PixelBlock& block);
  /// Occluded answers from per-pixel bounds where it can (the default), or
  /// scans every sample (off): the same answers either way (a reference for
  /// tests and benchmarks).
  void SetOcclusionBounds(bool on) { occlusionBounds_ = on; }
  /// Turns the early depth reject on (the default) or off. Either way the
  /// bucket's samples and pixels come out the same; off, every sample in a
  /// micropolygon's bound is tested (a reference for tests and benchmarks).
  void SetDepthReject(bool on) { depthReject_ = on; }
  /// Counters since the last Reset.
  const BucketStats& Stats() const { return stats_; }
  /// Sample count held (sample pixels x PixelSamples).
  std::size_t SampleCount() const { return sampleCount_; }

 private:
  struct ListNode {
    float z;
    std::int32_t next;
    std::uint32_t seq;
    bool matte;
    std::uint32_t data;  // offset of Ci(3) Oi(3) aovs in listData_
  };
  void ResolveSamples();
  /// Generates the bucket's samples and clears their visibility, once per
  /// Reset (Reset defers it until a grid, a query or Resolve needs them).
  void Materialize();
  /// Matches the frame's AOVs to the grid's planes (aovMap_: index into
  /// grid.aovs, or -1); returns the frame's AOV count.
  int MapAovs(const ShadedGrid& grid);
  /// True when the grid has its position and colour planes and the bucket
  /// holds samples.
  bool Samplable(const ShadedGrid& grid) const;
  /// Insert for a points grid (grid.radius set): vertex k covers the
  /// samples strictly inside its disk, (sx-x)^2 + (sy-y)^2 < r^2, at depth
  /// z[k] with its own Ci, Oi and AOVs (no interpolation); depth clipping,
  /// opacity classes, matte and the visible-point lists as for micropolygons.
  void InsertPoints(const ShadedGrid& grid);
  /// Insert's body; kMasked: the grid has a trim mask, tested per covered sample.
  template <bool kMasked>
  void InsertGrid(const ShadedGrid& grid);
  /// Insert for a grid that moves or a frame with depth of field (see
  /// "Motion blur and depth of field" above); points grids included.
  void InsertBlurred(const ShadedGrid& grid);
  void InsertBlurredPoints(const ShadedGrid& grid);
  /// The strata columns [*c0, *c1] and rows [*r0, *r1] whose samples may
  /// lie in the raster bound [xmin, xmax] x [ymin, ymax] (which meets the
  /// sample region).
  void StrataRange(float xmin, float xmax, float ymin, float ymax, int* c0, int* c1, int* r0, int* r1) const;
  /// Computes the samples' times and lens positions, once per Reset.
  void MaterializeBlur();
  /// The bins of moving grids (moving: shutter time and lens) or of
  /// standing grids in a frame with depth of field (lens only), built once
  /// per Reset when first asked for.
  const BlurBins& Bins(bool moving);
  /// Records a covered sample s at depth z (at or nearer than its opaque
  /// depth) with values val (stride_ floats).
  void Store(std::size_t s, float z, const float* val, bool opaque, bool matte);
  /// An opaque point at exactly the depth sample s already holds: true when
  /// it takes the sample's place (see OpaqueTieOrder).
  bool OpaqueTieWins(std::size_t s, const float* val, bool matte) const;
  const Frame& frame_;
  int bx_ = 0, by_ = 0;
  PixelRect pixels_, samplePixels_;
  int xs_ = 1, ys_ = 1;
  int strataW_ = 0, strataH_ = 0;  // samples across / down the sample region
  // The strata columns [liveC0_, liveC1_] and rows [liveR0_, liveR1_] whose
  // samples the filter can weigh for this bucket's pixels (Reset): the
  // margin's others are hidden by the neighbour that owns them, never
  // here (InsertGrid, InsertPoints, Occluded); Resolve reads none of them.
  int liveC0_ = 0, liveC1_ = -1, liveR0_ = 0, liveR1_ = -1;
  // Per frame: the filter's reach per pixel offset (FilterReach in
  // bucket.cpp, as reachX_ before Resolve tightens it), and the strata at
  // each end of the margin no pixel of a bucket weighs.
  std::vector<int> filterReachX_, filterReachY_;
  int trimX0_ = 0, trimX1_ = 0, trimY0_ = 0, trimY1_ = 0;
  int stride_ = 6;                 // floats per stored point: Ci Oi aovs
  std::size_t sampleCount_ = 0;
  std::vector<float> sampleX_, sampleY_;  // sampleCount_ samples, then padding
  std::vector<float> opaqueZ_;
  std::vector<float> opaqueData_;
  std::vector<std::uint8_t> opaqueMatte_;
  std::vector<std::int32_t> listHead_;
  std::vector<ListNode> nodes_;
  std::vector<float> listData_;
  std::uint32_t seq_ = 0;
  bool materialized_ = false;
  bool blurMaterialized_ = false;
  std::vector<float> sampleTime_, sampleLensU_, sampleLensV_;  // MaterializeBlur: per sample
  BlurBins lensBins_, motionBins_;
  bool anyTransparent_ = false;
  // Resolve scratch: per-sample r g b a aovs, and nearest depth.
  std::vector<float> sampleOut_, sampleDepth_;
  std::vector<float> weightX_, weightY_;  // separable filter weights per offset, for 2 * my + 1 sample pixel rows (a ring)
  std::vector<int> reachX_, reachY_;      // per pixel offset: first and last strata column (row) in the support
  std::vector<std::uint8_t> occupied_;   // per sample pixel: a sample holds a point (Resolve)
  std::vector<float> weightCentre_;       // Resolve scratch: per x offset and strata column of a run, its pixel's centre
  std::vector<int> weightRunX_;           // Resolve scratch: per x offset the sample pixels [q0, q1) it is read for, dense
  std::vector<float> strataBound_;        // Resolve scratch: per strata column least, greatest x; per row y
  bool depthReject_ = true;
  // Occluded's per sample pixel bound: at least the farthest opaque depth
  // among the pixel's live samples. Opaque depths only ever come nearer
  // (a sample takes a point at or nearer than the one it holds), so a bound
  // once found stays a bound; it is found again only when it does not
  // settle a query. +infinity (a bound of anything) at Materialize.
  std::vector<float> pixelFarZ_;
  bool occlusionBounds_ = true;
  std::vector<int> aovMap_;
  std::vector<const float*> planes_;  // Insert scratch: per stored float, its grid plane (null: 0)
  std::vector<float> rowBound_;  // Insert scratch: per vertex row x0 x1 y0 y1  // per frame AOV: index into grid.aovs or -1
  BucketStats stats_;
};

}  // namespace hider
