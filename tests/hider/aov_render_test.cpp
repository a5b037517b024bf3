// End to end from RIB: displays, channels, AOVs, crop windows and depth,
// rendered through the Context and the pipeline into files that are read
// back through OpenImageIO and checked against closed forms.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "hider/sampler.h"
#include "reyes/context.h"
#include "reyes/pipeline/pipeline.h"
#include "rib/parser.h"
#include "tests/hider/image_files.h"

namespace {

using hidertest::Read;
using hidertest::ReadImage;
using hidertest::ScopedDir;

struct Result {
  rib::CollectingSink sink;
  int renders = 0;
  bool ok = true;
  std::string Messages() const {
    std::string all;
    for (const std::string& l : sink.lines) all += l + "\n";
    return all;
  }
};

/// Parses and renders rib; `settings` may set a cancel flag or onBlock.
std::unique_ptr<Result> RenderRib(const std::string& rib, reyes::RenderSettings settings = {}) {
  auto result = std::make_unique<Result>();
  reyes::ContextOptions options;
  options.defaultSearchPaths["shader"] = REYES_SHADER_DIR;
  reyes::Context context(
      result->sink,
      [&](std::shared_ptr<const reyes::Scene> scene) {
        result->ok = reyes::RenderScene(*scene, settings, result->sink, nullptr) && result->ok;
        ++result->renders;
      },
      options);
  rib::Parser parser(context, result->sink);
  parser.ParseString(rib, "test.rib");
  return result;
}

/// An orthographic camera whose screen [-1, 1]^2 fills a size x size image.
std::string Camera(int size, const std::string& extra = "") {
  return "Format " + std::to_string(size) + " " + std::to_string(size) +
         " 1\nScreenWindow -1 1 -1 1\nPixelSamples 4 4\nPixelFilter \"box\" 1 1\n"
         "Option \"limits\" \"bucketsize\" [8 8]\n" +
         extra;
}

/// A bilinear patch covering the screen (s to the right, t down) at depth z.
std::string ScreenPatch(double z) {
  const std::string d = std::to_string(z);
  return "Patch \"bilinear\" \"P\" [-1 1 " + d + " 1 1 " + d + " -1 -1 " + d + " 1 -1 " + d + "]\n";
}

/// The mean of f(x, y) over the raster positions of pixel (px, py)'s 4x4
/// samples: what a box filter of width 1 makes of a value varying over the
/// pixel (the samples are jittered, so not the value at the pixel centre).
template <typename F>
double SampleMean(int px, int py, F f) {
  const hider::PixelSampler sampler(4, 4);
  hider::PixelSample samples[16];
  sampler.Generate(px, py, samples);
  double sum = 0;
  for (const hider::PixelSample& ps : samples) sum += f(double(ps.x), double(ps.y));
  return sum / 16.0;
}

/// Renders rib into memory (no display): channels R G B A Z of every pixel.
struct Pixels {
  int width = 0, height = 0;
  std::vector<float> data;  ///< 5 floats per pixel, rows top down
  float At(int x, int y, int c) const {
    return data[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 5 + std::size_t(c)];
  }
};

Pixels RenderPixels(const std::string& rib, const std::string& size) {
  Pixels p;
  reyes::RenderSettings settings;
  settings.writeDisplays = false;
  settings.onBlock = [&](const hider::PixelBlock& block) {
    for (int y = block.rect.y0; y < block.rect.y1; ++y)
      for (int x = block.rect.x0; x < block.rect.x1; ++x)
        for (int c = 0; c < 5; ++c)
          p.data[(std::size_t(y) * std::size_t(p.width) + std::size_t(x)) * 5 + std::size_t(c)] =
              block.At(x, y, c);
  };
  p.width = p.height = std::stoi(size);
  p.data.assign(std::size_t(p.width) * std::size_t(p.height) * 5, -1.0f);
  auto r = RenderRib(rib, settings);
  EXPECT_TRUE(r->ok) << r->Messages();
  EXPECT_EQ(r->sink.ErrorCount(), 0) << r->Messages();
  return p;
}

double AlphaSum(const Pixels& p) {
  double sum = 0;
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x) sum += p.At(x, y, 3);
  return sum;
}

