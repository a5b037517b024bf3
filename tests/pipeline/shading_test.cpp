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

/// Renders rib with the standard shaders on the default search path.
Shot Render(const std::string& rib) { return pipelinetest::RenderRib(rib); }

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
}

}  // namespace
