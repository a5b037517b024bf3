// The pipeline running SL shaders from the standard library, checked
// against closed forms.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "tests/pipeline/render_rib.h"

namespace {

using Shot = pipelinetest::RenderedImage;
using pipelinetest::Render;
using pipelinetest::ShaderDir;

pipelinetest::RenderOptions WithShaders(const std::string& dir) {
  pipelinetest::RenderOptions how;
  how.shaderPath = dir;
  return how;
}

// 128 x 128 pixels, orthographic: the screen window -1..1 spans the image,
// so a pixel is 1/64 screen units and pixel i has its centre at (i + 0.5)/64 - 1.
std::string OrthoHeader() {
  return "Format 128 128 1\nPixelSamples 4 4\nPixelFilter \"box\" 1 1\nProjection \"orthographic\"\n"
         "ShadingRate 0.25\n";
}

double ScreenX(int pixel) { return (pixel + 0.5) / 64.0 - 1.0; }

TEST(PipelineShading, MatteSphereUnderADistantLightFromTheCamera) {
  // Pixel 104 of row 64 lies at radius r sin 60 from the centre when r = x / sin 60.
  const double x60 = ScreenX(104), y = ScreenX(64);
  const double radius = x60 / std::sin(60.0 * M_PI / 180.0);
  const double intensity = 0.9, Kd = 1.0;
  const double Cs[3] = {0.5, 0.25, 1.0};
  Shot shot = Render(OrthoHeader() +
                     "WorldBegin\n"
                     "LightSource \"distantlight\" 1 \"intensity\" [0.9] \"from\" [0 0 0] \"to\" [0 0 1]\n"
                     "ShadingInterpolation \"smooth\"\n"
                     "Color [0.5 0.25 1]\nSurface \"matte\" \"Kd\" [1] \"Ka\" [0]\n"
                     "Translate 0 0 5\nSphere " + std::to_string(radius) + " -" + std::to_string(radius) +
                     " " + std::to_string(radius) + " 360\nWorldEnd\n");
  ASSERT_EQ(shot.errors, 0) << (shot.lines.empty() ? "" : shot.lines.front());
  for (const std::string& line : shot.lines) EXPECT_EQ(line.find("not run"), std::string::npos) << line;
  // The centre: N = -z faces the light, N.L = 1 (up to the half-pixel offset).
  const double centreNL = std::sqrt(1.0 - (2.0 * y * y) / (radius * radius));
  for (int c = 0; c < 3; ++c) {
    const double expected = intensity * Kd * Cs[c] * centreNL;
    EXPECT_NEAR(shot.At(64, 64, c), expected, 0.02 * expected) << "channel " << c;
  }
  EXPECT_NEAR(shot.At(64, 64, 3), 1.0, 1e-5);
  // At radius r sin 60: N.L = cos 60 = 0.5 (the pixel centre is y off the axis).
  const double rho = std::hypot(x60, y);
  const double nl = std::sqrt(1.0 - rho * rho / (radius * radius));
  EXPECT_NEAR(nl, 0.5, 0.01);
  for (int c = 0; c < 3; ++c) {
    const double expected = intensity * Kd * Cs[c] * nl;
    EXPECT_NEAR(shot.At(104, 64, c), expected, 0.03 * expected) << "channel " << c;
  }
}

TEST(PipelineShading, ConstantSurfaceGivesExactlyCs) {
  Shot shot = Render(OrthoHeader() +
                     "WorldBegin\nColor [0.3 0.6 0.9]\nSurface \"constant\"\n"
                     "Translate 0 0 5\nSphere 0.8 -0.8 0.8 360\nWorldEnd\n");
  ASSERT_EQ(shot.errors, 0) << (shot.lines.empty() ? "" : shot.lines.front());
  const float Cs[3] = {0.3f, 0.6f, 0.9f};
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(shot.At(64, 64, c), Cs[c], 1e-5f) << "channel " << c;
  EXPECT_NEAR(shot.At(64, 64, 3), 1.0f, 1e-5f);
}

TEST(PipelineShading, UnknownShaderIsReportedOnceAndStillRenders) {
  Shot shot = Render(OrthoHeader() +
                     "WorldBegin\nSurface \"nosuchshader\"\n"
                     "Translate 0 0 5\nSphere 0.5 -0.5 0.5 360\nTranslate 0.3 0 0\nSphere 0.5 -0.5 0.5 360\n"
                     "WorldEnd\n");
  EXPECT_EQ(shot.errors, 1);
  int mentions = 0;
  for (const std::string& line : shot.lines)
    if (line.find("nosuchshader") != std::string::npos) ++mentions;
  EXPECT_EQ(mentions, 1);
  EXPECT_NEAR(shot.At(64, 64, 3), 1.0f, 1e-5f);  // the fallback still covers the pixel
  EXPECT_GT(shot.At(64, 64, 0), 0.0f);
}

TEST(PipelineShading, RenderWithoutRayTracingWarnsOncePerRenderAndGivesCs) {
  // An ambient-occlusion surface of the PRMan 11 era on spheres that many
  // grids, buckets and both threads shade: occlusion() is 0 here, so Ci is
  // Cs; its warning (and transmission's) comes once for the whole render.
  const char* sl = R"(surface aoplastic(float samples = 16;) {
  normal Nf = faceforward(normalize(N), I);
  float occ = occlusion(P, Nf, samples, "maxdist", 10);
  Ci = Cs * (1 - occ) * transmission(P, P + Nf);
  Oi = 1;
}
)";
  const std::string dir = ShaderDir("renderer_extensions", {{"aoplastic.sl", sl}});
  Shot shot = Render(OrthoHeader() + "Option \"limits\" \"bucketsize\" [16 16]\nWorldBegin\n"
                     "Color [0.3 0.6 0.9]\nSurface \"aoplastic\"\nTranslate 0 0 5\n"
                     "Sphere 0.8 -0.8 0.8 360\nTranslate 0.5 0.5 -1\nSphere 0.3 -0.3 0.3 360\nWorldEnd\n",
                     WithShaders(dir));
  ASSERT_EQ(shot.errors, 0) << shot.FirstLine();
  EXPECT_EQ(shot.Mentions("occlusion(): no ray tracing in this renderer; returning 0"), 1);
  EXPECT_EQ(shot.Mentions("transmission(): no ray tracing in this renderer; returning 1"), 1);
  const float Cs[3] = {0.3f, 0.6f, 0.9f};
  for (int y : {40, 64, 88})
    for (int x : {40, 64, 88}) {
      ASSERT_NEAR(shot.At(x, y, 3), 1.0f, 1e-5f) << x << "," << y << " not covered";
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(shot.At(x, y, c), Cs[c], 1e-5f) << x << "," << y << " channel " << c;
    }
}