std::string Quote(const std::filesystem::path& p) {
  return "\"" + p.string() + "\"";
}

TEST(RenderDisplays, SeveralDisplaysOneMultiChannelExrHalfAndFloat) {
  const ScopedDir dir("render_multi");
  const auto rgba = dir.path / "rgba.exr", multi = dir.path / "multi.exr",
             half = dir.path / "st_half.exr";
  const std::string rib = Camera(16) + "Display " + Quote(rgba) + " \"openexr\" \"rgba\"\n" +
                          "Display \"+" + multi.string() +
                          "\" \"openexr\" \"rgbaz,s,t,P\" \"string type\" [\"float\"]\n" +
                          "Display \"+" + half.string() + "\" \"openexr\" \"s,t\"\n" +
                          "WorldBegin\nShadingInterpolation \"smooth\"\nSurface \"constant\"\n" +
                          ScreenPatch(3.0) + "WorldEnd\n";
  auto r = RenderRib(rib);
  ASSERT_TRUE(r->ok) << r->Messages();
  EXPECT_EQ(r->sink.ErrorCount(), 0) << r->Messages();

  const ReadImage a = Read(rgba.string());
  EXPECT_EQ(a.spec.nchannels, 4);
  EXPECT_EQ(a.spec.format, OIIO::TypeDesc::HALF);  // half by default

  const ReadImage m = Read(multi.string());
  ASSERT_EQ(m.spec.width, 16);
  ASSERT_EQ(m.spec.height, 16);
  std::vector<std::string> names = m.spec.channelnames;
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names,
            (std::vector<std::string>{"A", "B", "G", "P.x", "P.y", "P.z", "R", "Z", "s", "t"}));
  for (const auto& f : m.spec.channelformats) EXPECT_EQ(f, OIIO::TypeDesc::FLOAT);
  const ReadImage h = Read(half.string());
  EXPECT_EQ(h.spec.format, OIIO::TypeDesc::HALF);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      // s, t are linear across the patch: the box filter over the pixel gives the centre value.
      const float s = float(SampleMean(x, y, [](double sx, double) { return sx / 16.0; }));
      const float t = float(SampleMean(x, y, [](double, double sy) { return sy / 16.0; }));
      EXPECT_NEAR(m.At(x, y, "s"), s, 2e-5f) << x << "," << y;
      EXPECT_NEAR(m.At(x, y, "t"), t, 2e-5f) << x << "," << y;
      EXPECT_NEAR(h.At(x, y, "s"), s, 1e-3f);  // half: 11 bits
      EXPECT_NEAR(h.At(x, y, "t"), t, 1e-3f);
      EXPECT_EQ(m.At(x, y, "Z"), 3.0f);  // depth of the plane
      EXPECT_NEAR(m.At(x, y, "P.z"), 3.0f, 1e-6f);
      EXPECT_NEAR(m.At(x, y, "P.x"), 2.0f * s - 1.0f, 2e-5f);  // camera space
      EXPECT_NEAR(m.At(x, y, "P.y"), 1.0f - 2.0f * t, 2e-5f);
      EXPECT_EQ(m.At(x, y, "A"), 1.0f);
      EXPECT_EQ(a.At(x, y, "R"), 1.0f);  // constant white
    }
}

