#include "slvm/texture/make_texture.h"

#include "oiio/loader.h"

namespace slvm::texture {

bool MakeTextureFile(const std::string& in, const std::string& out, const MakeSettings& settings,
                     std::string* error) {
    const reyes_oiio::Module* m = reyes_oiio::Load(error);
    return m && m->makeFromImage(reyes_oiio::MakeMode::Texture, in, out, settings, error);
}

bool MakeLatLongFile(const std::string& in, const std::string& out, const MakeSettings& settings,
                     std::string* error) {
    const reyes_oiio::Module* m = reyes_oiio::Load(error);
    return m && m->makeFromImage(reyes_oiio::MakeMode::LatLong, in, out, settings, error);
}

bool MakeCubeFaceFile(const std::string faces[6], const std::string& out, float fovDegrees,
                      const MakeSettings& settings, std::string* error) {
    const reyes_oiio::Module* m = reyes_oiio::Load(error);
    return m && m->makeCubeFace(faces, out, fovDegrees, settings, error);
}

bool MakeShadowFile(const std::string& in, const std::string& out, std::string* error) {
    const reyes_oiio::Module* m = reyes_oiio::Load(error);
    return m && m->makeShadow(in, out, error);
}

std::string OiioFilterName(const std::string& riName) {
    const reyes_oiio::Module* m = reyes_oiio::Load();
    return m ? m->filterName(riName) : std::string();
}

} // namespace slvm::texture
