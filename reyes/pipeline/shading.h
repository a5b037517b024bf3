#pragma once
// Running the SL shaders of a primitive over its diced grids: the per-render
// shader library, the renderer services the interpreter calls back into, the
// shader instances bound to each primitive and the per-thread grid shader.

#include <map>
#include <memory>
#include <optional>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "hider/shaded_grid.h"
#include "reyes/core/grid.h"
#include "reyes/scene.h"
#include "rib/request.h"
#include "slvm/texture/texture_system.h"
#include "slvm/vm/shading_grid.h"

namespace reyes {

/// The shaders of one render: each name is looked up once in the "shader"
/// search path (NAME.slo first, then NAME.sl compiled), thread-safe; the
/// prepared shaders are shared read-only. A name that is not found or does
/// not compile is reported once (an error) and gives nullptr from then on.
class ShaderLibrary {
 public:
  ShaderLibrary(const Options& options, rib::DiagnosticSink& sink);
  /// The shader called name, or nullptr (reported once per name).
  std::shared_ptr<const slvm::vm::Shader> Find(const std::string& name, const rib::Location& loc);

 private:
  std::shared_ptr<const slvm::vm::Shader> Load(const std::string& name, std::string* error);

  std::vector<std::string> dirs_;
  rib::DiagnosticSink& sink_;
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const slvm::vm::Shader>> shaders_;
};

/// Reports each distinct message once, from any thread.
class OnceReporter {
 public:
  explicit OnceReporter(rib::DiagnosticSink& sink) : sink_(sink) {}
  void Warning(const rib::Location& loc, const std::string& message);
  void Error(const rib::Location& loc, const std::string& message);

 private:
  rib::DiagnosticSink& sink_;
  std::mutex mutex_;
  std::set<std::string> seen_;
};

/// Builds an instance of shader for binding: parameter values from the RIB
/// list by name, converted to the parameter's type (points, vectors and
/// normals from "shader" space to "current"); mismatches are warned about.
slvm::vm::ShaderInstance MakeInstance(std::shared_ptr<const slvm::vm::Shader> shader,
                                      const ShaderBinding& binding, OnceReporter& report);

/// What runs on every grid of one scene primitive.
struct PrimitiveShading {
  const slvm::vm::ShaderInstance* surface = nullptr;       ///< null: fallback shading
  const slvm::vm::ShaderInstance* displacement = nullptr;
  const slvm::vm::ShaderInstance* atmosphere = nullptr;
  std::vector<const slvm::vm::ShaderInstance*> lights;
  std::vector<std::unique_ptr<slvm::vm::ShaderInstance>> owned;  ///< surface/displacement/atmosphere
  Matrix4 cameraFromObject;
  const NamedSpaces* scoped = nullptr;
  const Attributes* attributes = nullptr;  ///< answers attribute() (the scene outlives the render)
  bool flipNormals = false;
  bool readsDerivatives = false;
  float time = 0.0f;   ///< the "time" global: shutter open
  float dtime = 0.0f;  ///< "dtime": the shutter's length when the primitive moves, else 0
  /// Moving primitives: camera space at shutter open to camera space at
  /// close; dPdtime = (P at close - P at open) / dtime (the mean velocity
  /// over the shutter, of the undisplaced surface).
  std::optional<Matrix4> closeFromOpen;
  /// Adds the grid fields (and primitive variables) the shaders read.
  void AddFields(GridFields& fields) const;
};

/// The renderer services of one thread: named spaces from the scene's
/// SpaceTable and the primitive being shaded; texture, environment and
/// shadow maps from the render's TextureSystem (none: lookups give the fill
/// value and nothing is in shadow).
class SceneServices : public slvm::vm::RendererServices {
 public:
  SceneServices(const Scene& scene, OnceReporter& report, slvm::texture::TextureSystem* textures = nullptr)
      : scene_(scene), report_(report), textures_(textures) {}
  LocalSpaces local;  ///< the primitive (and surface shader) being shaded
  const Attributes* attributes = nullptr;  ///< the attributes of the primitive being shaded

  bool CurrentToSpace(std::string_view space, float time, slvm::vm::Mat4& m) override;
  void Clipping(float& hither, float& yon) override;
  bool Texture(std::string_view name, const slvm::vm::TextureParams& params, const float st[8],
               int nchannels, float* out) override;
  bool Environment(std::string_view name, const slvm::vm::TextureParams& params, const float dirs[12],
                   int nchannels, float* out) override;
  bool Shadow(std::string_view name, const slvm::vm::TextureParams& params, const float pts[12],
              int nchannels, float* out) override;
  bool TextureInfo(std::string_view name, std::string_view dataname, slvm::vm::QueryValue& out) override;
  /// attribute(): "ShadingRate", "Sides", "Matte", "GeometricApproximation"
  /// (flatness) and "GeometricApproximation:TYPE", "identifier:name",
  /// "displacementbound:sphere" / ":coordinatesystem", "user:NAME".
  bool Attribute(std::string_view name, slvm::vm::QueryValue& out) override;
  /// option(): "Format", "FrameAspectRatio", "CropWindow", "DepthOfField",
  /// "Shutter", "Clipping", "user:NAME".
  bool Option(std::string_view name, slvm::vm::QueryValue& out) override;
  void Print(std::string_view text) override;
  void Warning(std::string_view text) override;

 private:
  const Scene& scene_;
  OnceReporter& report_;
  slvm::texture::TextureSystem* textures_;
};

/// The per-thread state that shades grids.
class GridShader {
 public:
  GridShader(const Scene& scene, OnceReporter& report, slvm::texture::TextureSystem* textures = nullptr)
      : services_(scene, report, textures), grid_(services_), report_(report), scene_(scene) {}
  /// Runs displacement, lights, surface and atmosphere over grid (moving its
  /// P and N when displaced). Returns true when the displacement left
  /// `bound` (camera-space radius; negative: no check). Ci/Oi stay in the
  /// shading grid for CopyColors.
  bool Shade(Grid& grid, const PrimitiveShading& ps, bool perspective, double bound);
  /// Copies Ci and Oi of the last Shade into out (sized to the grid).
  void CopyColors(hider::ShadedGridStorage& out);
  /// Copies `components` planes of the value called name after the last
  /// Shade into dst: an output parameter of the atmosphere, surface or
  /// displacement shader, else a global the shading grid holds. False when
  /// there is none.
  bool FetchAov(const std::string& name, int components, const PrimitiveShading& ps, float* dst);
  /// Counts the interpreter's work into profile from now on (null: stop counting).
  void SetProfile(slvm::vm::Profile* profile) { grid_.options.profile = profile; }

 private:
  SceneServices services_;
  slvm::vm::ShadingGrid grid_;
  OnceReporter& report_;
  const Scene& scene_;
};

}  // namespace reyes