TEST(PipelineShading, DisplacementMovesTheSilhouetteAndLeavingTheBoundIsCounted) {
  // A shader of its own in a temporary directory: P moves 0.1 along N, N is
  // left to the pipeline (recomputed from the displaced grid).
  const std::string dir = testing::TempDir();
  {
    std::ofstream sl(dir + "/push_out.sl");
    sl << "displacement push_out(float amount = 0.1;) { P += amount * normalize(N); }\n";
  }
  auto scene = [&](double bound) {
    return OrthoHeader() + "Option \"searchpath\" \"shader\" [\"" + dir + ":&\"]\n" +
           "WorldBegin\nAttribute \"displacementbound\" \"float sphere\" [" + std::to_string(bound) +
           "]\nDisplacement \"push_out\"\nSurface \"constant\"\nTranslate 0 0 5\n"
           "Sphere 0.5 -0.5 0.5 360\nWorldEnd\n";
  };
  Shot inside = Render(scene(0.2));
  ASSERT_EQ(inside.errors, 0) << (inside.lines.empty() ? "" : inside.lines.front());
  EXPECT_EQ(inside.stats.displacementViolations, 0u);
  // Silhouette radius 0.5 + 0.1: the pixel centred at x = 0.570 is covered, at 0.633 not.
  EXPECT_NEAR(inside.At(64 + 36, 64, 3), 1.0f, 1e-5f);  // x = 36.5 / 64 = 0.570
  EXPECT_NEAR(inside.At(64 + 40, 64, 3), 0.0f, 1e-5f);  // x = 40.5 / 64 = 0.633
  Shot outside = Render(scene(0.05));
  EXPECT_GT(outside.stats.displacementViolations, 0u);
  bool reported = false;
  for (const std::string& line : outside.lines) reported |= line.find("displacement bound") != std::string::npos;
  EXPECT_TRUE(reported);
}