// Sides 1 hands the hider the front-facing runs of mixed grids: their AOVs too.
TEST(RenderDisplays, NormalOfASphereAtPixelCentres) {
  for (const std::string sides : {"Sides 2\n", "Sides 1\n"}) {
    SCOPED_TRACE(sides);
    const ScopedDir dir("render_sphere");
    const auto out = dir.path / "n.exr";
    const int size = 32;
    const std::string rib = Camera(size, "ShadingRate 0.25\n") + "Display " + Quote(out) +
                            " \"openexr\" \"N,Ng,a\" \"string type\" [\"float\"]\n" +
                            "WorldBegin\nShadingInterpolation \"smooth\"\nSurface \"matte\"\n" +
                            sides +

                            "Translate 0 0 5\nSphere 1 -1 1 360\nWorldEnd\n";
    auto r = RenderRib(rib);
    ASSERT_TRUE(r->ok) << r->Messages();
    const ReadImage img = Read(out.string());
    ASSERT_EQ(img.spec.width, size);
    int checked = 0;
    for (int py = 0; py < size; ++py)
      for (int px = 0; px < size; ++px) {
        const double x = 2.0 * (px + 0.5) / size - 1.0, y = 1.0 - 2.0 * (py + 0.5) / size;
        if (x * x + y * y > 0.75 * 0.75) continue;
        ASSERT_EQ(img.At(px, py, "A"), 1.0f);
        // The outward normal of the unit sphere seen from -z, in camera space.
        const double expect[3] = {x, y, -std::sqrt(1.0 - x * x - y * y)};
        for (const char* name : {"N", "Ng"}) {
          const std::string base(name);
          const double v[3] = {img.At(px, py, base + ".x"), img.At(px, py, base + ".y"),
                               img.At(px, py, base + ".z")};
          const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
          ASSERT_GT(len, 0.0);
          for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(v[c] / len, expect[c], 0.01) << name << " at " << px << "," << py;
        }
        ++checked;
      }
    EXPECT_GT(checked, 400);
    // Where no surface is, every AOV is 0.
    EXPECT_EQ(img.At(0, 0, "N.x"), 0.0f);
    EXPECT_EQ(img.At(0, 0, "N.z"), 0.0f);
    EXPECT_EQ(img.At(0, 0, "A"), 0.0f);
  }
}

// ShadingInterpolation "constant" (the default) gives each micropolygon the
// value at its centre, so it is unbiased: no half-micropolygon shift.
TEST(ConstantShading, AnSAovRampHasNoHalfMicropolygonShift) {
  const ScopedDir dir("constant_ramp");
  const auto out = dir.path / "st.exr";
  const int size = 64;
  const std::string rib = Camera(size, "ShadingRate 1\n") + "Display " + Quote(out) +
                          " \"openexr\" \"s,t\" \"string type\" [\"float\"]\n" +
                          "WorldBegin\nSurface \"constant\"\n" + ScreenPatch(3.0) + "WorldEnd\n";
  auto r = RenderRib(rib);
  ASSERT_TRUE(r->ok) << r->Messages();
  const ReadImage img = Read(out.string());
  ASSERT_EQ(img.spec.width, size);
  // The patch dices 64 x 64 micropolygons, one per pixel: the box filter of
  // the pixel sees its micropolygon's centre value, s = (x + 0.5) / 64.
  double bias[2] = {0, 0}, worst[2] = {0, 0};
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const double e[2] = {img.At(x, y, "s") - (x + 0.5) / size, img.At(x, y, "t") - (y + 0.5) / size};
      for (int c = 0; c < 2; ++c) {
        bias[c] += e[c] / (size * size);
        worst[c] = std::max(worst[c], std::abs(e[c]));
      }
    }
  for (int c = 0; c < 2; ++c) {
    EXPECT_LT(std::abs(bias[c]), 1e-5) << "st"[c];  // a vertex's value: -1/128
    EXPECT_LT(worst[c], 1e-5) << "st"[c];
  }
}

