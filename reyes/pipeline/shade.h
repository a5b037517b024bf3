#pragma once
// The fallback shading of grids whose shader is missing, and the projection
// of shaded grids into raster space for the hider.

#include <vector>

#include "hider/shaded_grid.h"
#include "reyes/core/grid.h"
#include "reyes/core/matrix4.h"

namespace reyes {

/// What the built-in fallback shading computes.
enum class FallbackSurface {
  Constant,  ///< Ci = Os * Cs (the "constant" shader)
  Facing,    ///< Ci = Os * Cs * |N . I| (every other surface, until shaders run)
};

/// The grid fields the fallback shading reads.
GridFields FallbackShadingFields();

/// Shades `grid` (camera space) into the Ci/Oi planes of `out` (already sized).
/// `perspective` says whether I runs from the eye to P or along +z.
void ShadeFallback(const Grid& grid, FallbackSurface kind, bool perspective,
                   hider::ShadedGridStorage& out);

/// Projects P of `grid` into raster x, y and camera depth z of `out`
/// (resized to the grid), and its trim mask with the u, v planes it reads;
/// returns the raster bound in *x0..*y1. A points grid also gets out.radius:
/// half its width in raster pixels at the point's depth (round disks), and
/// the bound holds the disks.
void ProjectGrid(const Grid& grid, const Matrix4& rasterFromCamera, hider::ShadedGridStorage& out,
                 float* x0, float* y0, float* x1, float* y1);

/// Motion blur: after ProjectGrid, the raster position and depth of every
/// vertex at each motion key (keyTimes across the shutter; keyP[q] the
/// camera-space P planes of the grid at key q >= 1, key 0 being grid.P)
/// into out's key planes, and the raster bound *x0..*y1 grown to hold them
/// (a points grid: with its radii). Positions at or behind the eye plane
/// (depth <= eyeEpsilon, perspective) are left out of the bound; the
/// pipeline drops what touches them.
void ProjectMotion(const Grid& grid, const Matrix4& rasterFromCamera, const std::vector<float>& keyTimes,
                   const std::vector<std::vector<float>>& keyP, bool perspective, double eyeEpsilon,
                   hider::ShadedGridStorage& out, float* x0, float* y0, float* x1, float* y1);

/// True when every vertex of `grid` faces away from the eye (Ng, or N when
/// Ng was not diced, points away from I); Sides 1 culls such grids.
bool AllBackfacing(const Grid& grid, bool perspective);

}  // namespace reyes
