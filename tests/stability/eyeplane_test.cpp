// The eye plane: primitives crossing it terminate and show exactly their
// visible part (checked against ray casting through each pixel centre); a
// camera inside a sphere sees the inside.

#include <gtest/gtest.h>

#include <functional>

#include "tests/stability/stability_util.h"

namespace {

using namespace stability;

const int kSize = 64;  // fov 90: screen x = tan of the angle off the axis

/// The direction through raster (x, y) of the fov-90 camera.
void Ray(double x, double y, double d[3]) {
  d[0] = ScreenX(x, kSize);
  d[1] = ScreenY(y, kSize);
  d[2] = 1.0;
}

std::string Scene(const std::string& geometry, const std::string& attributes = "") {
  return PerspectiveHeader(kSize, 90) + "WorldBegin\nSurface \"constant\"\n" + attributes + geometry + "WorldEnd\n";
}

struct Crossing {
  std::string name;
  std::string geometry;
  std::function<bool(double, double)> hit;  ///< raster: the ray meets the primitive at z > 0
};

std::vector<Crossing> Crossings() {
  // A sphere of radius 1 about (1.2, 0, 0.3): a third of it behind the eye.
  auto sphere = [](double x, double y) {
    double d[3];
    Ray(x, y, d);
    const double c[3] = {1.2, 0.0, 0.3};
    const double a = d[0] * d[0] + d[1] * d[1] + d[2] * d[2], b = d[0] * c[0] + d[1] * c[1] + d[2] * c[2];
    const double cc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2] - 1.0;
    return b > 0.0 && b * b - a * cc >= 0.0;  // the eye is outside: hits ahead iff b > 0
  };
  // The triangle (-1, -0.5, -2) (1, -0.5, -2) (0, -0.5, 4) in the plane y = -0.5.
  auto triangle = [](double x, double y) {
    double d[3];
    Ray(x, y, d);
    if (!(d[1] < 0.0)) return false;
    const double t = -0.5 / d[1], px = t * d[0], pz = t;
    return pz <= 4.0 && std::abs(px) <= (4.0 - pz) / 6.0;
  };
  // The wall x = 0.5, -1 <= y <= 1, -3 <= z <= 5.
  auto wall = [](double x, double y) {
    double d[3];
    Ray(x, y, d);
    if (!(d[0] > 0.0)) return false;
    const double t = 0.5 / d[0];
    return t <= 5.0 && std::abs(t * d[1]) <= 1.0;
  };
  return {
      {"sphere", "Translate 1.2 0 0.3\nSphere 1 -1 1 360\n", sphere},
      {"polygon", "Polygon \"P\" [-1 -0.5 -2  1 -0.5 -2  0 -0.5 4]\n", triangle},
      {"bilinear patch", "Patch \"bilinear\" \"P\" [0.5 -1 -3  0.5 -1 5  0.5 1 -3  0.5 1 5]\n", wall},
  };
}

TEST(StabilityEyePlane, PrimitivesCrossingTheEyePlaneShowTheirVisiblePart) {
  for (const Crossing& c : Crossings()) {
    RenderedImage image = RenderRib(Scene(c.geometry));
    ASSERT_EQ(image.errors, 0) << c.name << ": " << (image.lines.empty() ? "" : image.lines.front());
    EXPECT_GT(image.stats.eyeSplits, 0u) << c.name;
    EXPECT_TRUE(AllFinite(image)) << c.name;
    int inside = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) inside += c.hit(x + 0.5, y + 0.5);
    EXPECT_GT(inside, 100) << c.name;  // the visible part is a real part of the image
    EXPECT_EQ(HolesInside(image, 1.0, c.hit), 0) << c.name;
    EXPECT_EQ(SpillsOutside(image, 1.0, c.hit), 0) << c.name;
  }
}

/// Pixels of an image not fully covered.
int Uncovered(const RenderedImage& image) {
  int n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) n += image.Alpha(x, y) < 1.0f;
  return n;
}

TEST(StabilityEyePlane, CameraInsideASphereSeesTheInside) {
  // Radius 2 about c: the eye is inside. Along the axis the ray meets the
  // sphere at t = cz + sqrt(cz^2 - |c|^2 + 4).
  const double cx = 0.1, cy = 0.0, cz = 0.0;
  const std::string sphere = "Translate " + std::to_string(cx) + " " + std::to_string(cy) + " " + std::to_string(cz) +
                             "\nSphere 2 -2 2 360\n";
  RenderedImage twoSided = RenderRib(Scene(sphere, "Sides 2\n"));
  ASSERT_EQ(twoSided.errors, 0) << (twoSided.lines.empty() ? "" : twoSided.lines.front());
  EXPECT_EQ(Uncovered(twoSided), 0);
  const double c2 = cx * cx + cy * cy + cz * cz, t = cz + std::sqrt(cz * cz - c2 + 4.0);
  // The centre pixel's centre is half a pixel (1/64 screen units) off the axis.
  EXPECT_NEAR(twoSided.depth[size_t(kSize / 2) * kSize + kSize / 2], t, 0.01 * t);
  // Seen from inside the outward normals face away: Sides 1 shows nothing,
  // unless the orientation is reversed.
  RenderedImage oneSided = RenderRib(Scene(sphere, "Sides 1\n"));
  EXPECT_EQ(oneSided.AlphaSum(), 0.0);
  RenderedImage reversed = RenderRib(Scene(sphere, "Sides 1\nReverseOrientation\n"));
  EXPECT_EQ(Uncovered(reversed), 0);
}

TEST(StabilityEyePlane, CameraInsideASphereOffCentreHasNoPinholes) {
  // The pieces split off across the eye plane share their root's dice
  // density: curved neighbours diced at different rates would leave
  // pinholes along their shared edges.
  for (const char* centre : {"0 0 0", "0.3 0.2 -0.4", "0.3 0.2 0.4", "-0.5 0.1 1.2"}) {
    RenderedImage image = RenderRib(Scene(std::string("Translate ") + centre + "\nSphere 2 -2 2 360\n", "Sides 2\n"));
    EXPECT_EQ(Uncovered(image), 0) << centre;
  }
}

}  // namespace