TEST(PipelineShading, DisplacementBoundIsMeasuredInItsCoordinateSystem) {
  // The displacement moves P by 0.1 in camera space. Under Scale 0.5 a bound
  // of 0.15 in "object" space is 0.075 in camera space (exceeded); in
  // "world" space (= camera space here) it is 0.15 (kept).
  const std::string dir = ShaderDir(
      "bound_space", {{"push_out.sl", "displacement push_out(float amount = 0.1;) { P += amount * normalize(N); }\n"}});
  auto scene = [&](const std::string& space) {
    return OrthoHeader() +
           "WorldBegin\nAttribute \"displacementbound\" \"float sphere\" [0.15] \"string coordinatesystem\" \"" +
           space + "\"\nDisplacement \"push_out\"\nSurface \"constant\"\nTranslate 0 0 5\nScale 0.5 0.5 0.5\n"
           "Sphere 1 -1 1 360\nWorldEnd\n";
  };
  Shot object = Render(scene("object"), WithShaders(dir));
  ASSERT_EQ(object.errors, 0) << object.FirstLine();
  EXPECT_GT(object.stats.displacementViolations, 0u);
  Shot world = Render(scene("world"), WithShaders(dir));
  ASSERT_EQ(world.errors, 0) << world.FirstLine();
  EXPECT_EQ(world.stats.displacementViolations, 0u);
  EXPECT_GT(world.stats.grids, 0u);
}

TEST(PipelineShading, ShaderSourcesIncludeFromTheShaderSearchPath) {
  // The shader's directory does not hold its header; a second directory of
  // the search path does. The included function gives the colour.
  const std::string shaders = ShaderDir(
      "include_main", {{"uses_header.sl", "#include \"half_green.h\"\nsurface uses_header() { Ci = half_green(); Oi = 1; }\n"}});
  const std::string headers =
      ShaderDir("include_headers", {{"half_green.h", "color half_green() { return color(0, 0.5, 0); }\n"}});
  Shot shot = Render(OrthoHeader() + "WorldBegin\nSurface \"uses_header\"\n"
                     "Patch \"bilinear\" \"P\" [-1 -1 5  1 -1 5  -1 1 5  1 1 5]\nWorldEnd\n",
                     WithShaders(shaders + ":" + headers));
  ASSERT_EQ(shot.errors, 0) << shot.FirstLine();
  EXPECT_NEAR(shot.At(64, 64, 0), 0.0f, 1e-6f);
  EXPECT_NEAR(shot.At(64, 64, 1), 0.5f, 1e-6f);
  // Without the header's directory the shader does not compile, and the
  // error names the missing header.
  Shot missing = Render(OrthoHeader() + "WorldBegin\nSurface \"uses_header\"\n"
                        "Patch \"bilinear\" \"P\" [-1 -1 5  1 -1 5  -1 1 5  1 1 5]\nWorldEnd\n",
                        WithShaders(shaders));
  bool named = false;
  for (const std::string& line : missing.lines) named |= line.find("half_green.h") != std::string::npos;
  EXPECT_TRUE(named) << missing.FirstLine();
}

