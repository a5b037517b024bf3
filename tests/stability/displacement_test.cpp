// Displacement with huge amplitudes, with and without a declared bound: a
// displacement inside its bound leaves no holes however large it is, and one
// that leaves its bound is counted and reported once, without a crash, a
// hang or a non-finite pixel.

#include <gtest/gtest.h>

#include <fstream>

#include "tests/stability/stability_util.h"

namespace {

using namespace stability;

const int kSize = 64;

std::string ShaderDir() {
  // One folder a test: ctest runs the tests of this file as parallel
  // processes, which must not rewrite each other's shaders mid-compile.
  const std::string dir = testing::TempDir() + "/stability_displacement." +
                          testing::UnitTest::GetInstance()->current_test_info()->name();
  std::string mkdir = "mkdir -p '" + dir + "'";
  EXPECT_EQ(std::system(mkdir.c_str()), 0);
  // Along N by amp * sin(20 s) sin(20 t): on a square facing an
  // orthographic camera the silhouette stays the square at any amplitude.
  std::ofstream(dir + "/wave.sl") << "displacement wave(float amp = 1;) {\n"
                                     "  P += amp * sin(20 * s) * sin(20 * t) * normalize(N);\n"
                                     "}\n";
  // Across the screen: x grows by amp * (s - 0.5), so a square of side 1
  // becomes (1 + amp) wide; the largest move is amp / 2.
  std::ofstream(dir + "/stretch.sl") << "displacement stretch(float amp = 1;) {\n"
                                        "  P += amp * (s - 0.5) * vector \"object\" (1, 0, 0);\n"
                                        "}\n";
  return dir;
}

/// The square [-0.5, 0.5]^2 facing the camera at `depth`, displaced by `shader`.
std::string Scene(const std::string& dir, const std::string& shader, double amp, double bound, double depth,
                  const std::string& projection = "Projection \"orthographic\"\n") {
  std::string rib = "Format " + std::to_string(kSize) + " " + std::to_string(kSize) +
                    " 1\nPixelSamples 4 4\nPixelFilter \"box\" 1 1\n" + projection +
                    "Option \"searchpath\" \"shader\" [\"" + dir + ":&\"]\nWorldBegin\nSurface \"constant\"\n";
  if (bound > 0) rib += "Attribute \"displacementbound\" \"float sphere\" [" + std::to_string(bound) + "]\n";
  return rib + "Displacement \"" + shader + "\" \"float amp\" [" + std::to_string(amp) + "]\nTranslate 0 0 " +
         std::to_string(depth) + "\nPatch \"bilinear\" \"P\" [-0.5 -0.5 0  0.5 -0.5 0  -0.5 0.5 0  0.5 0.5 0]\n" +
         "WorldEnd\n";
}

/// Raster square of half-width hw (screen units) about the centre.
auto Square(double hwx, double hwy) {
  return [=](double x, double y) {
    return std::abs(ScreenX(x, kSize)) < hwx && std::abs(ScreenY(y, kSize)) < hwy;
  };
}

TEST(StabilityDisplacement, HugeAmplitudeInsideItsBoundLeavesNoHoles) {
  const std::string dir = ShaderDir();
  // Amplitude 1000 along N (2000 times the square's size), bound 1000: the
  // grid folds steeply in depth but stays the square on screen.
  for (double amp : {0.3, 1000.0}) {
    RenderedImage image = RenderRib(Scene(dir, "wave", amp, amp, 3 * amp));
    ASSERT_EQ(image.errors, 0) << (image.lines.empty() ? "" : image.lines.front());
    EXPECT_EQ(image.stats.displacementViolations, 0u) << amp;
    EXPECT_EQ(image.Mentions("displacementbound"), 0) << amp;
    EXPECT_TRUE(AllFinite(image)) << amp;
    EXPECT_EQ(HolesInside(image, 1.0, Square(0.5, 0.5)), 0) << amp;
    EXPECT_EQ(SpillsOutside(image, 1.0, Square(0.5, 0.5)), 0) << amp;
  }
  // Across the screen: the square stretched to 1 + 1.2 = 2.2 wide (beyond
  // the screen window), bound 0.6.
  RenderedImage stretched = RenderRib(Scene(dir, "stretch", 1.2, 0.6, 5));
  EXPECT_EQ(stretched.stats.displacementViolations, 0u);
  EXPECT_EQ(HolesInside(stretched, 1.0, Square(1.1, 0.5)), 0);
  EXPECT_EQ(SpillsOutside(stretched, 1.0, Square(1.1, 0.5)), 0);
}

TEST(StabilityDisplacement, LeavingTheBoundIsCountedAndReportedOnce) {
  const std::string dir = ShaderDir();
  struct Case {
    std::string name, shader;
    double amp, bound;
  };
  const Case cases[] = {
      {"stretch, no bound", "stretch", 1.2, 0.0},
      {"stretch, bound too small", "stretch", 1.2, 0.05},
      {"wave 1e4, no bound", "wave", 1e4, 0.0},
      {"stretch 1e6, no bound", "stretch", 1e6, 0.0},
  };
  for (const Case& c : cases) {
    RenderedImage image = RenderRib(Scene(dir, c.shader, c.amp, c.bound, 5));
    ASSERT_EQ(image.errors, 0) << c.name << ": " << (image.lines.empty() ? "" : image.lines.front());
    EXPECT_GT(image.stats.displacementViolations, 0u) << c.name;
    EXPECT_EQ(image.Mentions("displacementbound"), 1) << c.name;
    EXPECT_TRUE(AllFinite(image)) << c.name;
    EXPECT_EQ(image.stats.buckets, image.stats.bucketsTotal) << c.name;
  }
  // Perspective: a displacement of 1e4 along N throws vertices behind the
  // eye; the render still finishes with a finite image.
  RenderedImage behind = RenderRib(Scene(dir, "wave", 1e4, 0.0, 5, "Projection \"perspective\" \"fov\" [40]\n"));
  ASSERT_EQ(behind.errors, 0) << (behind.lines.empty() ? "" : behind.lines.front());
  EXPECT_GT(behind.stats.displacementViolations, 0u);
  EXPECT_TRUE(AllFinite(behind));
}

}  // namespace
