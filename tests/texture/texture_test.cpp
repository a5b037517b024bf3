// Texture, environment and shadow lookups through slvm::texture, on maps the
// tests make with OpenImageIO, checked against closed forms.

#include <gtest/gtest.h>

#include <OpenImageIO/imagebuf.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

#include "slvm/texture/make_texture.h"
#include "slvm/texture/texture_system.h"
#include "tests/hider/image_files.h"
#include "tests/vm/vm_test_util.h"

namespace {

namespace fs = std::filesystem;
using slvm::texture::TextureSystem;
using slvm::vm::TextureParams;

/// A scratch folder for the maps of one test program, removed when it ends.
const std::string& Dir() {
    static const hidertest::ScopedDir scratch("texture");
    static const std::string dir = scratch.path.string();
    return dir;
}

std::string PathOf(const std::string& name) { return Dir() + "/" + name; }

/// Writes a w x h image of nc channels whose texel (x, y) is f(x, y, channel).
template <class F>
std::string WriteImage(const std::string& name, int w, int h, int nc, F f) {
    OIIO::ImageBuf buf(OIIO::ImageSpec(w, h, nc, OIIO::TypeFloat));
    std::vector<float> px(static_cast<size_t>(nc));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            for (int c = 0; c < nc; ++c) px[size_t(c)] = f(x, y, c);
            buf.setpixel(x, y, px.data());
        }
    std::string path = PathOf(name);
    EXPECT_TRUE(buf.write(path)) << buf.geterror();
    return path;
}

/// Makes a texture map of an image; returns the map's path.
template <class F>
std::string MakeMap(const std::string& name, int w, int h, int nc, F f, const std::string& wrap = "clamp") {
    std::string image = WriteImage(name + ".tif", w, h, nc, f);
    slvm::texture::MakeSettings s;
    s.swrap = s.twrap = wrap;
    std::string error, out = PathOf(name + ".tx");
    EXPECT_TRUE(slvm::texture::MakeTextureFile(image, out, s, &error)) << error;
    return out;
}

/// The st quadrilateral of a square of side d centred on (s, t), in the
/// built-ins' corner order.
std::vector<float> Quad(float s, float t, float d) {
    float h = 0.5f * d;
    return {s - h, t - h, s + h, t - h, s + h, t + h, s - h, t + h};
}

/// Four directions around dir spread by d.
std::vector<float> DirQuad(float x, float y, float z, float d) {
    return {x - d, y - d, z, x + d, y - d, z, x + d, y + d, z, x - d, y + d, z};
}

TEST(Texture, ConstantMapGivesTheConstantWhateverTheFilter) {
    std::string map = MakeMap("constant", 64, 64, 3, [](int, int, int c) { return 0.25f * float(c + 1); });
    TextureSystem ts;
    for (float blur : {0.0f, 0.1f, 0.5f})
        for (float s : {0.1f, 0.5f, 0.93f}) {
            TextureParams p;
            p.sblur = p.tblur = blur;
            float out[3];
            ASSERT_TRUE(ts.Texture(map, p, Quad(s, 0.4f, 0.05f).data(), 3, out));
            for (int c = 0; c < 3; ++c) EXPECT_NEAR(out[c], 0.25f * float(c + 1), 1e-4f) << "blur " << blur;
        }
}

TEST(Texture, LinearRampInSReturnsS) {
    // Texel i holds its centre's s, (i + 0.5) / 256: a filter of any symmetric
    // footprint over a linear function returns the function at the centre.
    std::string map = MakeMap("ramp", 256, 8, 1, [](int x, int, int) { return (float(x) + 0.5f) / 256.0f; });
    TextureSystem ts;
    for (float s = 0.1f; s < 0.91f; s += 0.05f) {
        TextureParams p;
        float out;
        ASSERT_TRUE(ts.Texture(map, p, Quad(s, 0.5f, 1.0f / 512).data(), 1, &out));
        EXPECT_NEAR(out, s, 2e-3f) << "at s = " << s;  // filter tolerance: half a texel
        // A wider footprint (width 8) still averages to s away from the edges.
        p.swidth = p.twidth = 8;
        ASSERT_TRUE(ts.Texture(map, p, Quad(s, 0.5f, 1.0f / 512).data(), 1, &out));
        EXPECT_NEAR(out, s, 4e-3f) << "at s = " << s << " width 8";
    }
}

