// Textures and shadows end to end: RIB with a shadow pass ("zfile"
// display), MakeShadow and a beauty pass lit by shadowspot, checked against
// the light's closed form; the Make* requests from RIB.

#include <gtest/gtest.h>

#include <OpenImageIO/imagebuf.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

#include "tests/hider/image_files.h"
#include "tests/pipeline/render_rib.h"

namespace {

namespace fs = std::filesystem;

/// A scratch folder for the maps of one test program, removed when it ends.
std::string Dir() {
    static const hidertest::ScopedDir scratch("texture_render");
    static const std::string dir = scratch.path.string();
    return dir;
}

using Shot = pipelinetest::RenderedImage;

/// Renders rib writing its Displays (the shadow pass's depth file is read back).
Shot Render(const std::string& rib) {
    pipelinetest::RenderOptions how;
    how.writeDisplays = true;
    return pipelinetest::Render(rib, how);
}

// The camera at height h above the origin looking down -y (world z is the
// camera's y, world x its x).
std::string LookDown(double h) {
    return "Transform [1 0 0 0  0 0 -1 0  0 1 0 0  0 0 0 1]\nTranslate 0 " + std::to_string(-h) + " 0\n";
}

const char* kWorld =
    "AttributeBegin\n"  // the occluder: a square at height 2, half-width 0.5
    "Color [0 0 1]\nSurface \"constant\"\n"
    "Polygon \"P\" [-0.5 2 -0.5  0.5 2 -0.5  0.5 2 0.5  -0.5 2 0.5]\n"
    "AttributeEnd\n"
    "Polygon \"P\" [-3 0 -3  3 0 -3  3 0 3  -3 0 3]\n";  // the ground

TEST(ShadowRender, TwoPassesShadowTheGroundUnderTheOccluder) {
    const std::string depth = Dir() + "/light.z", map = Dir() + "/light.shad";
    std::string rib = "FrameBegin 1\nFormat 256 256 1\nPixelSamples 1 1\nPixelFilter \"box\" 1 1\n"
                      "Projection \"perspective\" \"fov\" [90]\nDisplay \"" + depth + "\" \"zfile\" \"z\"\n" +
                      LookDown(5) + "WorldBegin\nSurface \"constant\"\n" + kWorld + "WorldEnd\nFrameEnd\n" +
                      "MakeShadow \"" + depth + "\" \"" + map + "\"\n" +
                      "FrameBegin 2\nFormat 96 96 1\nPixelSamples 2 2\nPixelFilter \"box\" 1 1\n"
                      "Projection \"orthographic\"\nScreenWindow -3 3 -3 3\n"
                      "Display \"" + Dir() + "/beauty.exr\" \"openexr\" \"rgba\"\n" +
                      LookDown(10) +
                      "WorldBegin\n"
                      "LightSource \"shadowspot\" 1 \"from\" [0 5 0] \"to\" [0 0 0] \"intensity\" [25]\n"
                      "  \"coneangle\" [0.7] \"conedeltaangle\" [0.05] \"shadowname\" [\"" + map + "\"]\n"
                      "  \"bias\" [0.05]\n"
                      "Surface \"matte\" \"Ka\" [0] \"Kd\" [1]\n" + kWorld + "WorldEnd\nFrameEnd\n";
    Shot shot = Render(rib);
    ASSERT_EQ(shot.errors, 0) << (shot.lines.empty() ? "" : shot.lines.front());
    ASSERT_EQ(shot.renders, 2);
    ASSERT_TRUE(fs::exists(map));
    // The depth file holds the ground's camera depth, 5, where nothing hides
    // it (pixel 60 looks at x = (60.5 / 128 - 1) * 5 = -2.64), nothing
    // (+inf) beyond the ground and the occluder's, 3, in the middle.
    {
        OIIO::ImageBuf z(depth);
        float v = -1;
        ASSERT_TRUE(z.read()) << z.geterror();
        z.getpixel(60, 128, &v, 1);
        EXPECT_NEAR(v, 5.0f, 1e-3f);
        z.getpixel(2, 2, &v, 1);
        EXPECT_TRUE(std::isinf(v)) << v;
        z.getpixel(128, 128, &v, 1);
        EXPECT_NEAR(v, 3.0f, 1e-3f);  // the occluder
    }
    int shadowed = 0, lit = 0;
    for (int j = 0; j < shot.height; ++j)
        for (int i = 0; i < shot.width; ++i) {
            const double x = -3 + 6 * (i + 0.5) / 96, z = 3 - 6 * (j + 0.5) / 96;
            const double m = std::max(std::fabs(x), std::fabs(z));
            if (m > 0.56 && m < 0.78) {
                // Under the occluder's shadow (|x|, |z| < 0.5 * 5/3), not under the occluder itself.
                for (int c = 0; c < 3; ++c) EXPECT_NEAR(shot.At(i, j, c), 0.0f, 0.02f) << i << "," << j;
                ++shadowed;
            } else if (m > 1.0 && m < 2.7) {
                // Lit: intensity (5/r)^2 / r^2 times cos = 5/r, with r the distance to the light.
                const double r = std::sqrt(x * x + z * z + 25);
                const double expected = 25.0 * 125.0 / std::pow(r, 5);
                for (int c = 0; c < 3; ++c) EXPECT_NEAR(shot.At(i, j, c), expected, 0.02) << i << "," << j;
                ++lit;
            }
        }
    EXPECT_GT(shadowed, 100);
    EXPECT_GT(lit, 1000);
}

TEST(ShadowRender, MakeRequestsReportBadInputWithTheirLine) {
    Shot shot = Render("MakeTexture \"" + Dir() + "/none.tif\" \"" + Dir() +
                       "/none.tx\" \"periodic\" \"periodic\" \"gaussian\" 2 2\n"
                       "MakeShadow \"" + Dir() + "/none.z\" \"" + Dir() + "/none.shad\"\n");
    EXPECT_EQ(shot.errors, 2);
    ASSERT_EQ(shot.lines.size(), 2u);
    EXPECT_NE(shot.lines[0].find("test.rib:1"), std::string::npos) << shot.lines[0];
    EXPECT_NE(shot.lines[0].find("MakeTexture"), std::string::npos) << shot.lines[0];
    EXPECT_NE(shot.lines[1].find("test.rib:2"), std::string::npos) << shot.lines[1];
    EXPECT_FALSE(fs::exists(Dir() + "/none.tx"));
}

TEST(ShadowRender, MakeTextureFromRibIsReadByTheRenderer) {
    // A constant 0.4 image made into a texture and shown by a shader that
    // reads it through the texture search path.
    const std::string image = Dir() + "/grey.tif";
    {
        OIIO::ImageBuf buf(OIIO::ImageSpec(8, 8, 3, OIIO::TypeFloat));
        const float grey[3] = {0.4f, 0.4f, 0.4f};
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 8; ++x) buf.setpixel(x, y, grey);
        ASSERT_TRUE(buf.write(image));
    }
    const std::string shaderDir = Dir() + "/shaders";
    fs::create_directories(shaderDir);
    {
        FILE* f = std::fopen((shaderDir + "/showtex.sl").c_str(), "w");
        ASSERT_TRUE(f);
        std::fputs("surface showtex(string map = \"\";) { Oi = 1; Ci = color texture(map); }\n", f);
        std::fclose(f);
    }
    Shot shot = Render("MakeTexture \"" + image + "\" \"" + Dir() +
                       "/grey.tx\" \"periodic\" \"clamp\" \"box\" 1 1\n"
                       "Option \"searchpath\" \"texture\" [\"" + Dir() + "\"] \"shader\" [\"" + shaderDir +
                       ":@\"]\nFormat 16 16 1\nProjection \"orthographic\"\n"
                       "Display \"" + Dir() + "/grey.exr\" \"openexr\" \"rgba\"\n"
                       "WorldBegin\nSurface \"showtex\" \"string map\" [\"grey.tx\"]\n"
                       "Polygon \"P\" [-2 -2 1  2 -2 1  2 2 1  -2 2 1] \"st\" [0 0 1 0 1 1 0 1]\n"
                       "WorldEnd\n");
    ASSERT_EQ(shot.errors, 0) << (shot.lines.empty() ? "" : shot.lines.front());
    for (const std::string& line : shot.lines) EXPECT_EQ(line.find("texture"), std::string::npos) << line;
    for (int j = 0; j < 16; ++j)
        for (int i = 0; i < 16; ++i) EXPECT_NEAR(shot.At(i, j, 0), 0.4f, 1e-3f) << i << "," << j;
}

} // namespace
