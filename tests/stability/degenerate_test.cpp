// Poles and degenerate corners: the sphere's poles, a cone's apex, a disk's
// centre, the inner point of a torus whose minor radius equals its major
// radius, a bilinear patch with two coincident corners. The diced grids have
// finite, non-zero normals at any dice rate and split depth, and the
// rendered silhouettes have no holes around the degenerate points.

#include <gtest/gtest.h>

#include <functional>

#include "glm/geometric.hpp"
#include "tests/primitives/test_util.h"
#include "tests/stability/stability_util.h"

namespace {

using namespace stability;
using primitives::testing::F;
using primitives::testing::MakeRequest;
using primitives::testing::Param;
using rib::RequestId;

struct DegenerateCase {
  std::string name;
  rib::Request request;
};

std::vector<DegenerateCase> Cases() {
  return {
      {"sphere", MakeRequest(RequestId::Sphere, {F(1), F(-1), F(1), F(360)})},
      {"cone", MakeRequest(RequestId::Cone, {F(1), F(1), F(360)})},
      {"disk", MakeRequest(RequestId::Disk, {F(0), F(1), F(360)})},
      {"torus minor = major", MakeRequest(RequestId::Torus, {F(1), F(1), F(0), F(360), F(360)})},
      {"bilinear patch, two corners coincide",
       MakeRequest(RequestId::Patch, {primitives::testing::S("bilinear")},
                   {Param("vertex point P", {-1, -1, 0, 1, -1, 0, 0, 1, 0, 0, 1, 0})})},
  };
}

/// Every piece of splitting prim `depth` times, alternating u and v.
void AllPieces(const primitives::Primitive& prim, int depth, bool alongU,
               std::vector<std::unique_ptr<primitives::Primitive>>& out) {
  if (depth == 0) return;
  std::vector<std::unique_ptr<primitives::Primitive>> halves;
  prim.Split(alongU ? primitives::SplitDirection::U : primitives::SplitDirection::V, halves);
  for (auto& h : halves) {
    AllPieces(*h, depth - 1, !alongU, out);
    out.push_back(std::move(h));
  }
}

/// The pieces at the four parameter corners after `depth` alternating
/// splits: by then smaller than the inward offset degenerate normals use.
void CornerChains(const primitives::Primitive& prim, int depth,
                  std::vector<std::unique_ptr<primitives::Primitive>>& out) {
  for (int corner = 0; corner < 4; ++corner) {
    std::unique_ptr<primitives::Primitive> piece;
    const primitives::Primitive* at = &prim;
    for (int d = 0; d < depth; ++d) {
      const bool alongU = d % 2 == 0;
      std::vector<std::unique_ptr<primitives::Primitive>> halves;
      at->Split(alongU ? primitives::SplitDirection::U : primitives::SplitDirection::V, halves);
      const bool back = alongU ? (corner & 1) : (corner & 2);
      piece = std::move(back ? halves.back() : halves.front());
      at = piece.get();
    }
    out.push_back(std::move(piece));
  }
}

/// Counts vertices whose plane (N or Ng) is not finite or has zero length
/// (normalize() of a zero normal is NaN in a shader).
int BadNormals(const reyes::Grid& g, const std::vector<float>& plane) {
  int bad = 0;
  for (int k = 0; k < g.VertexCount(); ++k) {
    reyes::Vec3 n = primitives::testing::At(g, plane, k);
    const double len = glm::length(n);
    if (!std::isfinite(len) || !(len > 0.0)) ++bad;
  }
  return bad;
}

TEST(StabilityDegenerate, DicedNormalsAreFiniteAndNonZeroAtEveryRateAndDepth) {
  for (const DegenerateCase& c : Cases()) {
    auto prim = primitives::testing::Make(c.request);
    ASSERT_TRUE(prim) << c.name;
    // Every piece of 6 levels of splits at small rates, the corner pieces of
    // 24 levels, and the whole primitive at rates up to 64.
    std::vector<std::unique_ptr<primitives::Primitive>> pieces;
    AllPieces(*prim, 6, true, pieces);
    AllPieces(*prim, 6, false, pieces);
    CornerChains(*prim, 24, pieces);
    int bad = 0, checked = 0;
    auto check = [&](const primitives::Primitive& piece, int rate) {
      reyes::Grid g;
      piece.Dice(rate, rate, reyes::GridFields(reyes::GridField::P) | reyes::GridField::N | reyes::GridField::Ng, g);
      bad += BadNormals(g, g.N) + BadNormals(g, g.Ng);
      checked += 2 * g.VertexCount();
      for (float p : g.P) ASSERT_TRUE(std::isfinite(p)) << c.name;
    };
    for (const auto& piece : pieces)
      for (int rate : {1, 2, 3, 7}) check(*piece, rate);
    for (int rate : {1, 2, 3, 7, 16, 64}) check(*prim, rate);
    EXPECT_EQ(bad, 0) << c.name << ": " << bad << " of " << checked << " normals are NaN, infinite or zero";
  }
}

// Rendered pole-on: orthographic 64 x 64, every shape's silhouette has radius
// 0.8 (25.6 px) and its degenerate point at the image centre. The matte
// shader normalizes N, so a zero or NaN normal would give a NaN colour (kept
// out of the image as a hole, and counted).
const int kSize = 64;
const double kRadiusPx = 0.8 * kSize / 2.0;

std::string PoleScene(const std::string& geometry) {
  return OrthoHeader(kSize, "Option \"limits\" \"gridsize\" [16]\nShadingRate 0.5\n") +
         "WorldBegin\n"
         "LightSource \"distantlight\" 1 \"intensity\" [1] \"from\" [0 0 0] \"to\" [0 0 1]\n"
         "Surface \"matte\" \"Ka\" [0] \"Kd\" [1]\nTranslate 0 0 5\n" +
         geometry + "WorldEnd\n";
}

struct PoleView {
  std::string name;
  std::string geometry;
  std::function<bool(double, double)> inside;  ///< raster coordinates
  /// Matte under the headlight: N.L at distance rho (pixels) from the centre.
  std::function<double(double)> shade;
  /// Flat shading takes a micropolygon's first vertex: the tolerance is the
  /// slope of N.L there times the micropolygon size (0.7 px at rate 0.5).
  double tolerance;
};

std::vector<PoleView> PoleViews() {
  auto disk = [](double x, double y) { return std::hypot(x - kSize / 2.0, y - kSize / 2.0) < kRadiusPx; };
  // The triangle (-0.8, -0.8) (0.8, -0.8) (0, 0.8) in screen space.
  auto triangle = [](double x, double y) {
    const double sx = ScreenX(x, kSize), sy = ScreenY(y, kSize);
    return sy > -0.8 && sy < 0.8 && std::abs(sx) < 0.8 * (0.8 - sy) / 1.6;
  };
  auto sphere = [](double rho) { return std::sqrt(1.0 - rho * rho / (kRadiusPx * kRadiusPx)); };
  auto flat = [](double) { return 1.0; };
  // A cone as wide as it is high: N is 45 degrees off its axis.
  auto cone = [](double) { return std::sqrt(0.5); };
  // A horn torus (tube radius R = axis distance): the point at rho on the
  // near half has normal (cos phi, sin phi) with rho = R (1 + cos phi).
  auto torus = [](double rho) {
    const double c = rho / (kRadiusPx / 2.0) - 1.0;
    return std::sqrt(1.0 - c * c);
  };
  return {
      {"sphere (pole toward the eye)", "Sphere 0.8 -0.8 0.8 360\n", disk, sphere, 0.02},
      {"sphere (pole a little off the axis)", "Rotate 3 1 1 0\nSphere 0.8 -0.8 0.8 360\n", disk, sphere, 0.06},
      {"cone (apex toward the eye)", "Rotate 180 1 0 0\nCone 0.8 0.8 360\n", disk, cone, 0.02},
      {"disk (centre)", "Disk 0 0.8 360\n", disk, flat, 0.01},
      {"torus minor = major (inner point)", "Torus 0.4 0.4 0 360 360\n", disk, torus, 0.2},
      {"bilinear patch, two corners coincide",
       "Patch \"bilinear\" \"P\" [-0.8 -0.8 0  0.8 -0.8 0  0 0.8 0  0 0.8 0]\n", triangle, flat, 0.01},
  };
}

TEST(StabilityDegenerate, PoleOnViewsAreCoveredWithoutHolesOrSpills) {
  for (const PoleView& view : PoleViews()) {
    RenderedImage image = RenderRib(PoleScene(view.geometry));
    ASSERT_EQ(image.errors, 0) << view.name << ": " << (image.lines.empty() ? "" : image.lines.front());
    EXPECT_TRUE(AllFinite(image)) << view.name;
    EXPECT_EQ(image.stats.nonFinitePoints, 0u) << view.name;
    EXPECT_EQ(HolesInside(image, 1.0, view.inside), 0) << view.name;
    EXPECT_EQ(SpillsOutside(image, 1.0, view.inside), 0) << view.name;
    // The four pixels around the degenerate point are covered and lit as
    // the closed form says (each pixel centre is 0.71 px from the point).
    for (int y = kSize / 2 - 1; y <= kSize / 2; ++y)
      for (int x = kSize / 2 - 1; x <= kSize / 2; ++x) {
        if (!view.inside(x + 0.5, y + 0.5)) continue;
        EXPECT_EQ(image.Alpha(x, y), 1.0f) << view.name << " at " << x << "," << y;
        EXPECT_NEAR(image.Red(x, y), view.shade(std::sqrt(0.5)), view.tolerance)
            << view.name << " at " << x << "," << y;
      }
  }
}

// A disk seen almost edge-on still covers its projected area: the ellipse of
// semi-axes R and R cos(angle). Orthographic 128 x 128, R = 0.9 (57.6 px).
TEST(StabilityDegenerate, GrazingDiskCoversItsProjectedEllipse) {
  const int size = 128;
  const double radiusPx = 0.9 * size / 2.0;
  for (double degrees : {80.0, 89.0, 89.5}) {
    RenderedImage image = RenderRib(OrthoHeader(size) + "WorldBegin\nSurface \"constant\"\nTranslate 0 0 5\nRotate " +
                                    std::to_string(degrees) + " 1 0 0\nDisk 0 0.9 360\nWorldEnd\n");
    ASSERT_EQ(image.errors, 0);
    const double expected = kPi * radiusPx * radiusPx * std::cos(degrees * kPi / 180.0);
    // 16 stratified samples a pixel over a band one pixel high: the estimate
    // of an area A whose boundary crosses ~2 * 2R pixels has an error of a
    // few samples' area per boundary pixel; 5% of A holds at 89.5 degrees
    // (A = 91 px^2, boundary ~230 pixels of 1/16 px^2 samples).
    EXPECT_NEAR(image.AlphaSum(), expected, 0.05 * expected) << degrees << " degrees";
    // The band's centre row is covered over its middle: at 89.5 degrees the
    // ellipse is 0.5 px high, so a pixel there is about half covered.
    EXPECT_GT(image.Alpha(size / 2, size / 2 - 1) + image.Alpha(size / 2, size / 2), 0.3f) << degrees;
  }
}

}  // namespace