TEST(Texture, BlurTakesACheckerTowardItsMean) {
    // 8 x 8 squares of 8 texels, 0 and 1: the mean is 0.5.
    std::string map = MakeMap(
        "checker", 64, 64, 1, [](int x, int y, int) { return float(((x / 8) + (y / 8)) % 2); }, "periodic");
    TextureSystem ts;
    // The centre of square (0, 0), value 0, and of square (1, 0), value 1.
    const float s0 = 4.0f / 64, s1 = 12.0f / 64, t = 4.0f / 64;
    TextureParams sharp;
    float a, b;
    ASSERT_TRUE(ts.Texture(map, sharp, Quad(s0, t, 1.0f / 256).data(), 1, &a));
    ASSERT_TRUE(ts.Texture(map, sharp, Quad(s1, t, 1.0f / 256).data(), 1, &b));
    EXPECT_NEAR(a, 0.0f, 0.02f);
    EXPECT_NEAR(b, 1.0f, 0.02f);
    float previous = std::fabs(b - a);
    for (float blur : {0.05f, 0.2f, 0.5f}) {
        TextureParams p;
        p.sblur = p.tblur = blur;
        ASSERT_TRUE(ts.Texture(map, p, Quad(s0, t, 1.0f / 256).data(), 1, &a));
        ASSERT_TRUE(ts.Texture(map, p, Quad(s1, t, 1.0f / 256).data(), 1, &b));
        EXPECT_LT(std::fabs(b - a), previous + 1e-3f) << "more blur, less contrast (blur " << blur << ")";
        previous = std::fabs(b - a);
    }
    EXPECT_NEAR(a, 0.5f, 0.1f);
    EXPECT_NEAR(b, 0.5f, 0.1f);
}

TEST(Texture, FillForMissingChannelsAndChannelSelection) {
    std::string map = MakeMap("rgb", 16, 16, 3, [](int, int, int c) { return 0.1f * float(c + 1); });
    TextureSystem ts;
    TextureParams p;
    p.fill = 0.7f;
    float out[3];
    p.firstChannel = 1;  // channels 1, 2 and a missing third
    ASSERT_TRUE(ts.Texture(map, p, Quad(0.5f, 0.5f, 0.01f).data(), 3, out));
    EXPECT_NEAR(out[0], 0.2f, 1e-4f);
    EXPECT_NEAR(out[1], 0.3f, 1e-4f);
    EXPECT_NEAR(out[2], 0.7f, 1e-6f);
    p.firstChannel = 2;
    ASSERT_TRUE(ts.Texture(map, p, Quad(0.5f, 0.5f, 0.01f).data(), 1, out));
    EXPECT_NEAR(out[0], 0.3f, 1e-4f);
}

// Runs a surface shader on the slshade grid of 5 x 3 points with texture
// lookups through ts, `runs` times; returns the red channel of Ci per point.
std::vector<float> Shade(const std::string& source, TextureSystem& ts, std::vector<std::string>* warnings,
                         int runs = 1) {
    auto shader = slvm::vm::test::Compile(source);
    if (!shader) return {};
    slvm::texture::TexturedServices services(ts);
    services.printWarnings = false;
    slvm::vm::ShaderInstance inst(shader);
    std::vector<float> ci;
    for (int run = 0; run < runs; ++run) {
        slvm::vm::ShadingGrid grid(services);
        slvm::vm::test::SetupGrid(grid, 5, 3);
        std::string error;
        EXPECT_TRUE(grid.Run(inst, &error)) << error;
        const float* out = grid.Global("Ci");
        ci.assign(out, out + grid.Size());
    }
    if (warnings) *warnings = services.warnings;
    return ci;
}

TEST(Texture, ShadersSelectChannelsByName) {
    std::string map = MakeMap("rgb2", 16, 16, 3, [](int, int, int c) { return 0.1f * float(c + 1); });
    TextureSystem ts;
    std::vector<float> ci = Shade("surface t(string m = \"" + map + "\";) { Ci = float texture(m[2], s, t); }", ts,
                                  nullptr);
    ASSERT_FALSE(ci.empty());
    for (float v : ci) EXPECT_NEAR(v, 0.3f, 1e-4f);
}

