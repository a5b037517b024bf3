// Surfaces that reach behind the camera (ground planes, sky domes, rooms
// seen from inside) against closed-form coverage: every part in front of
// the near clipping plane renders, nothing else does, and splitting across
// the eye plane stops after a bounded number of steps.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <sstream>
#include <string>

#include "tests/pipeline/render_rib.h"

namespace {

using pipelinetest::RenderedImage;
using V3 = std::array<double, 3>;

constexpr int kSize = 64;

double Dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 Add(const V3& a, const V3& b, double s = 1.0) { return {a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]}; }
V3 Cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

/// Does the eye ray through camera-space direction r hit the surface in front of the eye?
using Hit = std::function<bool(const V3& r)>;

/// The camera-space ray through raster point (x, y) of the kSize x kSize
/// image, fov 90: screen [-1, 1]^2, y up, at z = 1.
V3 Ray(double x, double y) { return {2.0 * x / kSize - 1.0, 1.0 - 2.0 * y / kSize, 1.0}; }

/// The covered fraction of pixel (px, py), integrated on a 16 x 16 lattice,
/// and whether all of it is covered / none of it (the lattice includes the
/// pixel's edges).
struct Coverage {
  double fraction = 0.0;
  bool full = false, empty = false;
};
Coverage PixelCoverage(const Hit& hit, int px, int py) {
  constexpr int n = 16;
  int inside = 0, edgeInside = 0, edgeTotal = 0;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const bool h = hit(Ray(px + double(i) / n, py + double(j) / n));
      ++edgeTotal;
      edgeInside += h;
      if (i < n && j < n) inside += hit(Ray(px + (i + 0.5) / n, py + (j + 0.5) / n));
    }
  Coverage c;
  c.fraction = inside / double(n * n);
  c.full = edgeInside == edgeTotal;
  c.empty = edgeInside == 0;
  return c;
}

/// A rectangle centre c, unit axes e1 e2, half-sides h1 h2, in camera space.
struct Rectangle {
  V3 c, e1, e2;
  double h1, h2;
  V3 Corner(double s1, double s2) const { return Add(Add(c, e1, s1 * h1), e2, s2 * h2); }
  bool Hits(const V3& r) const {
    const V3 n = Cross(e1, e2);
    const double denom = Dot(n, r);
    if (denom == 0.0) return false;
    const double t = Dot(n, c) / denom;
    if (!(t > 0.0)) return false;
    const V3 d = Add({t * r[0], t * r[1], t * r[2]}, c, -1.0);
    return std::abs(Dot(d, e1)) <= h1 && std::abs(Dot(d, e2)) <= h2;
  }
};

/// The rectangle's plane through the point at height -1 below the eye,
/// pitched (about x) and rolled (about z) by the given degrees, 2000 units
/// on a side: a ground plane that reaches far behind the eye.
Rectangle Ground(double pitchDeg, double rollDeg, double half = 1000.0) {
  const double p = pitchDeg * M_PI / 180.0, r = rollDeg * M_PI / 180.0;
  // Pitch the ground's axes x and z about x, then roll both about z.
  V3 e1 = {1.0, 0.0, 0.0}, e2 = {0.0, std::sin(p), std::cos(p)};
  auto roll = [&](const V3& v) {
    return V3{std::cos(r) * v[0] - std::sin(r) * v[1], std::sin(r) * v[0] + std::cos(r) * v[1], v[2]};
  };
  const V3 c = roll({0.0, -1.0, 0.0});
  return {c, roll(e1), roll(e2), half, half};
}

std::string Num(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

std::string Points(const Rectangle& rect, int nu, int nv) {
  std::string out;
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const V3 p = rect.Corner(-1.0 + 2.0 * i / (nu - 1), -1.0 + 2.0 * j / (nv - 1));
      out += Num(p[0]) + " " + Num(p[1]) + " " + Num(p[2]) + " ";
    }
  return out;
}

