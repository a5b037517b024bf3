// Scale: a scene and its camera scaled by 1e-4 and by 1e4 render the same
// image as at scale 1; the same scene 1e6 units from the world origin (the
// camera moved with it) keeps its shading.

#include <gtest/gtest.h>

#include <cstdio>

#include "tests/stability/stability_util.h"

namespace {

using namespace stability;

std::string Number(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

/// A plastic sphere, a matte torus and a matte ground patch under a distant
/// and a point light, perspective 64 x 64. Every length (the camera's
/// translation included) is multiplied by `scale`, the point light's
/// intensity by scale^2 (it falls off with the square of distance), and
/// `offset` is added to every world position (camera included).
std::string Scene(double scale, double offset) {
  const std::string s = Number(scale), o = Number(offset);
  return PerspectiveHeader(64, 40, "ShadingRate 0.5\n") +
         // camera from world: the world is moved by -offset, then the camera backs off 4 units.
         "Translate 0 " + Number(-0.5 * scale) + " " + Number(4 * scale) + "\nRotate -15 1 0 0\n" +
         "Translate " + Number(-offset) + " 0 " + Number(-offset) + "\n" +
         "WorldBegin\nTranslate " + o + " 0 " + o + "\nScale " + s + " " + s + " " + s + "\n" +
         "LightSource \"distantlight\" 1 \"intensity\" [0.6] \"from\" [1 2 -1] \"to\" [0 0 0]\n"
         "LightSource \"pointlight\" 2 \"intensity\" [" + Number(3.0 * scale * scale) + "] \"from\" [-1.5 2 -1]\n"
         "LightSource \"ambientlight\" 3 \"intensity\" [0.1]\n"
         "AttributeBegin\nColor [0.8 0.3 0.2]\nSurface \"plastic\"\nTranslate 0.3 0 1\nSphere 1 -1 1 360\nAttributeEnd\n"
         "AttributeBegin\nColor [0.2 0.5 0.9]\nSurface \"matte\"\nTranslate -1.3 0.2 2\nRotate 50 1 0 0\n"
         "Torus 0.6 0.25 0 360 360\nAttributeEnd\n"
         "AttributeBegin\nSurface \"matte\"\n"
         "Patch \"bilinear\" \"P\" [-4 -1 -2  4 -1 -2  -4 -1 6  4 -1 6]\nAttributeEnd\nWorldEnd\n";
}

/// The images must agree up to float rounding: camera-space coordinates
/// are the same up to a relative 1e-7, so colours differ by ~1e-6 and only
/// a sample lying within ~1e-5 px of an edge can change sides. Allowed: no
/// pixel off by more than 0.02 (one sample in 16 of a partly covered pixel
/// flipping moves it by at most 1/16 of its contrast, so more than 2% of
/// the pixels over 1e-3 or any over 0.1 means more than rounding).
void ExpectSameImage(const RenderedImage& a, const RenderedImage& b, const std::string& what) {
  ASSERT_EQ(a.rgba.size(), b.rgba.size());
  ASSERT_GT(a.AlphaSum(), 1000.0) << what;  // the scene is on screen
  EXPECT_TRUE(AllFinite(b)) << what;
  ImageDifference d = Compare(a, b, 1e-3);
  EXPECT_LT(d.maxAbs, 0.1) << what;
  EXPECT_LE(d.pixelsOver, int(0.02 * a.width * a.height)) << what << ": max " << d.maxAbs;
  EXPECT_LT(d.rms, 2e-3) << what;
}

TEST(StabilityScale, SceneAndCameraScaledBy1eMinus4And1e4RenderTheSameImage) {
  RenderedImage reference = RenderRib(Scene(1.0, 0.0));
  ASSERT_EQ(reference.errors, 0) << (reference.lines.empty() ? "" : reference.lines.front());
  for (double scale : {1e-4, 1e4}) {
    RenderedImage scaled = RenderRib(Scene(scale, 0.0));
    ASSERT_EQ(scaled.errors, 0) << (scaled.lines.empty() ? "" : scaled.lines.front());
    ExpectSameImage(reference, scaled, "scale " + Number(scale));
  }
}

TEST(StabilityScale, GeometryFarFromTheOriginKeepsItsShading) {
  RenderedImage reference = RenderRib(Scene(1.0, 0.0));
  RenderedImage far = RenderRib(Scene(1.0, 1e6));
  ASSERT_EQ(far.errors, 0) << (far.lines.empty() ? "" : far.lines.front());
  ExpectSameImage(reference, far, "offset 1e6");
}

}  // namespace