TEST(Texture, SearchPathFindsBareNames) {
    MakeMap("searched", 8, 8, 1, [](int, int, int) { return 0.5f; });
    TextureSystem none, found("/nonexistent-dir:" + Dir());
    EXPECT_EQ(none.Resolve("searched.tx"), "");
    EXPECT_EQ(found.Resolve("searched.tx"), PathOf("searched.tx"));
    float out;
    EXPECT_TRUE(found.Texture("searched.tx", TextureParams(), Quad(0.5f, 0.5f, 0.1f).data(), 1, &out));
    EXPECT_NEAR(out, 0.5f, 1e-4f);
}

TEST(Texture, MissingMapWarnsOnceAndGivesTheFill) {
    TextureSystem ts;
    std::vector<std::string> warnings;
    std::vector<float> ci =
        Shade("surface t() { Ci = float texture(\"no-such-map.tx\", s, t, \"fill\", 0.7); }", ts, &warnings, 3);
    ASSERT_FALSE(ci.empty());
    for (float v : ci) EXPECT_FLOAT_EQ(v, 0.7f);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("no-such-map.tx"), std::string::npos) << warnings[0];
}

TEST(Environment, LatLongMapGivesTheColourOfEachDirection) {
    // Top half (+z) red, bottom half (-z) blue.
    std::string image = WriteImage("latlong.tif", 64, 32, 3, [](int, int y, int c) {
        return y < 16 ? (c == 0 ? 1.0f : 0.0f) : (c == 2 ? 1.0f : 0.0f);
    });
    std::string error, map = PathOf("latlong.env");
    ASSERT_TRUE(slvm::texture::MakeLatLongFile(image, map, slvm::texture::MakeSettings(), &error)) << error;
    TextureSystem ts;
    float out[3];
    ASSERT_TRUE(ts.Environment(map, TextureParams(), DirQuad(0, 0, 1, 0.01f).data(), 3, out));
    EXPECT_NEAR(out[0], 1.0f, 1e-3f);
    EXPECT_NEAR(out[2], 0.0f, 1e-3f);
    ASSERT_TRUE(ts.Environment(map, TextureParams(), DirQuad(0.3f, 0.2f, -1, 0.01f).data(), 3, out));
    EXPECT_NEAR(out[0], 0.0f, 1e-3f);
    EXPECT_NEAR(out[2], 1.0f, 1e-3f);
    slvm::vm::QueryValue q;
    ASSERT_TRUE(ts.TextureInfo(map, "type", q));
    EXPECT_EQ(q.strings.at(0), "environment");
}