const std::string kHeader = "Format 64 64 1\nPixelSamples 4 4\nPixelFilter \"box\" 1 1\n"
                            "Projection \"perspective\" \"fov\" [90]\nClipping 0.001 1e30\n";

std::string Scene(const std::string& geometry) {
  return kHeader + "WorldBegin\nSurface \"constant\"\n" + geometry + "WorldEnd\n";
}

/// Checks the image against the closed form: fully covered pixels have
/// alpha 1, uncovered ones 0, partly covered ones are within the error of
/// 16 stratified samples; and the covered area matches.
void ExpectCoverage(const RenderedImage& image, const Hit& hit, const std::string& what) {
  ASSERT_EQ(image.width, kSize) << what;
  ASSERT_EQ(image.errors, 0) << what << ": " << image.FirstLine();
  int wrongFull = 0, wrongEmpty = 0, wrongPartial = 0, full = 0;
  double area = 0.0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const Coverage c = PixelCoverage(hit, x, y);
      const float a = image.Alpha(x, y);
      area += c.fraction;
      if (c.full) {
        ++full;
        wrongFull += a != 1.0f;
      } else if (c.empty) {
        wrongEmpty += a != 0.0f;
      } else {
        wrongPartial += std::abs(a - c.fraction) > 0.5;
      }
    }
  EXPECT_GT(full, 0) << what;
  EXPECT_EQ(wrongFull, 0) << what << ": fully covered pixels without alpha 1";
  EXPECT_EQ(wrongEmpty, 0) << what << ": uncovered pixels with coverage";
  EXPECT_EQ(wrongPartial, 0) << what << ": edge pixels far from their coverage";
  EXPECT_NEAR(image.AlphaSum(), area, 0.01 * kSize * kSize) << what;
  // Bounded splitting: the eye splits are a few hundred at most.
  EXPECT_LT(image.stats.eyeSplits, 5000u) << what;
}

TEST(EyePlane, GroundPlaneBehindTheCameraCoversTheLowerHalf) {
  // The scene: a 2000-unit bilinear patch at y = -1 around the eye.
  const std::string rib =
      Scene("Patch \"bilinear\" \"P\" [-1000 -1 -1000  1000 -1 -1000  -1000 -1 1000  1000 -1 1000]\n");
  for (bool culling : {true, false}) {
    pipelinetest::RenderOptions how;
    how.occlusionCulling = culling;
    RenderedImage image = pipelinetest::Render(rib, how);
    // Below the horizon (rows 33 and down) every pixel is the ground; above it nothing.
    for (int y = 33; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) ASSERT_EQ(image.Alpha(x, y), 1.0f) << x << "," << y;
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < kSize; ++x) ASSERT_EQ(image.Alpha(x, y), 0.0f) << x << "," << y;
    EXPECT_GT(image.stats.eyeSplits, 0u);
    ExpectCoverage(image, [](const V3& r) { return Ground(0, 0).Hits(r); }, culling ? "culled" : "unculled");
  }
}

TEST(EyePlane, PitchedAndRolledPlanesMatchTheirClosedForm) {
  for (double pitch : {-25.0, -5.0, 10.0, 30.0})
    for (double roll : {0.0, 35.0, 80.0}) {
      const Rectangle ground = Ground(pitch, roll);
      const std::string what = "pitch " + Num(pitch) + " roll " + Num(roll);
      const std::string patch = "Patch \"bilinear\" \"P\" [" + Points(ground, 2, 2) + "]\n";
      ExpectCoverage(pipelinetest::Render(Scene(patch)), [&](const V3& r) { return ground.Hits(r); }, what);
    }
}

