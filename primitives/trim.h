#pragma once
// Trim regions of NuPatch: the loops of a TrimCurve request, flattened once
// per primitive into closed polylines in (u, v), and the odd (even-odd
// crossing) rule over all loops. A point inside an odd number of loops is
// "inside"; with Attribute "trimcurve" "sense" "inside" (the default) the
// inside is kept, with "outside" it is removed. Curves are rational NURBS
// in homogeneous (u, v, w): the point is (u/w, v/w).
//
// Flattening: each non-empty knot span of a curve's [min, max] is cut into
// 8 pieces, each halved while its midpoint lies farther than `tolerance`
// from its chord (at most 12 halvings, at most 2^20 points per region), so
// the polyline stays within about `tolerance` of the curve. Point tests use
// the edges listed per horizontal band of the region's bound (a few edges
// per band), so a test costs a handful of crossings.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "reyes/core/sample_mask.h"
#include "reyes/core/trim_curves.h"

namespace primitives {

/// The flattened trim loops of a NuPatch (a SampleMask for the hider).
class TrimRegion final : public reyes::SampleMask {
 public:
  /// How a parameter rectangle lies against the loops.
  enum class Cover { Kept, Removed, Partial };

  /// Checks a TrimCurve request's arrays: sizes, orders, knots, finite
  /// values, positive weights, ranges, and that every loop closes; false
  /// with a message in *error.
  static bool Check(const reyes::TrimCurves& curves, std::string* error);
  /// Flattens checked curves (see file comment); keepInside: the sense is "inside".
  static std::shared_ptr<const TrimRegion> Build(const reyes::TrimCurves& curves, bool keepInside,
                                                 double tolerance);

  bool Keeps(float u, float v) const override { return KeepsPoint(u, v); }
  /// Keeps() in double.
  bool KeepsPoint(double u, double v) const { return Inside(u, v) == keepInside_; }
  /// True when (u, v) is inside an odd number of loops.
  bool Inside(double u, double v) const;
  /// Kept or Removed when no loop edge meets [u0,u1] x [v0,v1] (its centre
  /// decides), else Partial.
  Cover Classify(double u0, double u1, double v0, double v1) const;
  /// Polyline edges over all loops.
  size_t EdgeCount() const { return edges_.size(); }

 private:
  struct Edge {
    double u0, v0, u1, v1;
  };
  void Index();
  int Band(double v) const;
  template <class Visit>
  void ForBands(double v0, double v1, Visit visit) const;

  std::vector<Edge> edges_;
  bool keepInside_ = true;
  double lowU_ = 0, lowV_ = 0, highU_ = 0, highV_ = 0;  // bound of the edges
  int bands_ = 1;
  double bandHeight_ = 1;
  std::vector<uint32_t> bandStart_, bandEdges_;  // edges of band b: bandEdges_[bandStart_[b] .. bandStart_[b+1])
};

}  // namespace primitives