TEST(ConstantShading, MatteSphereLitFromTheCameraFollowsNDotL) {
  const int size = 64;
  for (const std::string interpolation : {"constant", "smooth"}) {
    SCOPED_TRACE(interpolation);
    const std::string rib = Camera(size, "ShadingRate 1\n") + "WorldBegin\nShadingInterpolation \"" +
                            interpolation + "\"\n" +
                            "LightSource \"distantlight\" 1 \"from\" [0 0 0] \"to\" [0 0 1]\n"
                            "Surface \"matte\"\nTranslate 0 0 5\nSphere 1 -1 1 360\nWorldEnd\n";
    const Pixels p = RenderPixels(rib, std::to_string(size));
    // Orthographic: the unit sphere's normal at screen (x, y) faces the
    // light by sqrt(1 - x^2 - y^2), averaged over the pixel's samples.
    double sum2 = 0;
    int n = 0;
    for (int py = 0; py < size; ++py)
      for (int px = 0; px < size; ++px) {
        const double cx = 2.0 * (px + 0.5) / size - 1.0, cy = 1.0 - 2.0 * (py + 0.5) / size;
        if (cx * cx + cy * cy > 0.8 * 0.8) continue;
        const double expect = SampleMean(px, py, [&](double sx, double sy) {
          const double x = 2.0 * sx / size - 1.0, y = 1.0 - 2.0 * sy / size;
          return std::sqrt(std::max(0.0, 1.0 - x * x - y * y));
        });
        const double e = p.At(px, py, 0) - expect;
        sum2 += e * e;
        ++n;
      }
    const double rms = std::sqrt(sum2 / n);
    EXPECT_GT(n, 1500);
    EXPECT_LT(rms, 0.002);  // a vertex's value: 0.0067
  }
}

TEST(RenderDisplays, CropWindowWritesItsDataWindowWithTheSameValues) {
  const ScopedDir dir("render_crop");
  const auto out = dir.path / "crop.exr";
  const std::string rib = Camera(32, "CropWindow 0.25 0.75 0.125 0.5\n") + "Display " + Quote(out) +
                          " \"openexr\" \"rgba,s,t\" \"string type\" [\"float\"]\n" +
                          "WorldBegin\nShadingInterpolation \"smooth\"\nSurface \"constant\"\n" +
                          ScreenPatch(2.0) + "WorldEnd\n";
  auto r = RenderRib(rib);
  ASSERT_TRUE(r->ok) << r->Messages();
  const ReadImage img = Read(out.string());
  // Pixels whose centres are inside the window: x 8..23, y 4..15.
  EXPECT_EQ(img.spec.x, 8);
  EXPECT_EQ(img.spec.y, 4);
  EXPECT_EQ(img.spec.width, 16);
  EXPECT_EQ(img.spec.height, 12);
  EXPECT_EQ(img.spec.full_width, 32);
  EXPECT_EQ(img.spec.full_height, 32);
  for (int y = 4; y < 16; ++y)
    for (int x = 8; x < 24; ++x) {
      EXPECT_NEAR(img.At(x, y, "s"), SampleMean(x, y, [](double sx, double) { return sx / 32.0; }),
                  2e-5);
      EXPECT_NEAR(img.At(x, y, "t"), SampleMean(x, y, [](double, double sy) { return sy / 32.0; }),
                  2e-5);
      EXPECT_EQ(img.At(x, y, "A"), 1.0f);
    }
}

/// Writes a surface shader with output variables into dir.
void WriteAovShader(const std::filesystem::path& dir) {
  std::ofstream(dir / "aovsurf.sl") << "surface aovsurf(output varying color diffuse = 0;\n"
                                       "                 output varying float depth = 0;\n"
                                       "                 output varying float unused = 0;) {\n"
                                       "  diffuse = color(s, t, 0.25);\n"
                                       "  depth = zcomp(P);\n"
                                       "  Oi = Os;\n"
                                       "  Ci = Oi * Cs;\n"
                                       "}\n";
}

