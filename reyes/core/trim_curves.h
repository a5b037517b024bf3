#pragma once
// The arrays of one TrimCurve request, as RI lists them (the graphics state
// holds them; NuPatch flattens them into a trim region).

#include <vector>

namespace reyes {

/// One TrimCurve request (all loops), as RI lists it.
struct TrimCurves {
  std::vector<int> curvesPerLoop;  ///< ncurves per loop
  std::vector<int> order;
  std::vector<float> knot;
  std::vector<float> min, max;
  std::vector<int> n;
  std::vector<float> u, v, w;
};

}  // namespace reyes
