#pragma once
// Scene headers and image comparisons shared by the stability tests. Scenes
// render in-process through tests/pipeline/render_rib.h.

#include <cmath>
#include <string>

#include "tests/pipeline/render_rib.h"

namespace stability {

using pipelinetest::RenderedImage;
using pipelinetest::RenderRib;

constexpr double kPi = 3.14159265358979323846;

/// size x size pixels, orthographic: the screen window [-1, 1]^2 spans the
/// image, so a pixel is 2 / size screen units. 4x4 samples, box filter of
/// one pixel: alpha summed over the image is the covered area in pixels.
inline std::string OrthoHeader(int size, const std::string& extra = "") {
  return "Format " + std::to_string(size) + " " + std::to_string(size) +
         " 1\nPixelSamples 4 4\nPixelFilter \"box\" 1 1\nProjection \"orthographic\"\n" + extra;
}

/// The same with a perspective camera of the given field of view.
inline std::string PerspectiveHeader(int size, double fov, const std::string& extra = "") {
  return "Format " + std::to_string(size) + " " + std::to_string(size) +
         " 1\nPixelSamples 4 4\nPixelFilter \"box\" 1 1\nProjection \"perspective\" \"fov\" [" +
         std::to_string(fov) + "]\n" + extra;
}

/// Raster coordinates (y down) to screen coordinates (y up) of a square image.
inline double ScreenX(double rasterX, int size) { return rasterX / size * 2.0 - 1.0; }
inline double ScreenY(double rasterY, int size) { return 1.0 - rasterY / size * 2.0; }

/// True when every channel of every pixel is finite.
inline bool AllFinite(const RenderedImage& image) {
  for (float v : image.rgba)
    if (!std::isfinite(v)) return false;
  return true;
}

/// Differences between two images of the same size (all four channels).
struct ImageDifference {
  double maxAbs = 0.0;
  double rms = 0.0;
  int pixelsOver = 0;  ///< pixels with some channel differing by more than the threshold
};

inline ImageDifference Compare(const RenderedImage& a, const RenderedImage& b, double threshold) {
  ImageDifference d;
  double sum = 0.0;
  for (size_t p = 0; p * 4 < a.rgba.size() && p * 4 < b.rgba.size(); ++p) {
    bool over = false;
    for (size_t c = 0; c < 4; ++c) {
      double e = std::abs(double(a.rgba[p * 4 + c]) - double(b.rgba[p * 4 + c]));
      if (!(e <= d.maxAbs)) d.maxAbs = e;  // NaN sticks
      sum += e * e;
      over = over || !(e <= threshold);
    }
    if (over) ++d.pixelsOver;
  }
  d.rms = a.rgba.empty() ? 0.0 : std::sqrt(sum / double(a.rgba.size()));
  return d;
}

}  // namespace stability