TEST(RenderDisplays, ShaderOutputVariablesDeclaredInlineOrFoundInTheShader) {
  const ScopedDir dir("render_outputs");
  WriteAovShader(dir.path);
  const auto declared = dir.path / "declared.exr", inlined = dir.path / "inline.exr";
  const std::string rib =
      Camera(16) + "Option \"searchpath\" \"shader\" [\"" + dir.path.string() + ":&\"]\n" +
      "Declare \"diffuse\" \"varying color\"\n" + "Display " + Quote(declared) +
      " \"openexr\" \"diffuse,depth\" \"string type\" [\"float\"]\n" + "Display \"+" +
      inlined.string() +
      "\" \"openexr\" \"varying color diffuse,Ci\" \"string type\" [\"float\"]\n" +
      "WorldBegin\nShadingInterpolation \"smooth\"\nColor [0.5 0.25 1]\nSurface \"aovsurf\"\n" +
      ScreenPatch(4.0) + "WorldEnd\n";
  auto r = RenderRib(rib);
  ASSERT_TRUE(r->ok) << r->Messages();
  EXPECT_EQ(r->sink.ErrorCount(), 0) << r->Messages();
  const ReadImage d = Read(declared.string());
  const ReadImage i = Read(inlined.string());
  // "depth" is typed by the shader's own declaration (float).
  ASSERT_GE(d.Channel("depth"), 0);
  ASSERT_GE(i.Channel("diffuse.r"), 0);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      const float s = float(SampleMean(x, y, [](double sx, double) { return sx / 16.0; }));
      const float t = float(SampleMean(x, y, [](double, double sy) { return sy / 16.0; }));
      EXPECT_NEAR(d.At(x, y, "diffuse.r"), s, 2e-5f);
      EXPECT_NEAR(d.At(x, y, "diffuse.g"), t, 2e-5f);
      EXPECT_NEAR(d.At(x, y, "diffuse.b"), 0.25f, 1e-6f);
      EXPECT_NEAR(d.At(x, y, "depth"), 4.0f, 1e-5f);
      EXPECT_NEAR(i.At(x, y, "diffuse.r"), s, 2e-5f);
      EXPECT_NEAR(i.At(x, y, "Ci.r"), 0.5f, 1e-6f);
      EXPECT_NEAR(i.At(x, y, "Ci.g"), 0.25f, 1e-6f);
      EXPECT_NEAR(i.At(x, y, "Ci.b"), 1.0f, 1e-6f);
    }
}

TEST(RenderDisplays, AovsCompositeLikeCiWeightedByOpacity) {
  const ScopedDir dir("render_composite");
  const auto out = dir.path / "comp.exr";
  // Left half: red at opacity 0.5 over opaque green; right half: the green only.
  const std::string rib = Camera(16) + "Display " + Quote(out) +
                          " \"openexr\" \"rgba,Cs,s\" \"string type\" [\"float\"]\n" +
                          "WorldBegin\nShadingInterpolation \"smooth\"\nSurface \"constant\"\n"
                          "AttributeBegin\nColor [1 0 0]\nOpacity [0.5 0.5 0.5]\n"
                          "Patch \"bilinear\" \"P\" [-1 1 2 0 1 2 -1 -1 2 0 -1 2]\nAttributeEnd\n"
                          "AttributeBegin\nColor [0 1 0]\n" +
                          ScreenPatch(5.0) + "AttributeEnd\nWorldEnd\n";
  auto r = RenderRib(rib);
  ASSERT_TRUE(r->ok) << r->Messages();
  const ReadImage img = Read(out.string());
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 8; ++x) {
      EXPECT_FLOAT_EQ(img.At(x, y, "Cs.r"), 0.5f);  // 0.5 * red
      EXPECT_FLOAT_EQ(img.At(x, y, "Cs.g"), 0.5f);  // (1 - 0.5) * 1 * green
      EXPECT_FLOAT_EQ(img.At(x, y, "R"), 0.5f);
      EXPECT_FLOAT_EQ(img.At(x, y, "G"), 0.5f);
      EXPECT_FLOAT_EQ(img.At(x, y, "A"), 1.0f);
      // s: 0.5 * s of the half-width front patch + 0.5 * s of the full one.
      const double sFront = SampleMean(x, y, [](double sx, double) { return sx / 8.0; });
      const double sBack = SampleMean(x, y, [](double sx, double) { return sx / 16.0; });
      EXPECT_NEAR(img.At(x, y, "s"), 0.5 * sFront + 0.5 * sBack, 2e-5);
    }
    for (int x = 8; x < 16; ++x) {
      EXPECT_FLOAT_EQ(img.At(x, y, "Cs.r"), 0.0f);
      EXPECT_FLOAT_EQ(img.At(x, y, "Cs.g"), 1.0f);
    }
  }
}

