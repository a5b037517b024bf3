#pragma once
// Reference images computed from closed forms, independent of the renderer.
//
// A scene describes its continuous image I(x, y) (RGBA, premultiplied, in
// raster coordinates) and can bound I over any rectangle. The reference of
// a pixel is the filter-weighted mean of I over the filter's support,
// integrated numerically (midpoint rule on a fine grid, refined 16 times
// more finely in the cells an edge crosses). Because the
// renderer takes one jittered sample in each 1/n x 1/n stratum of every
// pixel and divides by the summed weights, its value must lie between the
// smallest and largest weighted mean that any choice of sample positions
// could give: [lo, hi] below. Both bounds are computed from the per-stratum
// range of I (over the stratum widened by `dilation` pixels, which allows
// for micropolygon approximation and shading held across a micropolygon)
// and the per-stratum range of the filter weight.

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace reference {

using Rgba = std::array<double, 4>;

/// A continuous image known in closed form.
class AnalyticImage {
 public:
  virtual ~AnalyticImage() = default;
  /// I at raster point (x, y).
  virtual Rgba At(double x, double y) const = 0;
  /// Per-channel bounds of I over [x0, x1] x [y0, y1].
  virtual void Range(double x0, double y0, double x1, double y1, Rgba* lo, Rgba* hi) const = 0;
  /// True if an edge (a discontinuity of I) may cross [x0, x1] x [y0, y1].
  virtual bool Edge(double x0, double y0, double x1, double y1) const = 0;
};

/// A separable pixel filter, written here from RISpec 3.2 appendix E.
struct Filter {
  enum Kind { Box, Gaussian } kind = Gaussian;
  double width = 2.0;  ///< full width in pixels (same in x and y)
  /// The filter at offset (dx, dy) from the pixel centre.
  double Weight(double dx, double dy) const;
  /// Bounds of the weight over offsets [x0, x1] x [y0, y1] from the centre.
  void WeightRange(double x0, double x1, double y0, double y1, double* lo, double* hi) const;
  /// The RIB request that selects this filter.
  std::string Rib() const;
};

/// Reference, lower and upper bound images, RGBA, row by row.
struct ReferenceImages {
  int width = 0, height = 0;
  std::vector<float> ref, lo, hi;  ///< 4 floats a pixel
};

/// How the renderer samples the scene.
struct Sampling {
  int pixelSamples = 4;       ///< n: n x n jittered strata per pixel
  Filter filter;              ///< the pixel filter
  double dilation = 0.05;     ///< pixels by which each stratum's value range is widened
  int supersample = 16;       ///< integration points per pixel side for the reference
};

/// Computes the reference and its sampling bounds.
ReferenceImages ComputeReference(const AnalyticImage& image, int width, int height, const Sampling& sampling);

/// One analytic test scene: RIB that renders it and the closed form.
struct AnalyticScene {
  std::string name;
  std::string description;
  int width = 64, height = 64;
  std::string rib;                       ///< the world and camera, without Display/PixelSamples/ShadingRate
  std::shared_ptr<AnalyticImage> image;  ///< the closed form
  double shadingRate = 1.0;
  double dilation = 0.05;                ///< see Sampling::dilation
  Filter filter;
};

/// The analytic scenes. `variant` perturbs a scene deliberately (0 = the
/// true scene): 1 = the matte sphere with Kd 0.95 in the RIB but not in the
/// closed form, a disk 0.3 pixels larger, squares shifted by 0.3 pixels,
/// composites with one opacity off by 0.05. Tests use the variants to show
/// the bounds catch wrong shading and wrong coverage.
std::vector<AnalyticScene> AnalyticScenes(int variant = 0);

/// Full RIB for a scene: Display (float EXR at `imagePath`), PixelSamples,
/// ShadingRate, the filter, then the scene.
std::string SceneRib(const AnalyticScene& scene, int pixelSamples, const std::string& imagePath);

}  // namespace reference
