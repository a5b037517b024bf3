#pragma once
// The shaded grid: what the pipeline hands the hider after shading.
//
// A grid is (nu+1) x (nv+1) vertices, u fastest; vertex (i, j) is at index
// j * (nu + 1) + i. Micropolygon (i, j), 0 <= i < nu, 0 <= j < nv, is the
// quad of vertices (i, j) (i+1, j) (i+1, j+1) (i, j+1). Every per-vertex
// quantity is a separate float plane of (nu+1)*(nv+1) values (structure of
// arrays). The grid does not own its planes: they point into the pipeline's
// storage and must stay alive during Bucket::Insert.

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "reyes/core/sample_mask.h"

namespace hider {

/// How a micropolygon's colour varies across it (RI ShadingInterpolation).
enum class ShadingInterpolation {
  Constant,  ///< every micropolygon takes the values at its centre (the mean of its four vertices)
  Smooth,    ///< values interpolated across the micropolygon
};

/// One arbitrary output variable carried by a grid: `components` planes,
/// component c of vertex k at data[c * vertexCount + k].
struct GridAov {
  std::string name;       ///< the AOV's name as the displays ask for it ("N", "diffuse")
  int components = 1;     ///< 1 (float), 3 (color/point/vector/normal)
  const float* data = nullptr;
};

/// A grid after shading, in raster space, ready to be sampled.
struct ShadedGrid {
  int nu = 0;  ///< micropolygons along u (vertices: nu + 1)
  int nv = 0;  ///< micropolygons along v (vertices: nv + 1)
  const float* x = nullptr;   ///< raster x (pixels, 0 = left edge of the image)
  const float* y = nullptr;   ///< raster y (pixels, 0 = top edge, y down)
  const float* z = nullptr;   ///< camera-space depth, > 0 in front of the eye
  const float* ci[3] = {nullptr, nullptr, nullptr};  ///< Ci r g b, premultiplied by Oi
  const float* oi[3] = {nullptr, nullptr, nullptr};  ///< Oi r g b
  std::vector<GridAov> aovs;  ///< extra outputs; unnamed by the display = ignored
  bool matte = false;         ///< Matte: occludes, contributes nothing
  ShadingInterpolation interpolation = ShadingInterpolation::Smooth;
  /// Non-null: the grid is points. Vertex k is a disk of raster radius
  /// radius[k] centred at (x[k], y[k]) at depth z[k] with the vertex's Ci,
  /// Oi and AOVs; nu and nv only give the vertex count (nv is 0).
  const float* radius = nullptr;
  /// Null, or the trim test: a covered sample is kept only where
  /// mask->Keeps(u, v), with u, v interpolated from maskU, maskV like depth.
  const reyes::SampleMask* mask = nullptr;
  const float* maskU = nullptr;  ///< surface u per vertex (with mask)
  const float* maskV = nullptr;  ///< surface v per vertex (with mask)
  /// Motion blur. 0: the grid stands still at x, y, z. Else (>= 2) the
  /// raster position and depth of every vertex at each of motionKeys times
  /// keyTimes[0] = 0 < ... < keyTimes[motionKeys - 1] = 1 across the
  /// shutter: key q of vertex k at keyX[q * VertexCount() + k] (likewise
  /// keyY, keyZ; key 0 is x, y, z). A sample at time t sees every vertex
  /// interpolated linearly between the keys either side of t.
  int motionKeys = 0;
  const float* keyTimes = nullptr;
  const float* keyX = nullptr;
  const float* keyY = nullptr;
  const float* keyZ = nullptr;

  /// True when the grid moves during the shutter.
  bool Moving() const { return motionKeys >= 2 && keyTimes && keyX && keyY && keyZ; }
  /// Number of vertices, (nu+1)*(nv+1).
  std::size_t VertexCount() const { return std::size_t(nu + 1) * std::size_t(nv + 1); }
};

/// Owning storage for a ShadedGrid, for tests, benchmarks and simple callers:
/// fill the planes, then View() gives the non-owning grid.
struct ShadedGridStorage {
  int nu = 0, nv = 0;
  std::vector<float> x, y, z;
  std::vector<float> ci[3], oi[3];
  std::vector<std::pair<std::string, std::vector<float>>> aovData;  ///< name, planes
  std::vector<int> aovComponents;                                    ///< per aovData entry
  bool matte = false;
  ShadingInterpolation interpolation = ShadingInterpolation::Smooth;
  /// Points only (ShadedGrid::radius): raster radius per vertex; empty for micropolygon grids.
  std::vector<float> radius;
  std::shared_ptr<const reyes::SampleMask> mask;  ///< null, or the trim test (see ShadedGrid)
  std::vector<float> maskU, maskV;                ///< with mask: surface u, v per vertex
  /// Motion blur (see ShadedGrid::motionKeys): empty when the grid stands
  /// still; else the key times and keyTimes.size() planes of x, y, z each.
  std::vector<float> keyTimes, keyX, keyY, keyZ;

  /// Sizes every plane for nu x nv micropolygons (colour 0, opacity 1);
  /// empties radius.
  void Resize(int nuIn, int nvIn);
  /// Adds an AOV of `components` planes, zero-filled; returns its data.
  float* AddAov(const std::string& name, int components);
  /// Sets vertex k's colour (not premultiplied here: pass the premultiplied value).
  void SetColor(std::size_t k, float r, float g, float b);
  /// Sets vertex k's opacity.
  void SetOpacity(std::size_t k, float r, float g, float b);
  /// The non-owning view Bucket::Insert takes.
  ShadedGrid View() const;
};

}  // namespace hider