TEST(RenderDisplays, UnknownChannelRefusesOnlyItsDisplay) {
  const ScopedDir dir("render_unknown");
  const auto good = dir.path / "good.exr", bad = dir.path / "bad.exr";
  const std::string rib = Camera(8) + "Display " + Quote(good) + " \"openexr\" \"rgba\"\n" +
                          "Display \"+" + bad.string() +
                          "\" \"openexr\" \"rgba,nosuchvariable\"\n" +
                          "WorldBegin\nShadingInterpolation \"smooth\"\nSurface \"constant\"\n" +
                          ScreenPatch(2.0) + "WorldEnd\n";
  auto r = RenderRib(rib);
  EXPECT_GE(r->sink.ErrorCount(), 1);
  EXPECT_NE(r->Messages().find("test.rib:"), std::string::npos) << r->Messages();
  EXPECT_NE(r->Messages().find("nosuchvariable"), std::string::npos) << r->Messages();
  EXPECT_TRUE(std::filesystem::exists(good));
  EXPECT_FALSE(std::filesystem::exists(bad));
  EXPECT_EQ(hidertest::Entries(dir.path), std::vector<std::string>{"good.exr"});
}

TEST(RenderDisplays, InterruptedRenderLeavesAValidImageOfFinishedBuckets) {
  const ScopedDir dir("render_cancel");
  const auto out = dir.path / "partial.exr";
  const std::string rib = Camera(32) + "Display " + Quote(out) + " \"openexr\" \"rgba\"\n" +
                          "WorldBegin\nShadingInterpolation \"smooth\"\nSurface \"constant\"\n" +
                          ScreenPatch(2.0) + "WorldEnd\n";
  std::atomic<bool> cancel{false};
  reyes::RenderSettings settings;
  settings.cancel = &cancel;
  int blocks = 0;
  settings.onBlock = [&](const hider::PixelBlock&) {
    if (++blocks == 2) cancel = true;  // as SIGINT would, after two buckets
  };
  auto r = RenderRib(rib, settings);
  EXPECT_NE(r->Messages().find("render interrupted"), std::string::npos) << r->Messages();
  EXPECT_EQ(hidertest::Entries(dir.path), std::vector<std::string>{"partial.exr"});
  const ReadImage img = Read(out.string());
  ASSERT_EQ(img.spec.width, 32);
  int finished = 0;
  for (int by = 0; by < 4; ++by)
    for (int bx = 0; bx < 4; ++bx) {
      const float a = img.At(bx * 8, by * 8, "A");
      ASSERT_TRUE(a == 0.0f || a == 1.0f);
      for (int y = by * 8; y < by * 8 + 8; ++y)
        for (int x = bx * 8; x < bx * 8 + 8; ++x) ASSERT_EQ(img.At(x, y, "A"), a);
      finished += a == 1.0f;
    }
  EXPECT_EQ(finished, blocks);
  EXPECT_GE(finished, 2);
  EXPECT_LT(finished, 16);
}

TEST(RenderDisplays, UnwritableDisplayLeavesNoFile) {
  const ScopedDir dir("render_unwritable");
  const auto out = dir.path / "missing" / "x.exr";
  const std::string rib = Camera(8) + "Display " + Quote(out) + " \"openexr\" \"rgba\"\n" +
                          "WorldBegin\nShadingInterpolation \"smooth\"\nSurface \"constant\"\n" +
                          ScreenPatch(2.0) + "WorldEnd\n";
  auto r = RenderRib(rib);
  EXPECT_FALSE(r->ok);
  EXPECT_GE(r->sink.ErrorCount(), 1);
  EXPECT_TRUE(hidertest::Entries(dir.path).empty());
}

