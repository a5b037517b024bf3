#pragma once
// The OpenImageIO module. Everything the renderer does through OpenImageIO
// (reading texture, environment and shadow maps, making texture files) is
// built into the shared module `reyes_oiio`, which oiio/loader.h opens the
// first time a render needs it. A render that reads no map and makes none
// never maps OpenImageIO and the ~250 libraries it pulls in, whatever its
// displays (the TIFF and PNG ones write through libtiff and libpng,
// hider/image_file.h).
//
// The module exports one C symbol, kEntryPoint, returning the table below.
// The renderer and the module are built together from this header, so the
// table's C++ types may cross the boundary; `version` catches a module left
// over from another version of this header.

#include <memory>
#include <string>

namespace reyes_oiio {

/// What a map file holds, as the lookups need it.
struct MapInfo {
  int channels = 0;
  int fullX = 0, fullY = 0, fullWidth = 0, fullHeight = 0;  ///< the image (display window)
  int dataX = 0, dataY = 0, dataWidth = 0, dataHeight = 0;  ///< the pixels stored
  std::string textureFormat;  ///< OpenImageIO's "textureformat" ("Shadow", "LatLong Environment", ...)
  bool hasMatrices = false;   ///< worldToCamera and worldToScreen were stored
  float worldToCamera[16] = {};
  float worldToScreen[16] = {};
};

/// A map opened by a TextureCache, valid as long as the cache.
struct Map;

/// How one lookup filters.
struct LookupOptions {
  int firstChannel = 0;
  float sblur = 0, tblur = 0;    ///< blur in texture coordinates
  float swidth = 1, twidth = 1;  ///< filter width multipliers
  float fill = 0;                ///< value of the channels the map lacks
  /// Anisotropic: smart bicubic over the MIP levels; Trilinear: bilinear
  /// between two levels; Closest: the nearest texel of one level.
  enum class Filter { Anisotropic, Trilinear, Closest } filter = Filter::Anisotropic;
};

/// The maps of one render, read through one OpenImageIO TextureSystem with
/// its own cache. Every method may be called from every thread at once.
class TextureCache {
 public:
  virtual ~TextureCache() = default;
  /// Opens the file at path and describes it; null when it is not a
  /// readable image.
  virtual const Map* Open(const std::string& path, MapInfo* info) = 0;
  /// Filtered texture lookup at centre (s,t), with the footprint's two edge
  /// vectors du and dv (in s,t); false when the lookup fails.
  virtual bool Texture(const Map* map, const LookupOptions& options, const float centre[2], const float du[2],
                       const float dv[2], int nchannels, float* out) = 0;
  /// Filtered environment lookup along direction `centre` with edge vectors
  /// du and dv (x,y,z each).
  virtual bool Environment(const Map* map, const LookupOptions& options, const float centre[3], const float du[3],
                           const float dv[3], int nchannels, float* out) = 0;
  /// Channel `channel` of the texels [x0,x1) x [y0,y1) (data-window
  /// coordinates) of the finest level, as floats, row by row.
  virtual bool Texels(const Map* map, int channel, int x0, int x1, int y0, int y1, float* out) = 0;
};

/// How a texture file is made.
struct MakeSettings {
  std::string swrap = "black";  ///< "periodic", "clamp" or "black"
  std::string twrap = "black";
  std::string filter = "gaussian";  ///< RI filter name for the MIP levels
  float swidth = 2, twidth = 2;     ///< RI filter widths (see the README)
};

/// What MakeFromImage makes.
enum class MakeMode { Texture, LatLong };

/// The version of the table below; bump it with any change to this header.
inline constexpr int kModuleVersion = 2;

/// The module's functions. Failures return false (or null) with *error set.
struct Module {
  int version = kModuleVersion;
  /// A texture cache with its own OpenImageIO TextureSystem.
  std::unique_ptr<TextureCache> (*createTextureCache)();
  /// A texture (MakeTexture) or lat-long environment map of image `in` at `out`.
  bool (*makeFromImage)(MakeMode mode, const std::string& in, const std::string& out, const MakeSettings& settings,
                        std::string* error);
  /// A lat-long environment map resampled from six cube faces (px nx py ny pz nz).
  bool (*makeCubeFace)(const std::string faces[6], const std::string& out, float fovDegrees,
                       const MakeSettings& settings, std::string* error);
  /// A shadow map of a depth image holding the worldtocamera/worldtoscreen matrices.
  bool (*makeShadow)(const std::string& in, const std::string& out, std::string* error);
  /// The OpenImageIO filter of an RI filter name ("" when there is none).
  std::string (*filterName)(const std::string& riName);
};

/// The name of the module's one exported function, `const Module* F()`.
inline constexpr const char* kEntryPoint = "reyes_oiio_module";

}  // namespace reyes_oiio
