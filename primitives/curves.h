#pragma once
// Curves "linear" | "cubic" [nvertices] "periodic" | "nonperiodic" (RI 3.2):
// ribbons along a curve.
//
// A curve is a surface over u in [0,1] (across the ribbon) and v in
// [0, segments] (along it; the grid's v runs 0..1 over the whole curve).
// The centre line C(v) goes through the current Basis and step in v (cubic)
// or joins the vertices (linear); the ribbon is
//   P(u, v) = C(v) + (u - 1/2) * width(v) * D(v)
// with D the unit width direction: without "N", perpendicular to the
// tangent and to the view direction (eye to point in perspective, (0,0,1)
// orthographic), so the ribbon faces the camera; with "N" it is T x N
// normalised, so the ribbon lies across N. Ng is then dPdu ^ dPdv: towards
// the eye for camera-facing ribbons, along N for oriented ones (the
// orientation attribute does not flip it). "width" is varying (one per
// segment end, linear along the segment), "constantwidth" one for all,
// default 1; widths are object-space lengths, scaled to camera space by the
// cube root of the transform's determinant (exact for uniform scaling).
//
// Variables: vertex class through the curve's basis like P (linear:
// linearly), varying and facevarying linearly between segment ends, uniform
// one per curve, constant one. The default s, t are u, v.
//
// A Curves request is an aggregate of its curves (PartRange); each curve is
// measured and diced on its own, one micropolygon across (FixedRateU 1) and
// as many along v as its screen length and the shading rate ask; it splits
// along v only (at segment boundaries first). Its bound is the Bezier hull
// of its segments widened by half its largest width. Bad counts, too few
// vertices, and widths or positions that are not finite or beyond 1e30 are
// errors at the request's location; the request is then not rendered.

#include <memory>

#include "primitives/primitive.h"

namespace primitives {

/// Curves type nvertices wrap.
struct Curves {
  /// Makes the primitive of a Curves request.
  static std::unique_ptr<Primitive> Create(const rib::Request& request, const PrimitiveSetup& setup,
                                           rib::DiagnosticSink& sink);
};

}  // namespace primitives
