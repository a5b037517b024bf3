#pragma once
// The parts of the OpenImageIO module (built only into reyes_oiio), gathered
// into its table by oiio/module.cpp.

#include <memory>
#include <string>

#include "oiio/module.h"

namespace reyes_oiio {

std::unique_ptr<TextureCache> CreateTextureCache();
bool MakeFromImage(MakeMode mode, const std::string& in, const std::string& out, const MakeSettings& settings,
                   std::string* error);
bool MakeCubeFace(const std::string faces[6], const std::string& out, float fovDegrees,
                  const MakeSettings& settings, std::string* error);
bool MakeShadow(const std::string& in, const std::string& out, std::string* error);
std::string FilterName(const std::string& riName);

}  // namespace reyes_oiio