TEST(Environment, CubeFacesLookUpAlongTheirAxes) {
    // Face f (px nx py ny pz nz) is the constant colour (f+1)/8 in red, f/8 in green.
    std::string faces[6];
    for (int f = 0; f < 6; ++f)
        faces[f] = WriteImage("face" + std::to_string(f) + ".tif", 16, 16, 3, [f](int, int, int c) {
            return c == 0 ? float(f + 1) / 8 : c == 1 ? float(f) / 8 : 0.0f;
        });
    std::string error, map = PathOf("cube.env");
    ASSERT_TRUE(slvm::texture::MakeCubeFaceFile(faces, map, 90.0f, slvm::texture::MakeSettings(), &error)) << error;
    TextureSystem ts;
    const float axes[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (int f = 0; f < 6; ++f) {
        // Slightly off the axis so that the lat-long poles are not sampled exactly.
        float x = axes[f][0] + 0.05f, y = axes[f][1] + 0.03f, z = axes[f][2] + 0.02f;
        std::vector<float> d = {x, y, z, x + 0.01f, y, z, x + 0.01f, y + 0.01f, z, x, y + 0.01f, z};
        float out[3];
        ASSERT_TRUE(ts.Environment(map, TextureParams(), d.data(), 3, out));
        EXPECT_NEAR(out[0], float(f + 1) / 8, 2e-3f) << "face " << f;
        EXPECT_NEAR(out[1], float(f) / 8, 2e-3f) << "face " << f;
    }
}

/// A depth map seen by a camera at the world origin looking down +z with a
/// 90-degree field of view: depth(x, y) over 64 x 64 texels.
template <class F>
std::string MakeDepthMap(const std::string& name, F depth) {
    OIIO::ImageBuf buf(OIIO::ImageSpec(64, 64, 1, OIIO::TypeFloat));
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            float z = depth(x, y);
            buf.setpixel(x, y, &z);
        }
    const float worldToCamera[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    // screen x = x / z, y = y / z: w = z.
    const float worldToScreen[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0};
    buf.specmod().attribute("worldtocamera", OIIO::TypeMatrix, worldToCamera);
    buf.specmod().attribute("worldtoscreen", OIIO::TypeMatrix, worldToScreen);
    std::string image = PathOf(name + ".z");
    EXPECT_TRUE(buf.write(image, OIIO::TypeFloat, "tiff")) << buf.geterror();
    std::string error, map = PathOf(name + ".shad");
    EXPECT_TRUE(slvm::texture::MakeShadowFile(image, map, &error)) << error;
    return map;
}

/// Four world points around (x, y, z) spread by d in x and y.
std::vector<float> PointQuad(float x, float y, float z, float d) {
    return {x - d, y - d, z, x + d, y - d, z, x + d, y + d, z, x - d, y + d, z};
}

TEST(Shadow, PlaneAtKnownDepthShadowsWhatIsBehindIt) {
    std::string map = MakeDepthMap("plane", [](int, int) { return 5.0f; });
    TextureSystem ts;
    TextureParams p;
    float out[3];
    for (float x : {-2.0f, 0.3f, 3.5f}) {
        ASSERT_TRUE(ts.Shadow(map, p, PointQuad(x, 0.5f, 4.9f, 0.01f).data(), 1, out));
        EXPECT_EQ(out[0], 0.0f) << "in front of the plane at x " << x;
        ASSERT_TRUE(ts.Shadow(map, p, PointQuad(x, 0.5f, 5.1f, 0.01f).data(), 3, out));
        for (int c = 0; c < 3; ++c) EXPECT_EQ(out[c], 1.0f) << "behind the plane at x " << x;
    }
    // Outside the map's view nothing is in shadow.
    ASSERT_TRUE(ts.Shadow(map, p, PointQuad(8.0f, 0.0f, 5.1f, 0.01f).data(), 1, out));
    EXPECT_EQ(out[0], 0.0f);
    // Behind the map's camera neither.
    ASSERT_TRUE(ts.Shadow(map, p, PointQuad(0.0f, 0.0f, -5.1f, 0.01f).data(), 1, out));
    EXPECT_EQ(out[0], 0.0f);
    // The bias moves the boundary back: 5.1 - 0.2 is in front of 5.
    p.bias = 0.2f;
    p.hasBias = true;
    ASSERT_TRUE(ts.Shadow(map, p, PointQuad(0.3f, 0.5f, 5.1f, 0.01f).data(), 1, out));
    EXPECT_EQ(out[0], 0.0f);
    ASSERT_TRUE(ts.Shadow(map, p, PointQuad(0.3f, 0.5f, 5.3f, 0.01f).data(), 1, out));
    EXPECT_EQ(out[0], 1.0f);
}

TEST(Shadow, PercentageCloserFilteringAcrossAnEdge) {
    // Left half of the map at depth 3, right half at depth 10; a point at
    // depth 5 is shadowed only by the left half.
    std::string map = MakeDepthMap("edge", [](int x, int) { return x < 32 ? 3.0f : 10.0f; });
    TextureSystem ts;
    TextureParams p;
    p.samples = 16;
    float out;
    // A quadrilateral centred on the edge (screen x = 0), half on each side:
    // the stratified samples split evenly.
    ASSERT_TRUE(ts.Shadow(map, p, PointQuad(0.0f, 1.0f, 5.0f, 1.0f).data(), 1, &out));
    EXPECT_NEAR(out, 0.5f, 1e-6f);
    ASSERT_TRUE(ts.Shadow(map, p, PointQuad(-2.0f, 1.0f, 5.0f, 0.5f).data(), 1, &out));
    EXPECT_EQ(out, 1.0f);
    ASSERT_TRUE(ts.Shadow(map, p, PointQuad(2.0f, 1.0f, 5.0f, 0.5f).data(), 1, &out));
    EXPECT_EQ(out, 0.0f);
    // Blur widens the filter over the edge from a point just left of it.
    ASSERT_TRUE(ts.Shadow(map, p, PointQuad(-0.2f, 1.0f, 5.0f, 0.01f).data(), 1, &out));
    EXPECT_EQ(out, 1.0f);
    p.sblur = 0.5f;
    ASSERT_TRUE(ts.Shadow(map, p, PointQuad(-0.2f, 1.0f, 5.0f, 0.01f).data(), 1, &out));
    EXPECT_GT(out, 0.2f);
    EXPECT_LT(out, 0.8f);
}

TEST(TextureInfo, AnswersForTexturesAndShadowMaps) {
    std::string tex = MakeMap("info", 32, 16, 3, [](int, int, int) { return 0.0f; });
    std::string shad = MakeDepthMap("infoshadow", [](int, int) { return 1.0f; });
    TextureSystem ts;
    slvm::vm::QueryValue q;
    ASSERT_TRUE(ts.TextureInfo(tex, "resolution", q));
    ASSERT_EQ(q.floats.size(), 2u);
    EXPECT_EQ(q.floats[0], 32.0f);
    EXPECT_EQ(q.floats[1], 16.0f);
    ASSERT_TRUE(ts.TextureInfo(tex, "channels", q));
    EXPECT_EQ(q.floats.at(0), 3.0f);
    ASSERT_TRUE(ts.TextureInfo(tex, "type", q));
    EXPECT_EQ(q.strings.at(0), "texture");
    EXPECT_FALSE(ts.TextureInfo(tex, "viewingmatrix", q));
    ASSERT_TRUE(ts.TextureInfo(shad, "type", q));
    EXPECT_EQ(q.strings.at(0), "shadow");
    ASSERT_TRUE(ts.TextureInfo(shad, "projectionmatrix", q));
    ASSERT_EQ(q.floats.size(), 16u);
    EXPECT_EQ(q.floats[11], 1.0f);
    EXPECT_EQ(q.floats[15], 0.0f);
    ASSERT_TRUE(ts.TextureInfo(shad, "viewingmatrix", q));
    EXPECT_EQ(q.floats[0], 1.0f);
    EXPECT_FALSE(ts.TextureInfo("no-such-map.tx", "resolution", q));
    ASSERT_TRUE(ts.TextureInfo("no-such-map.tx", "exists", q));
    EXPECT_EQ(q.floats.at(0), 0.0f);
}

TEST(MakeTexture, BadInputIsAnErrorAndLeavesNoFile) {
    std::string error, out = PathOf("never.tx");
    slvm::texture::MakeSettings s;
    EXPECT_FALSE(slvm::texture::MakeTextureFile(PathOf("no-such-image.tif"), out, s, &error));
    EXPECT_NE(error.find("no-such-image.tif"), std::string::npos) << error;
    EXPECT_FALSE(fs::exists(out));
    std::string image = WriteImage("plain.tif", 4, 4, 1, [](int, int, int) { return 0.0f; });
    s.swrap = "sideways";
    EXPECT_FALSE(slvm::texture::MakeTextureFile(image, out, s, &error));
    EXPECT_NE(error.find("sideways"), std::string::npos) << error;
    s = slvm::texture::MakeSettings();
    s.filter = "no-such-filter";
    EXPECT_FALSE(slvm::texture::MakeTextureFile(image, out, s, &error));
    EXPECT_NE(error.find("no-such-filter"), std::string::npos) << error;
    EXPECT_FALSE(slvm::texture::MakeShadowFile(image, out, &error));
    EXPECT_NE(error.find("matrices"), std::string::npos) << error;
    EXPECT_FALSE(fs::exists(out));
    EXPECT_EQ(slvm::texture::OiioFilterName("RiCatmullRomFilter"), "catmull-rom");
    EXPECT_EQ(slvm::texture::OiioFilterName("b-spline"), "bspline");
}

} // namespace
