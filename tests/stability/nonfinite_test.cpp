// Shaders that produce NaN or infinity on part of a surface: the points are
// counted (--stats), reported once, and the micropolygons touching them are
// left out of the image, so the pixels there show what lies behind and no
// NaN reaches the pixel filter; the rest of the image is right.

#include <gtest/gtest.h>

#include <fstream>

#include "tests/stability/stability_util.h"

namespace {

using namespace stability;

const int kSize = 64;

/// Writes the test shaders into a temporary directory; returns it.
std::string ShaderDir() {
  // One folder a test: ctest runs the tests of this file as parallel
  // processes, which must not rewrite each other's shaders mid-compile.
  const std::string dir = testing::TempDir() + "/stability_nonfinite." +
                          testing::UnitTest::GetInstance()->current_test_info()->name();
  std::string mkdir = "mkdir -p '" + dir + "'";
  EXPECT_EQ(std::system(mkdir.c_str()), 0);
  std::ofstream(dir + "/poison.sl")
      << "// Non-finite on the half s < 0.5 of the surface: how depends on kind.\n"
         "surface poison(float kind = 0;) {\n"
         "  float huge = 1e30;\n"
         "  float inf = huge * huge * (1 + s);\n"
         "  Oi = Os;\n"
         "  Ci = Os * Cs;\n"
         "  if (s < 0.5) {\n"
         "    if (kind == 0) Ci = color(inf);\n"
         "    else if (kind == 1) Ci = color(inf - inf);\n"
         "    else if (kind == 2) Oi = color(inf - inf);\n"
         "    else Ci = color(1 / (s - 0.5), sqrt(-1 - s), log(0 * s));\n"
         "  }\n"
         "}\n";
  std::ofstream(dir + "/poison_displace.sl")
      << "displacement poison_displace() {\n"
         "  float huge = 1e30;\n"
         "  if (s < 0.5) P += normalize(N) * huge * huge * (1 + s);\n"
         "}\n";
  return dir;
}

/// A red square [-0.5, 0.5]^2 at depth 5 in front of a green backdrop at depth 10.
std::string Scene(const std::string& dir, const std::string& shading) {
  return OrthoHeader(kSize) + "Option \"searchpath\" \"shader\" [\"" + dir + ":&\"]\nWorldBegin\n" +
         "AttributeBegin\nColor [0 0.25 0]\nSurface \"constant\"\n"
         "Patch \"bilinear\" \"P\" [-2 -2 10  2 -2 10  -2 2 10  2 2 10]\nAttributeEnd\n"
         "AttributeBegin\nColor [1 0 0]\n" +
         shading + "Patch \"bilinear\" \"P\" [-0.5 -0.5 5  0.5 -0.5 5  -0.5 0.5 5  0.5 0.5 5]\nAttributeEnd\n"
                   "WorldEnd\n";
}

// The square covers raster 16..48 in x and y; s runs left to right, so
// s < 0.5 is raster x < 32. Micropolygons are at most a pixel across
// (ShadingRate 1), so pixels 2 px from the line x = 32 are clear of the
// dropped column next to it.
bool InLeftHalf(int x, int y) { return x >= 17 && x <= 29 && y >= 17 && y <= 46; }
bool InRightHalf(int x, int y) { return x >= 34 && x <= 46 && y >= 17 && y <= 46; }

TEST(StabilityNonFinite, NaNAndInfinityAreCountedReportedOnceAndLeftOut) {
  const std::string dir = ShaderDir();
  const char* kinds[] = {"Ci infinite", "Ci NaN", "Oi NaN"};
  const uint64_t squarePoints =
      RenderRib(OrthoHeader(kSize) + "WorldBegin\nSurface \"constant\"\n"
                "Patch \"bilinear\" \"P\" [-0.5 -0.5 5  0.5 -0.5 5  -0.5 0.5 5  0.5 0.5 5]\nWorldEnd\n")
          .stats.shadedPoints;
  for (int kind = 0; kind < 3; ++kind) {
    for (int threads : {1, 3}) {
      RenderedImage image = RenderRib(Scene(dir, "Surface \"poison\" \"float kind\" [" + std::to_string(kind) + "]\n"), threads);
      SCOPED_TRACE(kinds[kind]);
      ASSERT_EQ(image.errors, 0) << (image.lines.empty() ? "" : image.lines.front());
      EXPECT_TRUE(AllFinite(image));
      // About half the square's vertices (s < 0.5) are poisoned: compared
      // with the square's vertex count rendered on its own (same dicing).
      EXPECT_GT(image.stats.nonFinitePoints, 0u);
      const double share = double(image.stats.nonFinitePoints) / double(squarePoints);
      EXPECT_GT(share, 0.4);
      EXPECT_LT(share, 0.55);
      EXPECT_GT(image.stats.nonFiniteMicropolygons, 0u);
      EXPECT_EQ(image.Mentions("NaN or infinite"), 1);
      for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
          if (InLeftHalf(x, y)) {  // the backdrop shows through, untouched
            ASSERT_FLOAT_EQ(image.At(x, y, 0), 0.0f) << x << "," << y;
            ASSERT_FLOAT_EQ(image.At(x, y, 1), 0.25f) << x << "," << y;
            ASSERT_FLOAT_EQ(image.Alpha(x, y), 1.0f) << x << "," << y;
          } else if (InRightHalf(x, y)) {  // the square's good half is right
            ASSERT_FLOAT_EQ(image.At(x, y, 0), 1.0f) << x << "," << y;
            ASSERT_FLOAT_EQ(image.At(x, y, 1), 0.0f) << x << "," << y;
          }
        }
    }
  }
}