TEST(PipelineShading, AnUndeclaredParameterIsTypedByTheShaderAndReachesIt) {
  // Neither "tint" nor "half" is declared: the shader's own declarations
  // (a color and a float) type them, and the surface shades with them.
  const std::string dir = ShaderDir(
      "typed_by_shader",
      {{"tinted.sl",
        "surface tinted(color tint = 1; float half = 1;) { Ci = tint * half; Oi = 1; }\n"}});
  Shot shot = Render(OrthoHeader() +
                         "WorldBegin\nSurface \"tinted\" \"tint\" [0 1 0.5] \"half\" [0.5]\n"
                         "Patch \"bilinear\" \"P\" [-1 -1 5  1 -1 5  -1 1 5  1 1 5]\nWorldEnd\n",
                     WithShaders(dir));
  ASSERT_TRUE(shot.lines.empty()) << shot.FirstLine();
  EXPECT_NEAR(shot.At(64, 64, 0), 0.0f, 1e-6f);
  EXPECT_NEAR(shot.At(64, 64, 1), 0.5f, 1e-6f);
  EXPECT_NEAR(shot.At(64, 64, 2), 0.25f, 1e-6f);
}

TEST(PipelineShading, NgIsTheNormalOfTheDisplacedSurface) {
  // A square z = 5 facing the camera, displaced to z = 5 + u (u runs along x
  // from -1 to 1): the displaced plane z = 5.5 + x / 2 has geometric normal
  // (-1/2, 0, 1) / |.| for the default orientation (dPdu ^ dPdv = +z here),
  // and its opposite under ReverseOrientation. The surface shows Ng.
  const std::string dir = ShaderDir(
      "ng", {{"tilt.sl", "displacement tilt() { P += u * vector(0, 0, 1); }\n"},
             {"shownormal.sl", "surface shownormal() { Ci = color(normalize(Ng)) * 0.5 + 0.5; Oi = 1; }\n"}});
  for (bool reversed : {false, true}) {
    Shot shot = Render(OrthoHeader() + "WorldBegin\nAttribute \"displacementbound\" \"sphere\" [1.5]\n" +
                           (reversed ? "ReverseOrientation\n" : "") +
                           "Displacement \"tilt\"\nSurface \"shownormal\"\n"
                           "Patch \"bilinear\" \"P\" [-1 -1 5  1 -1 5  -1 1 5  1 1 5]\nWorldEnd\n",
                       WithShaders(dir));
    ASSERT_EQ(shot.errors, 0) << shot.FirstLine();
    const double len = std::sqrt(1.25), sign = reversed ? -1.0 : 1.0;
    const double expected[3] = {0.5 + 0.5 * sign * -0.5 / len, 0.5, 0.5 + 0.5 * sign * 1.0 / len};
    for (int px : {20, 64, 100})
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(shot.At(px, 64, c), expected[c], 2e-3) << "pixel " << px << " channel " << c;
    EXPECT_EQ(shot.stats.displacementViolations, 0u);
  }
}

