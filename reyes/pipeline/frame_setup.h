#pragma once
// The hider's frame, displays and lens from a scene's options and camera,
// and the stretch of a matrix that bounds displacement: what a render sets
// up once before its buckets run (pipeline.cpp schedules them).

#include "hider/display.h"
#include "hider/frame.h"
#include "reyes/core/matrix4.h"
#include "reyes/core/space_table.h"
#include "reyes/options.h"

namespace reyes {

/// Largest factor by which the upper 3x3 of m stretches a vector (its
/// spectral norm: the root of the largest eigenvalue of A^T A, by power
/// iteration; exact for similarity transforms), never below the truth by
/// more than a rounding error.
double MaxStretch(const Matrix4& m);

/// The hider's description of a Display: its type in lower case, its mode
/// ("rgba" when none), float pixels when asked, and the Quantize of its
/// colour and depth.
hider::DisplaySpec ToDisplaySpec(const Display& d, const Options& options);

/// The matrices a "zfile"/"shadow" display stores: world to camera, and
/// world to screen normalised so that the image spans [-1,1] (y up).
void SetDepthMapMatrices(const SpaceTable& spaces, hider::DisplaySpec* spec);

/// The hider's frame from the options: resolution, crop window, pixel
/// samples, filter, clipping, opacity threshold, bucket size, exposure.
hider::FrameOptions ToFrameOptions(const Options& o);

/// DepthOfField with a perspective camera: the thin lens of radius
/// focallength / (2 fstop) at the eye. A lens point L (camera units, in the
/// plane z = 0) sees a point at depth z where the pinhole sees it plus
/// L * (1/focaldistance - 1/z) in units of x/z (the ray from L through the
/// point meets the focal plane there; the image distance cancels), which
/// the projection's raster scale turns into pixels.
void SetLens(const Options& o, const SpaceTable& spaces, hider::FrameOptions* f);

}  // namespace reyes
