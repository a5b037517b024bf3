#pragma once
// Points: camera-facing disks, one per position.
//
// Each point's diameter is "width" (varying or vertex: one per point) or
// "constantwidth" (default 1), an object-space length scaled to camera
// space like a curve's width (curves.h). A Points request is an aggregate
// of chunks of kPointsPerChunk points (PartRange), taken along a Morton
// curve over the points' projection so that a chunk is compact on screen
// (it reaches few buckets and is freed soon); a chunk dices to one
// points grid (Grid::points): one vertex per point, nv = 0, P at the point,
// N and Ng towards the eye, dPdu and dPdv an orthonormal pair across the
// view (dPdu ^ dPdv = N), u = v = 0.5, du = dv = 0 (so Du and Dv are 0),
// s, t = 0.5 unless given, and a width plane of camera-space diameters that
// the pipeline turns into raster radii. Variables: vertex and varying one
// per point, uniform and constant one for all. Bad counts and widths or
// positions that are not finite or beyond 1e30 are errors at the request's
// location; the request is then not rendered.

#include <memory>

#include "primitives/primitive.h"

namespace primitives {

/// Points.
struct Points {
  /// Points per chunk (one grid).
  static constexpr size_t kPointsPerChunk = 4096;
  /// Makes the primitive of a Points request.
  static std::unique_ptr<Primitive> Create(const rib::Request& request, const PrimitiveSetup& setup,
                                           rib::DiagnosticSink& sink);
};

}  // namespace primitives
