#pragma once
// Texture, environment and shadow maps for the shading runtime, read through
// one OpenImageIO TextureSystem per render. The interpreter's built-ins
// (slvm/vm/builtins_texture.cpp) give the filter region of each lookup; this
// class turns it into OpenImageIO's filter footprint (texture, environment)
// or filters a depth map itself (shadow: OpenImageIO has no shadow lookup).
// It is thread-safe: every thread may call every method at once.
// OpenImageIO is the module of oiio/module.h, loaded when the first map file
// is opened (a render that reads no map never loads it).

#include "slvm/vm/renderer_services.h"

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace slvm::texture {

/// The maps one render reads: names resolved once through the texture search
/// path, files opened once and shared by all threads.
class TextureSystem {
public:
    /// Receives the message saying why OpenImageIO cannot be loaded, once.
    using ErrorHandler = std::function<void(const std::string&)>;
    /// searchPath: colon-separated directories tried, in order, for a name
    /// that is not found as given ("" = only as given). onError is called
    /// (from the thread that first opens a map) when OpenImageIO cannot be
    /// loaded; without it the message goes to stderr. Every map then reads
    /// as missing.
    explicit TextureSystem(const std::string& searchPath = "", ErrorHandler onError = {});
    ~TextureSystem();
    TextureSystem(const TextureSystem&) = delete;
    TextureSystem& operator=(const TextureSystem&) = delete;

    /// Filtered lookup over the st quadrilateral (s0,t0 .. s3,t3, in the
    /// order of the built-ins: (-u,-v), (+u,-v), (+u,+v), (-u,+v)); writes
    /// nchannels values from channel params.firstChannel. Channels the map
    /// lacks get params.fill. False (and every value = fill) when the map
    /// cannot be read.
    bool Texture(std::string_view name, const vm::TextureParams& params, const float st[8], int nchannels,
                 float* out);
    /// Lookup of an environment map over four directions (x,y,z each, in the
    /// space the map was made in, usually "world").
    bool Environment(std::string_view name, const vm::TextureParams& params, const float dirs[12], int nchannels,
                     float* out);
    /// Fraction in shadow of the quadrilateral of four world-space points
    /// (percentage-closer filtering of the depth map, params.samples
    /// samples, a point is shadowed when its depth minus params.bias exceeds
    /// the map's). Every out value gets the fraction; 0 when the map cannot
    /// be read.
    bool Shadow(std::string_view name, const vm::TextureParams& params, const float worldPoints[12], int nchannels,
                float* out);
    /// textureinfo(): "exists" (float 1), "resolution" (float[2]), "type"
    /// (string "texture", "shadow" or "environment"), "channels" (float),
    /// "viewingmatrix" (world to the map's camera) and "projectionmatrix"
    /// (world to the map's screen, the image spanning [-1,1] in x and y),
    /// the last two only for maps that store them.
    bool TextureInfo(std::string_view name, std::string_view dataname, vm::QueryValue& out);
    /// The file a name resolves to, or "" when none is found.
    std::string Resolve(std::string_view name);

    struct Impl;  ///< the OpenImageIO texture cache and the resolved names

private:
    std::unique_ptr<Impl> impl_;
};

/// Renderer services for tools and tests: the default services (every space
/// is "current", so world = current) with texture lookups through a
/// TextureSystem; each distinct warning is kept once in `warnings` and
/// printed to stderr unless printWarnings is false.
class TexturedServices : public vm::DefaultRendererServices {
public:
    explicit TexturedServices(TextureSystem& textures) : textures_(textures) {}
    /// When false, warnings are only collected.
    bool printWarnings = true;

    bool Texture(std::string_view name, const vm::TextureParams& params, const float st[8], int nchannels,
                 float* out) override;
    bool Environment(std::string_view name, const vm::TextureParams& params, const float dirs[12], int nchannels,
                     float* out) override;
    bool Shadow(std::string_view name, const vm::TextureParams& params, const float pts[12], int nchannels,
                float* out) override;
    bool TextureInfo(std::string_view name, std::string_view dataname, vm::QueryValue& out) override;
    void Warning(std::string_view text) override;

private:
    TextureSystem& textures_;
};

/// Converts the four current-space points of a shadow lookup to world space.
void PointsToWorld(const vm::Mat4& currentToWorld, const float pts[12], float world[12]);

} // namespace slvm::texture