TEST(StabilityNonFinite, DisplacementToInfinityIsLeftOut) {
  const std::string dir = ShaderDir();
  RenderedImage image = RenderRib(Scene(dir, "Surface \"constant\"\nDisplacement \"poison_displace\"\n"));
  ASSERT_EQ(image.errors, 0) << (image.lines.empty() ? "" : image.lines.front());
  EXPECT_TRUE(AllFinite(image));
  EXPECT_GT(image.stats.nonFinitePoints, 0u);
  EXPECT_EQ(image.Mentions("NaN or infinite"), 1);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      if (InLeftHalf(x, y)) {
        ASSERT_FLOAT_EQ(image.At(x, y, 1), 0.25f) << x << "," << y;
      }
      if (InRightHalf(x, y)) {
        ASSERT_FLOAT_EQ(image.At(x, y, 0), 1.0f) << x << "," << y;
      }
    }
}

TEST(StabilityNonFinite, GuardedMathStaysFiniteAndIsNotCounted) {
  // 1/(s - 0.5), sqrt of a negative and log(0): the interpreter defines
  // these as 0 (x / 0 = 0, sqrt(x < 0) = 0, log(x <= 0) = 0), so no point is
  // non-finite and the poisoned half is drawn, not left out.
  const std::string dir = ShaderDir();
  RenderedImage image = RenderRib(Scene(dir, "Surface \"poison\" \"float kind\" [3]\n"));
  ASSERT_EQ(image.errors, 0) << (image.lines.empty() ? "" : image.lines.front());
  EXPECT_TRUE(AllFinite(image));
  EXPECT_EQ(image.stats.nonFinitePoints, 0u);
  EXPECT_EQ(image.Mentions("NaN or infinite"), 0);
  for (int y = 17; y <= 46; ++y)
    for (int x = 17; x <= 29; ++x) {
      // Ci = (1 / (s - 0.5), 0, 0): large and negative on the left half.
      ASSERT_LT(image.At(x, y, 0), -1.0f) << x << "," << y;
      ASSERT_FLOAT_EQ(image.At(x, y, 1), 0.0f) << x << "," << y;
    }
}

}  // namespace
