#pragma once
// Helpers shared by the hider tests: grid builders and a serial renderer.

#include <functional>
#include <vector>

#include "hider/bucket.h"
#include "hider/frame.h"
#include "hider/shaded_grid.h"

namespace hidertest {

/// An axis-aligned rectangle [x0, x1] x [y0, y1] at depth z as an nu x nv grid,
/// constant colour (already premultiplied) and opacity.
hider::ShadedGridStorage Rectangle(float x0, float y0, float x1, float y1, float z, int nu, int nv,
                                   const float color[3], const float opacity[3]);

/// A filled disk as a polar grid (nu around, nv from the centre out).
hider::ShadedGridStorage PolarDisk(double cx, double cy, double radius, int nu, int nv);

/// A full-image render: every bucket in `order` (all buckets in raster
/// order when empty), every grid inserted into each. Returns the crop
/// window's pixels, frame channel layout, rows top down.
std::vector<float> RenderImage(const hider::Frame& frame, const std::vector<hider::ShadedGrid>& grids,
                               const std::vector<int>& order = {});

/// Channel c of pixel (x, y) of an image RenderImage returned.
float PixelOf(const hider::Frame& frame, const std::vector<float>& image, int x, int y, int c);

/// An xres x yres frame of samples x samples per pixel and a 1 x 1 box
/// filter (each pixel the plain mean of its own samples).
hider::FrameOptions BoxOptions(int xres, int yres, int samples);

/// Views of storages.
std::vector<hider::ShadedGrid> Views(const std::vector<hider::ShadedGridStorage>& storages);

}  // namespace hidertest