// Coverage from RIB: a diced Disk of known radius sums to its area in
// alpha within 0.5% (PixelSamples 4 4, box filter), both projections.
TEST(RenderChecks, DiskCoverageOrthographicAndPerspective) {
  const double kPi = 3.14159265358979323846;
  {
    // Screen [-1, 1] over 64 pixels: radius 0.5 is 16 pixels.
    const Pixels p = RenderPixels(Camera(64) +
                                      "WorldBegin\nSurface \"constant\"\nTranslate 0.03 -0.02 5\n"
                                      "Disk 0 0.5 360\nWorldEnd\n",
                                  "64");
    const double area = kPi * 16.0 * 16.0;
    EXPECT_NEAR(AlphaSum(p), area, 0.005 * area);
  }
  {
    // fov 40 over 96 pixels: a disk of radius 1 at depth 8 facing the eye
    // projects to a circle of radius (1/8) / tan(20 deg) * 48 pixels.
    const Pixels p = RenderPixels(
        "Format 96 96 1\nPixelSamples 4 4\nPixelFilter \"box\" 1 1\n"
        "Projection \"perspective\" \"fov\" [40]\n"
        "WorldBegin\nSurface \"constant\"\nTranslate 0.1 0.05 8\nDisk 0 1 360\nWorldEnd\n",
        "96");
    const double radius = 0.125 / std::tan(20.0 * kPi / 180.0) * 48.0;
    const double area = kPi * radius * radius;
    EXPECT_NEAR(AlphaSum(p), area, 0.005 * area);
  }
}

// Watertight from RIB: a patch split into many grids of many micropolygons
// renders exactly 1.0 in every pixel, at every bucket edge.
TEST(RenderChecks, WatertightPatchIsExactlyOne) {
  const Pixels p =
      RenderPixels(Camera(40, "ShadingRate 0.3\nOption \"limits\" \"gridsize\" [64]\n") +
                       "WorldBegin\nSurface \"constant\"\nRotate 17 0 0 1\nTranslate 0 0 3\n"
                       "Patch \"bilinear\" \"P\" [-3 3 0 3 3 0 -3 -3 0 3 -3 1]\nWorldEnd\n",
                   "40");
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 40; ++x) {
      ASSERT_EQ(p.At(x, y, 3), 1.0f) << x << "," << y;
      ASSERT_EQ(p.At(x, y, 0), 1.0f) << x << "," << y;
    }
}

// Every filter keeps a constant image constant through the pipeline, whose
// buckets must receive every grid within the filter margin.
TEST(RenderChecks, EveryFilterKeepsAConstantImageConstantAtBucketEdges) {
  const char* filters[] = {
      "box 1 1",  "triangle 2 2",    "catmull-rom 4 4",     "gaussian 3 1.5",
      "sinc 4 4", "mitchell 4 4",    "blackman-harris 4 4", "separable-catmull-rom 4 4",
      "disk 3 3", "bessel 6.49 6.49"};
  for (const char* f : filters) {
    std::string name(f), widths;
    widths = name.substr(name.find(' ') + 1);
    name = name.substr(0, name.find(' '));
    const Pixels p = RenderPixels(
        "Format 24 24 1\nScreenWindow -1 1 -1 1\nPixelSamples 3 2\nPixelFilter \"" + name + "\" " +
            widths +
            "\nOption \"limits\" \"bucketsize\" [8 8]\n"
            "WorldBegin\nSurface \"constant\"\nColor [0.25 0.5 0.75]\nTranslate 0 0 2\n"
            "Patch \"bilinear\" \"P\" [-2 2 0 2 2 0 -2 -2 0 2 -2 0]\nWorldEnd\n",
        "24");
    for (int y = 0; y < 24; ++y)
      for (int x = 0; x < 24; ++x)
        for (int c = 0; c < 3; ++c)
          ASSERT_NEAR(p.At(x, y, c), 0.25f * float(c + 1), 2e-6f)
              << name << " pixel " << x << "," << y;
  }
}

