// Making texture files with OpenImageIO's make_texture: tiled, MIP-mapped
// files the TextureSystem reads quickly.

#include <OpenImageIO/filter.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <unistd.h>

#include "oiio/parts.h"

namespace reyes_oiio {

namespace {

bool EndsWith(const std::string& s, const std::string& e) {
    return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

bool Fail(std::string* error, const std::string& message) {
    if (error) *error = message;
    return false;
}

bool ValidWrap(const std::string& w) { return w == "periodic" || w == "clamp" || w == "black"; }

// A hidden name beside `path`, so that the final name only ever holds a whole file.
std::string TemporaryBeside(const std::string& path) {
    static std::atomic<unsigned> counter{0};
    std::filesystem::path p(path);
    std::string name = "." + p.filename().string() + ".partial-" + std::to_string(::getpid()) + "-" +
                       std::to_string(counter++) + (EndsWith(path, ".exr") ? ".exr" : ".tif");
    return (p.parent_path() / name).string();
}

OIIO::ImageSpec Config(const std::string& out, const MakeSettings& s) {
    OIIO::ImageSpec config;
    config.tile_width = config.tile_height = 64;
    config.tile_depth = 1;
    config.attribute("wrapmodes", s.swrap + "," + s.twrap);
    std::string filter = FilterName(s.filter);
    if (!filter.empty()) config.attribute("maketx:filtername", filter);
    config.attribute("maketx:fileformatname", EndsWith(out, ".exr") ? "openexr" : "tiff");
    // Keep the pixel values as they are (no colour-space guesses, no
    // constant-colour shrinking: tests read texels back).
    config.attribute("maketx:constant_color_detect", 0);
    config.attribute("maketx:monochrome_detect", 0);
    config.attribute("maketx:opaque_detect", 0);
    return config;
}

// Runs make_texture to a temporary file and renames it to out.
bool Make(OIIO::ImageBufAlgo::MakeTextureMode mode, const OIIO::ImageBuf& input, const std::string& out,
          const OIIO::ImageSpec& config, std::string* error) {
    if (out.empty()) return Fail(error, "no output file named");
    std::string temp = TemporaryBeside(out);
    std::stringstream log;
    if (!OIIO::ImageBufAlgo::make_texture(mode, input, temp, config, &log)) {
        std::error_code ec;
        std::filesystem::remove(temp, ec);
        std::string why = OIIO::geterror();
        return Fail(error, "cannot make \"" + out + "\": " + (why.empty() ? log.str() : why));
    }
    std::error_code ec;
    std::filesystem::rename(temp, out, ec);
    if (ec) {
        std::filesystem::remove(temp, ec);
        return Fail(error, "cannot write \"" + out + "\": " + ec.message());
    }
    return true;
}

bool Read(const std::string& in, OIIO::ImageBuf& buf, std::string* error) {
    if (in.empty()) return Fail(error, "no input image named");
    buf.reset(in);
    if (!buf.read(0, 0, true, OIIO::TypeFloat)) {
        std::string why = buf.geterror();
        (void)OIIO::geterror();
        return Fail(error, "cannot read \"" + in + "\"" + (why.empty() ? "" : ": " + why));
    }
    const OIIO::ImageSpec& spec = buf.spec();
    if (spec.nchannels < 1 || spec.width < 1 || spec.height < 1)
        return Fail(error, "\"" + in + "\" holds no pixels");
    return true;
}

bool CheckSettings(const MakeSettings& s, std::string* error) {
    if (!ValidWrap(s.swrap)) return Fail(error, "unknown wrap mode \"" + s.swrap + "\" (periodic, clamp, black)");
    if (!ValidWrap(s.twrap)) return Fail(error, "unknown wrap mode \"" + s.twrap + "\" (periodic, clamp, black)");
    if (FilterName(s.filter).empty()) return Fail(error, "unknown filter \"" + s.filter + "\"");
    return true;
}

} // namespace

std::string FilterName(const std::string& riName) {
    std::string name = riName;
    std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    // RiGaussianFilter and the like name the same filters.
    if (name.size() > 8 && name.compare(name.size() - 6, 6, "filter") == 0 && name.compare(0, 2, "ri") == 0)
        name = name.substr(2, name.size() - 8);
    if (name == "b-spline") name = "bspline";
    if (name == "catmullrom") name = "catmull-rom";
    for (int i = 0, n = OIIO::Filter2D::num_filters(); i < n; ++i)
        if (OIIO::Filter2D::get_filterdesc(i).name == name) return name;
    return {};
}

bool MakeFromImage(MakeMode mode, const std::string& in, const std::string& out, const MakeSettings& settings,
                   std::string* error) {
    if (!CheckSettings(settings, error)) return false;
    OIIO::ImageBuf buf;
    if (!Read(in, buf, error)) return false;
    return Make(mode == MakeMode::LatLong ? OIIO::ImageBufAlgo::MakeTxEnvLatl : OIIO::ImageBufAlgo::MakeTxTexture,
                buf, out, Config(out, settings), error);
}

bool MakeCubeFace(const std::string faces[6], const std::string& out, float fovDegrees,
                  const MakeSettings& settings, std::string* error) {
    if (!CheckSettings(settings, error)) return false;
    if (out.empty()) return Fail(error, "no output file named");
    if (!(fovDegrees >= 90.0f && fovDegrees < 180.0f))
        return Fail(error, "cube face field of view must be in [90, 180) degrees");
    OIIO::ImageBuf face[6];
    int res = 1, channels = 0;
    for (int f = 0; f < 6; ++f) {
        if (!Read(faces[f], face[f], error)) return false;
        const OIIO::ImageSpec& spec = face[f].spec();
        if (f > 0 && spec.nchannels != channels)
            return Fail(error, "cube faces \"" + faces[0] + "\" and \"" + faces[f] + "\" have different channels");
        channels = spec.nchannels;
        res = std::max({res, spec.width, spec.height});
    }
    // Resample the cube into a lat-long map, each texel looking along its
    // direction (+z up, s = 0.5 + atan2(y, x) / 2pi, t = 0.5 - elevation / pi)
    // into the face of its major axis (the RenderMan face orientations).
    const int width = 4 * res, height = 2 * res;
    OIIO::ImageBuf latlong(OIIO::ImageSpec(width, height, channels, OIIO::TypeFloat));
    const float scale = 1.0f / std::tan(0.5f * fovDegrees * float(M_PI) / 180.0f);
    std::vector<float> pixel(static_cast<size_t>(channels));
    for (int j = 0; j < height; ++j) {
        float elevation = (0.5f - (float(j) + 0.5f) / float(height)) * float(M_PI);
        for (int i = 0; i < width; ++i) {
            float azimuth = ((float(i) + 0.5f) / float(width) - 0.5f) * 2.0f * float(M_PI);
            float d[3] = {std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                          std::sin(elevation)};
            int axis = 0;
            for (int k = 1; k < 3; ++k)
                if (std::fabs(d[k]) > std::fabs(d[axis])) axis = k;
            bool positive = d[axis] > 0;
            float ma = std::fabs(d[axis]);
            float sc = 0, tc = 0;
            int f = 2 * axis + (positive ? 0 : 1);
            switch (f) {
            case 0: sc = -d[2], tc = -d[1]; break; // px
            case 1: sc = d[2], tc = -d[1]; break;  // nx
            case 2: sc = d[0], tc = d[2]; break;   // py
            case 3: sc = d[0], tc = -d[2]; break;  // ny
            case 4: sc = d[0], tc = -d[1]; break;  // pz
            default: sc = -d[0], tc = -d[1]; break; // nz
            }
            float s = 0.5f * (sc / ma * scale + 1.0f), t = 0.5f * (tc / ma * scale + 1.0f);
            face[f].interppixel_NDC(s, t, pixel.data(), OIIO::ImageBuf::WrapClamp);
            latlong.setpixel(i, j, pixel.data());
        }
    }
    return Make(OIIO::ImageBufAlgo::MakeTxEnvLatl, latlong, out, Config(out, settings), error);
}

bool MakeShadow(const std::string& in, const std::string& out, std::string* error) {
    OIIO::ImageBuf buf;
    if (!Read(in, buf, error)) return false;
    const OIIO::ImageSpec& spec = buf.spec();
    float worldToCamera[16], worldToScreen[16];
    if (!spec.getattribute("worldtocamera", OIIO::TypeMatrix, worldToCamera) ||
        !spec.getattribute("worldtoscreen", OIIO::TypeMatrix, worldToScreen))
        return Fail(error, "\"" + in + "\" has no world-to-camera and world-to-screen matrices (render it with a "
                           "\"zfile\" or \"shadow\" display)");
    MakeSettings settings;
    settings.swrap = settings.twrap = "clamp";
    OIIO::ImageSpec config = Config(out, settings);
    config.attribute("worldtocamera", OIIO::TypeMatrix, worldToCamera);
    config.attribute("worldtoscreen", OIIO::TypeMatrix, worldToScreen);
    // A shadow map keeps the one depth channel, unfiltered, at full resolution.
    config.attribute("maketx:nomipmap", 1);
    if (spec.nchannels > 1) {
        int z = std::max(0, spec.z_channel);
        OIIO::ImageBuf depth = OIIO::ImageBufAlgo::channels(buf, 1, {z});
        return Make(OIIO::ImageBufAlgo::MakeTxShadow, depth, out, config, error);
    }
    return Make(OIIO::ImageBufAlgo::MakeTxShadow, buf, out, config, error);
}

} // namespace reyes_oiio