TEST(PipelineShading, AttributeAndOptionQueriesFromSL) {
  // Patch k (pixels 4k..4k+3 of a 104 x 4 image) shows query k as
  // Ci = (value, found, 0); strings are compared in SL.
  const char* sl = R"(surface queries(float which = 0;) {
  float v = -1, found = 0;
  float a2[2], a3[3], a4[4];
  string s = "";
  if (which == 0) found = attribute("ShadingRate", v);
  if (which == 1) found = attribute("Sides", v);
  if (which == 2) found = attribute("Matte", v);
  if (which == 3) found = attribute("GeometricApproximation:flatness", v);
  if (which == 4) found = attribute("GeometricApproximation", v);
  if (which == 5) { found = attribute("identifier:name", s); v = s == "ball" ? 1 : 0; }
  if (which == 6) found = attribute("displacementbound:sphere", v);
  if (which == 7) { found = attribute("displacementbound:coordinatesystem", s); v = s == "world" ? 1 : 0; }
  if (which == 8) found = attribute("user:weight", v);
  if (which >= 9 && which <= 11) { found = option("Format", a3); v = a3[which - 9]; }
  if (which == 12) found = option("FrameAspectRatio", v);
  if (which >= 13 && which <= 16) { found = option("CropWindow", a4); v = a4[which - 13]; }
  if (which >= 17 && which <= 19) { found = option("DepthOfField", a3); v = a3[which - 17]; }
  if (which >= 20 && which <= 21) { found = option("Shutter", a2); v = a2[which - 20]; }
  if (which >= 22 && which <= 23) { found = option("Clipping", a2); v = a2[which - 22]; }
  if (which == 24) found = option("user:frame", v);
  if (which == 25) found = attribute("nosuch", v);
  if (which == 26) { float wrong[2]; found = option("Format", wrong); }
  Ci = color(v, found, 0);
  Oi = 1;
}
)";
  const std::string dir = ShaderDir("queries", {{"queries.sl", sl}});
  const int count = 27;
  std::string rib = "Format " + std::to_string(4 * count) + " 4 1\nScreenWindow " + std::to_string(-count) + " " +
                    std::to_string(count) + " -1 1\nPixelSamples 1 1\nPixelFilter \"box\" 1 1\n"
                    "Projection \"orthographic\"\nClipping 0.1 100\nShutter 0 0.5\nDepthOfField 22 0.05 10\n"
                    "Option \"user\" \"float frame\" [7]\nWorldBegin\nShadingRate 2\nSides 1\n"
                    "GeometricApproximation \"flatness\" 0.25\nAttribute \"identifier\" \"name\" \"ball\"\n"
                    "Attribute \"displacementbound\" \"sphere\" [0.125] \"coordinatesystem\" \"world\"\n"
                    "Attribute \"user\" \"float weight\" [0.375]\nTranslate 0 0 5\n";
  for (int k = 0; k < count; ++k) {
    const double x0 = -count + 2.0 * k, x1 = x0 + 2.0;
    // Wound so that Ng faces the camera (Sides 1 keeps it).
    rib += "Surface \"queries\" \"float which\" [" + std::to_string(k) + "]\nPatch \"bilinear\" \"P\" [" +
           std::to_string(x0) + " -1 0  " + std::to_string(x0) + " 1 0  " + std::to_string(x1) + " -1 0  " +
           std::to_string(x1) + " 1 0]\n";
  }
  rib += "WorldEnd\n";
  Shot shot = Render(rib, WithShaders(dir));
  ASSERT_EQ(shot.errors, 0) << shot.FirstLine();
  const double expected[] = {2, 1, 0, 0.25, 0.25, 1, 0.125, 1, 0.375, 4.0 * count, 4, 1, count, 0, 1, 0, 1,
                             22, 0.05, 10, 0, 0.5, 0.1, 100, 7};
  for (int k = 0; k < count; ++k) {
    const bool known = k < 25;
    EXPECT_NEAR(shot.At(4 * k + 2, 2, 3), 1.0, 1e-6) << "query " << k << " not drawn";
    EXPECT_NEAR(shot.At(4 * k + 2, 2, 1), known ? 1.0 : 0.0, 1e-6) << "query " << k << " found";
    if (known) {
      EXPECT_NEAR(shot.At(4 * k + 2, 2, 0), expected[k], 1e-5 * std::max(1.0, expected[k])) << "query " << k;
    }
  }
}

