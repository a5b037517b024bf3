#pragma once
// NuPatch: a non-uniform rational B-spline surface of any order (2 and up,
// at most kMaxNurbsOrder) in u and v, with P or Pw (homogeneous, divided
// after the blend) control points, u fastest, restricted to
// [umin, umax] x [vmin, vmax], optionally trimmed (TrimCurve).
//
// The surface's parameters are the knot values (RI 3.2): the grid's u and v
// are knot-space parameters, and s, t default to u, v. dPdu and dPdv are the
// exact derivatives of the rational surface (quotient rule). A piece is a
// rectangle of the original domain in piece parameters: one unit per
// non-empty knot span of [umin, umax] (a patch mesh's layout; empty spans
// are skipped), mapped linearly onto the span's knots, exactly onto each
// knot at integers. Splits cut at span boundaries while a piece holds more
// than one span, then at exact midpoints, so neighbours evaluate shared
// edges from the same parameters (primitive.h, "Crack prevention"): the
// knot value and the span that evaluates it depend on the parameter alone.
// Bounds are the hulls of each span's Bezier points over the piece (knot
// insertion), so they shrink as pieces do.
//
// Variables: vertex ones through the rational basis like P (at most
// kMaxStencilItems = uorder*vorder; a higher-order patch reports and drops
// them); varying ones bilinear over the corners of each segment,
// (nu-uorder+2) x (nv-vorder+2) values; uniform ones one per segment,
// (nu-uorder+1) x (nv-vorder+1), u fastest (segment i spans knots
// [t[i+order-1], t[i+order]], empty ones included in the count).
//
// Trimming: the trim loops in force (setup.trimCurves) are flattened once
// per primitive (primitives/trim.h) to 1e-5 of the larger side of
// [umin, umax] x [vmin, vmax]. A piece no loop edge meets is either culled
// (empty bound: wholly removed) or diced without a mask (wholly kept); the
// others' grids carry the trim region as their SampleMask, and the hider
// tests every covered sample's (u, v).

#include <memory>

#include "primitives/primitive.h"

namespace primitives {

/// NuPatch nu uorder uknot umin umax nv vorder vknot vmin vmax.
struct NuPatch {
  /// Makes the primitive of a NuPatch request.
  static std::unique_ptr<Primitive> Create(const rib::Request& request, const PrimitiveSetup& setup,
                                           rib::DiagnosticSink& sink);
};

}  // namespace primitives