// Exposure and Quantize from RIB reach the integer displays.
TEST(RenderChecks, ExposureAndQuantizeFromRib) {
  const ScopedDir dir("render_quantize");
  const auto tif = dir.path / "q.tif", png = dir.path / "d.png";
  // 0.125 exposed by gain 2, gamma 2: (0.25)^(1/2) = 0.5 -> 16 bits: 32767.5 + 0.5 rounds to 32768.
  const std::string rib = Camera(8) + "Exposure 2 2\nQuantize \"rgba\" 65535 0 65535 0\n" +
                          "Display " + Quote(tif) + " \"tiff\" \"rgb\"\n" +
                          "WorldBegin\nSurface \"constant\"\nColor [0.125 0.125 0.125]\n" +
                          ScreenPatch(2.0) + "WorldEnd\n";
  auto r = RenderRib(rib);
  ASSERT_TRUE(r->ok) << r->Messages();
  auto in = OIIO::ImageInput::open(tif.string());
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().format, OIIO::TypeDesc::UINT16);
  std::vector<unsigned short> codes(8 * 8 * 3);
  ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT16, codes.data()));
  for (unsigned short c : codes) ASSERT_EQ(c, 32768);
  // Dither 0.5 on 8 bits: 127.5 + [-0.5, 0.5) gives 127 or 128, half each on average.
  auto r2 = RenderRib(
      Camera(32) + "Exposure 2 2\nQuantize \"rgba\" 255 0 255 0.5\nDisplay " + Quote(png) +
      " \"png\" \"rgb\"\nWorldBegin\nSurface \"constant\"\nColor [0.125 0.125 0.125]\n" +
      ScreenPatch(2.0) + "WorldEnd\n");
  ASSERT_TRUE(r2->ok) << r2->Messages();
  auto in2 = OIIO::ImageInput::open(png.string());
  ASSERT_TRUE(in2);
  std::vector<unsigned char> bytes(32 * 32 * 3);
  ASSERT_TRUE(in2->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, bytes.data()));
  double sum = 0;
  for (unsigned char b : bytes) {
    ASSERT_TRUE(b == 127 || b == 128) << int(b);
    sum += b;
  }
  EXPECT_NEAR(sum / double(bytes.size()), 127.5, 0.1);
}

// The atmosphere runs after the surface: its output variables are AOVs
// too, and the Ci AOV is the colour after it. A name typed differently by
// two displays refuses the second.
TEST(RenderDisplays, AtmosphereOutputsAndConflictingTypes) {
  const ScopedDir dir("render_atmosphere");
  std::ofstream(dir.path / "fogout.sl") << "volume fogout(output varying float fogamount = 0;) {\n"
                                           "  fogamount = zcomp(P) / 10;\n"
                                           "  Ci = Ci * 0.5;\n"
                                           "}\n";
  const auto out = dir.path / "fog.exr", clash = dir.path / "clash.exr";
  const std::string rib =
      Camera(8) + "Option \"searchpath\" \"shader\" [\"" + dir.path.string() + ":&\"]\n" +
      "Display " + Quote(out) + " \"openexr\" \"fogamount,Ci\" \"string type\" [\"float\"]\n" +
      "Display \"+" + clash.string() + "\" \"openexr\" \"color fogamount\"\n" +
      "WorldBegin\nAtmosphere \"fogout\"\nSurface \"constant\"\nColor [1 0.5 0.25]\n" +
      ScreenPatch(4.0) + "WorldEnd\n";
  auto r = RenderRib(rib);
  EXPECT_EQ(r->sink.ErrorCount(), 1) << r->Messages();
  EXPECT_NE(r->Messages().find("fogamount"), std::string::npos) << r->Messages();
  EXPECT_FALSE(std::filesystem::exists(clash));
  const ReadImage img = Read(out.string());
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      EXPECT_NEAR(img.At(x, y, "fogamount"), 0.4f, 1e-6f);
      EXPECT_NEAR(img.At(x, y, "Ci.r"), 0.5f, 1e-6f);
      EXPECT_NEAR(img.At(x, y, "Ci.g"), 0.25f, 1e-6f);
      EXPECT_NEAR(img.At(x, y, "Ci.b"), 0.125f, 1e-6f);
    }
}

}  // namespace