TEST(PipelineShading, AreaLightShinesFromItsTransformAndIlluminateSwitchesIt) {
  // The area light "pointlight" sits at (0, 0, 3), where its transform puts
  // it; the matte square z = 5 receives intensity / d^2 * cos(theta). Its
  // geometry (a constant sphere) is rendered. The right half turns it off.
  Shot shot = Render(OrthoHeader() +
                     "WorldBegin\nAttributeBegin\nTranslate 0 0 3\n"
                     "AreaLightSource \"pointlight\" 7 \"intensity\" [4]\nSurface \"constant\"\nColor [0 1 0]\n"
                     "Translate 0.75 0.75 0\nSphere 0.1 -0.1 0.1 360\nAttributeEnd\n"
                     "Illuminate 7 1\nSurface \"matte\" \"Kd\" [1] \"Ka\" [0]\n"
                     "Patch \"bilinear\" \"P\" [-1 -1 5  0 -1 5  -1 1 5  0 1 5]\n"
                     "AttributeBegin\nIlluminate 7 0\n"
                     "Patch \"bilinear\" \"P\" [0 -1 5  1 -1 5  0 1 5  1 1 5]\nAttributeEnd\nWorldEnd\n");
  ASSERT_EQ(shot.errors, 0) << shot.FirstLine();
  for (int px : {10, 40, 60}) {
    const double x = ScreenX(px), y = ScreenX(64);
    const double d2 = x * x + y * y + 4.0;
    const double expected = 4.0 / d2 * (2.0 / std::sqrt(d2));
    EXPECT_NEAR(shot.At(px, 64, 0), expected, 0.01 * expected) << "pixel " << px;
  }
  EXPECT_EQ(shot.At(100, 64, 0), 0.0f);  // Illuminate 7 0
  EXPECT_NEAR(shot.At(100, 64, 3), 1.0f, 1e-6f);
  // The light's own geometry: the green sphere at screen (0.75, 0.75), raster (112, 16).
  EXPECT_NEAR(shot.At(112, 16, 1), 1.0f, 1e-6f);
  EXPECT_NEAR(shot.At(112, 16, 0), 0.0f, 1e-6f);
  bool said = false;
  for (const std::string& line : shot.lines)
    said |= line.find("AreaLightSource \"pointlight\"") != std::string::npos &&
            line.find("1 primitive") != std::string::npos;
  EXPECT_TRUE(said) << "the approximation is reported with the geometry it registered";
}

TEST(PipelineShading, ProfileCountsPerLineAndIsTheSameForAnyThreadCount) {
  const std::string rib = OrthoHeader() +
                          "WorldBegin\nLightSource \"distantlight\" 1\nSurface \"plastic\"\n"
                          "Translate 0 0 5\nSphere 0.8 -0.8 0.8 360\nWorldEnd\n";
  slvm::vm::Profile one, two;
  pipelinetest::RenderOptions how;
  how.threads = 1;
  how.profile = &one;
  Shot a = Render(rib, how);
  how.threads = 2;
  how.profile = &two;
  Shot b = Render(rib, how);
  ASSERT_EQ(a.errors, 0) << a.FirstLine();
  ASSERT_EQ(one.shaders.size(), two.shaders.size());
  std::vector<std::string> names;
  for (const auto& s : one.shaders) names.push_back(s.name);
  EXPECT_EQ(names, (std::vector<std::string>{"distantlight", "plastic"}));  // sorted by name
  for (size_t k = 0; k < one.shaders.size(); ++k) {
    auto la = one.shaders[k].ByLine(), lb = two.shaders[k].ByLine();
    ASSERT_EQ(la.size(), lb.size());
    ASSERT_FALSE(la.empty());
    uint64_t varying = 0;
    for (size_t i = 0; i < la.size(); ++i) {
      EXPECT_EQ(la[i].first, lb[i].first);
      EXPECT_EQ(la[i].second.executions, lb[i].second.executions);
      EXPECT_EQ(la[i].second.activePoints, lb[i].second.activePoints);
      EXPECT_EQ(la[i].second.executions, la[i].second.uniformExecutions + la[i].second.varyingExecutions);
      EXPECT_LE(la[i].second.activePoints, la[i].second.gridPoints);
      varying += la[i].second.varyingExecutions;
    }
    EXPECT_GT(varying, 0u);
  }
  // The plastic body runs once per grid: its executions are a multiple of the grid count.
  const std::string json = one.ToJson();
  EXPECT_NE(json.find("\"name\":\"plastic\""), std::string::npos);
  EXPECT_NE(json.find("\"lines\":[{\"file\":"), std::string::npos);
  EXPECT_NE(one.TopLines(5).find("plastic"), std::string::npos);
}

}  // namespace
