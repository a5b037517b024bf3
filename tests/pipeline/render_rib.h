#pragma once
// In-process rendering for tests: RIB text through reyes::Context and the
// pipeline into an image buffer (no display is opened), with the render's
// statistics and diagnostics. Shared by tests/pipeline and tests/stability.

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "reyes/pipeline/pipeline.h"

namespace pipelinetest {

/// The last frame a RIB stream rendered: r g b a and Z per pixel, rows top
/// to bottom, with what the render reported.
struct RenderedImage {
  int width = 0, height = 0;
  std::vector<float> rgba;
  std::vector<float> depth;        ///< the Z channel
  reyes::RenderStats stats;
  std::vector<std::string> lines;  ///< every diagnostic, in order
  int errors = 0;                  ///< diagnostics that were errors
  int renders = 0;                 ///< world blocks rendered

  float At(int x, int y, int c) const { return rgba[(size_t(y) * size_t(width) + size_t(x)) * 4 + size_t(c)]; }
  float Alpha(int x, int y) const { return At(x, y, 3); }
  float Red(int x, int y) const { return At(x, y, 0); }
  /// Sum of alpha over the image: the covered area in pixels.
  double AlphaSum() const;
  /// The number of diagnostics containing `text`.
  int Mentions(const std::string& text) const;
  /// The first diagnostic, or "".
  std::string FirstLine() const { return lines.empty() ? std::string() : lines.front(); }
};

/// How to render.
struct RenderOptions {
  int threads = 2;                                 ///< TBB workers (more than the cores is allowed)
  std::string shaderPath;                          ///< searched before the standard shaders
  slvm::vm::Profile* profile = nullptr;            ///< RenderSettings::profile
  std::function<void(const reyes::Grid&)> onGrid;  ///< RenderSettings::onGrid
  bool writeDisplays = false;                      ///< also write the RIB's Displays (shadow passes)
  bool occlusionCulling = true;                    ///< RenderSettings::occlusionCulling
  bool dicingRatio = true;                         ///< RenderSettings::dicingRatio
  int shadeBatch = 2;                              ///< RenderSettings::shadeBatch
  bool overrideCrop = false;                       ///< RenderSettings::overrideCrop and cropWindow
  float cropWindow[4] = {0, 1, 0, 1};
};

/// Renders every world block of `rib` (file name "test.rib") with the
/// standard shaders on the default search path; the last frame is kept.
RenderedImage Render(const std::string& rib, const RenderOptions& how = {});

/// Render(), expecting (gtest) no errors and exactly one world block rendered.
RenderedImage RenderClean(const std::string& rib, const RenderOptions& how = {});

/// Render() with `threads` TBB workers and nothing else changed.
inline RenderedImage RenderRib(const std::string& rib, int threads = 2) {
  RenderOptions how;
  how.threads = threads;
  return Render(rib, how);
}

/// A RIB number: `v` with nine significant digits (a float reads back exactly).
std::string Num(double v);

/// Writes SL sources (file name, text) into the directory `name` under the
/// test's temporary directory; returns that directory (for RenderOptions::shaderPath).
std::string ShaderDir(const std::string& name, const std::vector<std::pair<std::string, std::string>>& files);

/// The pixels whose centre and four corners pushed out by `margin` pixels
/// all satisfy region(x, y) (raster coordinates) and whose alpha satisfies
/// bad(alpha).
template <class Region, class Bad>
int CountDeepPixels(const RenderedImage& image, double margin, Region region, Bad bad) {
  int count = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const double cx = x + 0.5, cy = y + 0.5;
      const bool deep = region(cx, cy) && region(cx - margin, cy - margin) && region(cx + margin, cy - margin) &&
                        region(cx - margin, cy + margin) && region(cx + margin, cy + margin);
      if (deep && bad(image.Alpha(x, y))) ++count;
    }
  return count;
}

/// Pixels at least `margin` inside the silhouette that are not fully covered.
template <class Inside>
int HolesInside(const RenderedImage& image, double margin, Inside inside) {
  return CountDeepPixels(image, margin, inside, [](float alpha) { return alpha < 1.0f; });
}

/// Pixels at least `margin` outside the silhouette that show any coverage.
template <class Inside>
int SpillsOutside(const RenderedImage& image, double margin, Inside inside) {
  return CountDeepPixels(image, margin, [&](double x, double y) { return !inside(x, y); },
                         [](float alpha) { return alpha > 0.0f; });
}

}  // namespace pipelinetest
