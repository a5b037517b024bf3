#pragma once
// A transform with motion keyframes (MotionBegin/End around transforms).

#include <vector>

#include "reyes/core/matrix4.h"

namespace reyes {

/// A transform sampled at motion times; a static one has a single key and no times.
struct MovingTransform {
  std::vector<float> times;   ///< one per key when moving; empty when static
  std::vector<Matrix4> keys{Matrix4()};  ///< never empty

  /// A static transform.
  static MovingTransform Static(const Matrix4& m) {
    MovingTransform t;
    t.keys[0] = m;
    return t;
  }
  /// True when the transform has more than one key.
  bool IsMoving() const { return keys.size() > 1; }
  /// The key at the first motion time (the only one when static).
  const Matrix4& First() const { return keys.front(); }
  /// The transform at `time`: the keys either side interpolated element by
  /// element (so a transformed point moves linearly between key times, as
  /// in PRMan), the first or last key outside the motion times.
  Matrix4 At(double time) const {
    if (!IsMoving() || times.size() != keys.size() || !(time > times.front())) return keys.front();
    if (!(time < times.back())) return keys.back();
    size_t k = 0;
    while (k + 2 < times.size() && time >= times[k + 1]) ++k;
    const double span = double(times[k + 1]) - double(times[k]);
    const double w = span > 0.0 ? (time - double(times[k])) / span : 0.0;
    if (w <= 0.0) return keys[k];
    if (w >= 1.0) return keys[k + 1];
    Matrix4 m;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) m(r, c) = (1.0 - w) * keys[k](r, c) + w * keys[k + 1](r, c);
    return m;
  }
};

}  // namespace reyes
