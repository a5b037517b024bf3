#pragma once
// What of a shaded grid is left out of the image (micropolygons facing
// away, behind the eye or with non-finite values; points that cannot be
// drawn), the runs of what is kept, and a projected grid's raster bound in
// front of the eye and under depth of field.

#include <cstdint>
#include <memory>
#include <vector>

#include "hider/frame.h"
#include "hider/shaded_grid.h"
#include "reyes/core/grid.h"

namespace reyes {

/// The micropolygons of a shaded grid to leave out of the image (nu * nv
/// flags, u fastest), and how many.
struct DroppedMicropolygons {
  std::vector<uint8_t> drop;
  uint64_t count = 0;
};

/// Sides 1 on a grid that partly faces away: flags the micropolygons whose
/// four vertices face away from the eye.
void DropBackfacing(const Grid& grid, bool perspective, DroppedMicropolygons& out);

/// Flags the micropolygons of an nu x nv grid that touch a vertex flagged
/// in `bad` ((nu+1)*(nv+1) flags).
void DropTouching(const std::vector<uint8_t>& bad, int nu, int nv, DroppedMicropolygons& out);

/// A grid spanning the eye plane: flags the micropolygons with a vertex on or
/// behind it (z <= eyeEpsilon), which cannot be projected.
void DropBehindEye(const Grid& grid, double eyeEpsilon, DroppedMicropolygons& out);

/// Whether each vertex of a moving grid reaches the eye plane (depth <=
/// eyeEpsilon) at one of its motion keys; empty when none does.
std::vector<uint8_t> KeysBehindEye(const hider::ShadedGridStorage& shaded, double eyeEpsilon);

/// Flags the micropolygons with a vertex whose colour, opacity or raster
/// position is NaN or infinite (a shader that divided by zero, took the log
/// of 0, ...): such samples would poison every pixel their filter reaches.
/// Returns the number of such vertices.
uint64_t DropNonFinite(const hider::ShadedGridStorage& shaded, DroppedMicropolygons& out);

/// The runs of kept micropolygons of each row as one-row grids (copies of
/// the same vertices, so they stay watertight); a single empty grid when
/// every micropolygon is dropped.
std::vector<std::shared_ptr<const hider::ShadedGridStorage>> KeptRuns(const hider::ShadedGridStorage& shaded,
                                                                      const DroppedMicropolygons& dropped);

/// A points grid: the disks that cannot be drawn get radius 0 (cover
/// nothing): behind the eye plane (perspective, z <= eyeEpsilon, at shutter
/// open or at a motion key), or with a
/// non-finite position, radius, colour or opacity. Returns how many had a
/// non-finite value.
uint64_t DropPoints(const Grid& grid, double eyeEpsilon, bool perspective, hider::ShadedGridStorage& shaded);

/// The raster bound of the vertices of a projected grid that lie in front of
/// the eye plane (z > eyeEpsilon); an empty bound when none does.
void FrontRasterBound(const Grid& grid, const hider::ShadedGridStorage& shaded, double eyeEpsilon, float* x0,
                      float* y0, float* x1, float* y1);

/// Depth of field: grows the raster bound of a projected grid by the
/// largest circle of confusion of its vertices in front of the eye (at
/// every motion key).
void GrowByLens(const hider::FrameOptions& fo, const hider::ShadedGridStorage& shaded, double eyeEpsilon,
                float* x0, float* y0, float* x1, float* y1);

}  // namespace reyes
