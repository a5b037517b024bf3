#pragma once
// Making texture files (the RI MakeTexture, MakeLatLongEnvironment,
// MakeCubeFaceEnvironment and MakeShadow requests) with OpenImageIO's
// make_texture: tiled, MIP-mapped files the TextureSystem reads quickly.
// OpenImageIO is the module of oiio/module.h, loaded by the first call; when
// it cannot be loaded every function fails with *error saying so.

#include <string>

#include "oiio/module.h"

namespace slvm::texture {

/// How a texture file is made.
using MakeSettings = reyes_oiio::MakeSettings;

/// Makes a texture map of image `in` at `out`; false with *error set on failure.
bool MakeTextureFile(const std::string& in, const std::string& out, const MakeSettings& settings,
                     std::string* error);
/// Makes a latitude-longitude environment map (RenderMan convention: +z up,
/// t = 0 at +z, the centre of the image looking along +y).
bool MakeLatLongFile(const std::string& in, const std::string& out, const MakeSettings& settings,
                     std::string* error);
/// Makes a latitude-longitude environment map from six cube faces in the
/// order px, nx, py, ny, pz, nz, each rendered with field of view fov
/// (degrees, at least 90) looking from the centre along its axis.
bool MakeCubeFaceFile(const std::string faces[6], const std::string& out, float fovDegrees,
                      const MakeSettings& settings, std::string* error);
/// Makes a shadow map of a depth image written by the "zfile"/"shadow"
/// display (which stores the world-to-camera and world-to-screen matrices).
bool MakeShadowFile(const std::string& in, const std::string& out, std::string* error);

/// The OpenImageIO filter for an RI filter name ("" when there is none).
std::string OiioFilterName(const std::string& riName);

} // namespace slvm::texture