TEST(EyePlane, PatchMeshesCrossingTheEyePlaneMatchTheirClosedForm) {
  // A bilinear 4 x 4 mesh and a bicubic 7 x 7 mesh (2 x 2 Bezier patches)
  // whose control points lie evenly on the plane: both are exactly the rectangle.
  for (double pitch : {-10.0, 20.0}) {
    const Rectangle ground = Ground(pitch, 15.0, 400.0);
    const Hit hit = [&](const V3& r) { return ground.Hits(r); };
    ExpectCoverage(pipelinetest::Render(Scene("PatchMesh \"bilinear\" 4 \"nonperiodic\" 4 \"nonperiodic\" \"P\" [" +
                                              Points(ground, 4, 4) + "]\n")),
                   hit, "bilinear mesh pitch " + Num(pitch));
    ExpectCoverage(pipelinetest::Render(Scene("PatchMesh \"bicubic\" 7 \"nonperiodic\" 7 \"nonperiodic\" \"P\" [" +
                                              Points(ground, 7, 7) + "]\n")),
                   hit, "bicubic mesh pitch " + Num(pitch));
  }
}

TEST(EyePlane, PolygonMeshRoomSeenFromInside) {
  // Floor and ceiling quads of a polygon mesh around the eye: both halves of the image.
  const std::string mesh =
      "PointsPolygons [4 4] [0 1 3 2  4 6 7 5] \"P\" [-500 -1 -500  500 -1 -500  -500 -1 500  500 -1 500  "
      "-500 2 -500  500 2 -500  -500 2 500  500 2 500]\n";
  const Rectangle floor = Ground(0, 0, 500.0);
  Rectangle ceiling = floor;
  ceiling.c = {0.0, 2.0, 0.0};
  ExpectCoverage(pipelinetest::Render(Scene(mesh)), [&](const V3& r) { return floor.Hits(r) || ceiling.Hits(r); },
                 "room");
}

/// Does the ray from the eye along r hit the sphere (centre c, radius R) at t > 0?
bool HitsSphere(const V3& r, const V3& c, double radius) {
  const double a = Dot(r, r), b = -2.0 * Dot(r, c), cc = Dot(c, c) - radius * radius;
  const double disc = b * b - 4.0 * a * cc;
  if (disc < 0.0) return false;
  const double far = (-b + std::sqrt(disc)) / (2.0 * a);
  return far > 0.0;
}

TEST(EyePlane, SpheresAroundAndBesideTheEyeMatchTheirClosedForm) {
  struct Case {
    V3 c;
    double radius;
  };
  // A sky dome around the eye, a sphere holding the eye off centre, and
  // spheres the eye plane cuts with the eye outside them.
  for (const Case& s : {Case{{0, 0, 0}, 50.0}, Case{{0.5, -0.3, -1.0}, 3.0}, Case{{2.5, 0.0, 0.5}, 2.0},
                        Case{{-1.0, 1.5, 0.2}, 1.6}}) {
    const std::string what = "sphere at " + Num(s.c[0]) + " " + Num(s.c[1]) + " " + Num(s.c[2]);
    const std::string rib = Scene("Translate " + Num(s.c[0]) + " " + Num(s.c[1]) + " " + Num(s.c[2]) +
                                  "\nSphere " + Num(s.radius) + " " + Num(-s.radius) + " " + Num(s.radius) +
                                  " 360\n");
    ExpectCoverage(pipelinetest::Render(rib), [&](const V3& r) { return HitsSphere(r, s.c, s.radius); }, what);
  }
}

TEST(EyePlane, PlaneThroughTheEyeTerminates) {
  // The plane y = 0 holds the eye: it is seen edge on, so it covers nothing
  // but the horizon; the parts around the eye stop splitting at the limit.
  RenderedImage image = pipelinetest::Render(
      Scene("Patch \"bilinear\" \"P\" [-10 0 -10  10 0 -10  -10 0 10  10 0 10]\n"));
  EXPECT_EQ(image.errors, 0);
  EXPECT_LT(image.stats.eyeSplits, 5000u);
  for (int y = 0; y < kSize; ++y) {
    if (y == 31 || y == 32) continue;
    for (int x = 0; x < kSize; ++x) ASSERT_EQ(image.Alpha(x, y), 0.0f) << x << "," << y;
  }
}

}  // namespace
