#pragma once
// A per-sample test in a primitive's parameter space: the hider keeps a
// covered sample only when Keeps(u, v) holds at the (u, v) it interpolates
// there (trimmed NURBS). A grid without a mask keeps every covered sample.

namespace reyes {

/// Decides, from surface parameters, which covered samples a grid keeps.
class SampleMask {
 public:
  virtual ~SampleMask() = default;
  /// True when the surface point at parameters (u, v) is kept.
  virtual bool Keeps(float u, float v) const = 0;
};

}  // namespace reyes
