// NuPatch and TrimCurve rendered through the whole pipeline (issue 15),
// against closed forms: a rational NURBS sphere against the analytic disk
// and against the quadric Sphere's image, a parameter sub-range's exact
// rectangle, trimmed squares against the disk's area (kept inside by
// default, removed with "outside"), culling of wholly trimmed pieces, and
// located errors for bad loops and patches.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "tests/pipeline/render_rib.h"

namespace {

using Image = pipelinetest::RenderedImage;

using pipelinetest::Num;

std::string List(const std::vector<double>& values) {
  std::string s = "[";
  for (size_t i = 0; i < values.size(); ++i) s += (i ? " " : "") + Num(values[i]);
  return s + "]";
}

// Orthographic view of [-2,2]^2 over 256 pixels: 64 pixels per unit.
std::string Header(int samples = 4, double shadingRate = 0.5) {
  return "Format 256 256 1\nPixelSamples " + std::to_string(samples) + " " + std::to_string(samples) +
         "\nPixelFilter \"box\" 1 1\nProjection \"orthographic\"\nScreenWindow -2 2 -2 2\nShadingRate " +
         Num(shadingRate) + "\n";
}

constexpr double kPixelsPerUnit = 64.0;
const double kS = std::sqrt(0.5);

struct Weighted {
  double x, y, w;
};
// The unit circle: a rational quadratic NURBS of 9 points (x, y, w).
const std::vector<Weighted> kCircle{{1, 0, 1},   {1, 1, kS},   {0, 1, 1},  {-1, 1, kS}, {-1, 0, 1},
                                    {-1, -1, kS}, {0, -1, 1}, {1, -1, kS}, {1, 0, 1}};
const std::string kCircleKnots = "[0 0 0 0.25 0.25 0.5 0.5 0.75 0.75 1 1 1]";

// The standard 9 x 5 NURBS sphere of radius 1: the circle in u, the
// semicircle (r, z) from the south pole to the north pole in v.
std::string NurbsSphere() {
  const std::vector<Weighted> profile{{0, -1, 1}, {1, -1, kS}, {1, 0, 1}, {1, 1, kS}, {0, 1, 1}};
  std::vector<double> pw;
  for (const Weighted& p : profile)
    for (const Weighted& c : kCircle) {
      const double w = c.w * p.w;
      pw.insert(pw.end(), {w * p.x * c.x, w * p.x * c.y, w * p.y, w});
    }
  return "NuPatch 9 3 " + kCircleKnots + " 0 1 5 3 [0 0 0 0.5 0.5 1 1 1] 0 1 \"Pw\" " + List(pw) + "\n";
}

// A flat order-2 NURBS square over [-1.5, 1.5]^2, parameters [0, 1]^2, with the sub-range given.
std::string FlatSquare(double umin = 0, double umax = 1, double vmin = 0, double vmax = 1) {
  return "NuPatch 2 2 [0 0 1 1] " + Num(umin) + " " + Num(umax) + " 2 2 [0 0 1 1] " + Num(vmin) + " " + Num(vmax) +
         " \"P\" [-1.5 -1.5 0 1.5 -1.5 0 -1.5 1.5 0 1.5 1.5 0]\n";
}

// A TrimCurve loop: the circle of radius r about (cx, cy) in parameter space, one curve.
std::string CircleTrim(double cx, double cy, double r) {
  std::vector<double> u, v, w;
  for (const Weighted& c : kCircle) {
    u.push_back(c.w * (cx + r * c.x));
    v.push_back(c.w * (cy + r * c.y));
    w.push_back(c.w);
  }
  return "TrimCurve [1] [3] " + kCircleKnots + " [0] [1] [9] " + List(u) + " " + List(v) + " " + List(w) + "\n";
}

// The same circle as one loop of two curves (two semicircles of 5 points).
std::string TwoCurveCircleTrim(double cx, double cy, double r) {
  std::vector<double> u, v, w;
  for (int half = 0; half < 2; ++half)
    for (int k = 0; k < 5; ++k) {
      const Weighted& c = kCircle[size_t(4 * half + k)];
      u.push_back(c.w * (cx + r * c.x));
      v.push_back(c.w * (cy + r * c.y));
      w.push_back(c.w);
    }
  return "TrimCurve [2] [3 3] [0 0 0 0.5 0.5 1 1 1 0 0 0 0.5 0.5 1 1 1] [0 0] [1 1] [5 5] " + List(u) + " " +
         List(v) + " " + List(w) + "\n";
}

Image RenderWorld(const std::string& header, const std::string& world) {
  return pipelinetest::RenderClean(header + "WorldBegin\nTranslate 0 0 5\n" + world + "WorldEnd\n");
}

double Rms(const Image& a, const Image& b) {
  double sum = 0.0;
  for (size_t k = 0; k < a.rgba.size(); ++k) sum += (a.rgba[k] - b.rgba[k]) * (a.rgba[k] - b.rgba[k]);
  return std::sqrt(sum / double(a.rgba.size()));
}

TEST(NuPatchRender, RationalSphereCoversTheDiskAndShadesLikeTheQuadric) {
  const std::string lit =
      "LightSource \"distantlight\" 1 \"intensity\" [1] \"from\" [0 0 0] \"to\" [1 -1 2]\nSurface \"matte\"\n";
  const Image nurbs = RenderWorld(Header(), lit + NurbsSphere());
  const Image quadric = RenderWorld(Header(), lit + "Sphere 1 -1 1 360\n");
  // The disk of radius 1: pi * 64^2 pixels. 16 stratified samples per pixel
  // along a 402-pixel outline leave a few pixels of noise (0.05% = 6.4).
  const double disk = M_PI * kPixelsPerUnit * kPixelsPerUnit;
  EXPECT_NEAR(nurbs.AlphaSum(), disk, 0.0005 * disk);
  EXPECT_NEAR(quadric.AlphaSum(), disk, 0.0005 * disk);
  EXPECT_LE(Rms(nurbs, quadric), 0.003);
  std::printf("measured: disk %.1f px, NuPatch sphere %.1f px, Sphere %.1f px, RMS difference %.5f\n", disk,
              nurbs.AlphaSum(), quadric.AlphaSum(), Rms(nurbs, quadric));
  EXPECT_GT(nurbs.Red(128, 128), 0.2f);  // lit, not black
}

TEST(NuPatchRender, SubRangeIsExactlyItsRectangle) {
  // u in [0.25, 0.75], v in [0.5, 1]: x in [-0.75, 0.75], y in [0, 1.5], on
  // pixel edges (64 pixels per unit): 96 x 96 pixels.
  const Image image = RenderWorld(Header(), FlatSquare(0.25, 0.75, 0.5, 1.0));
  EXPECT_NEAR(image.AlphaSum(), 96.0 * 96.0, 0.5);
  // Rows top to bottom: y = 1.5 is row 32, y = 0 is row 128.
  EXPECT_FLOAT_EQ(image.Alpha(128, 80), 1.0f);
  EXPECT_FLOAT_EQ(image.Alpha(128, 140), 0.0f);
  EXPECT_FLOAT_EQ(image.Alpha(90, 100), 1.0f);
  EXPECT_FLOAT_EQ(image.Alpha(70, 100), 0.0f);
}

// The disk of parameter radius r on the 3-unit square: (3 r * 64)^2 pi pixels.
double DiskPixels(double r) { return M_PI * std::pow(3.0 * r * kPixelsPerUnit, 2); }

TEST(NuPatchRender, CircularTrimKeepsTheDiskOrRemovesItWithOutside) {
  // Radius 0.3 in parameters: 57.6 pixels, an outline of 362 pixels; 16
  // stratified samples per pixel leave a few pixels of noise there, and the
  // polyline (1e-5 of the domain from the curve) a hundredth of a pixel: 0.2%
  // (21 pixels) is tight for a per-micropolygon decision, which is off by
  // about half a micropolygon along the outline.
  const double disk = DiskPixels(0.3), square = 192.0 * 192.0;
  const Image inside = RenderWorld(Header(), CircleTrim(0.5, 0.5, 0.3) + FlatSquare());
  EXPECT_NEAR(inside.AlphaSum(), disk, 0.002 * disk);
  EXPECT_FLOAT_EQ(inside.Alpha(128, 128), 1.0f);
  EXPECT_FLOAT_EQ(inside.Alpha(40, 40), 0.0f);
  const Image outside =
      RenderWorld(Header(), "Attribute \"trimcurve\" \"sense\" [\"outside\"]\n" + CircleTrim(0.5, 0.5, 0.3) + FlatSquare());
  EXPECT_NEAR(outside.AlphaSum(), square - disk, 0.002 * disk);
  EXPECT_FLOAT_EQ(outside.Alpha(128, 128), 0.0f);
  EXPECT_FLOAT_EQ(outside.Alpha(40, 40), 1.0f);
  // A loop of two curves is the same disk.
  const Image two = RenderWorld(Header(), TwoCurveCircleTrim(0.5, 0.5, 0.3) + FlatSquare());
  EXPECT_NEAR(two.AlphaSum(), disk, 0.002 * disk);
  std::printf("measured: disk %.1f px: inside %.1f, two-curve loop %.1f; square - disk %.1f px: outside %.1f\n", disk,
              inside.AlphaSum(), two.AlphaSum(), square - disk, outside.AlphaSum());
}

TEST(NuPatchRender, TrimIsDecidedPerSampleNotPerMicropolygon) {
  // Shading rate 64: micropolygons of 8 x 8 pixels. The outline stays exact.
  const double disk = DiskPixels(0.3);
  const Image coarse = RenderWorld(Header(4, 64.0), CircleTrim(0.5, 0.5, 0.3) + FlatSquare());
  EXPECT_NEAR(coarse.AlphaSum(), disk, 0.002 * disk);
  std::printf("measured: disk %.1f px at shading rate 64: %.1f px\n", disk, coarse.AlphaSum());
}

TEST(NuPatchRender, WhollyTrimmedPiecesAreCulled) {
  // A small kept disk (radius 0.05 of the domain): most pieces lie wholly
  // outside it and are culled before dicing.
  const Image full = RenderWorld(Header(), FlatSquare());
  const Image small = RenderWorld(Header(), CircleTrim(0.3, 0.6, 0.05) + FlatSquare());
  EXPECT_NEAR(small.AlphaSum(), DiskPixels(0.05), 0.01 * DiskPixels(0.05));
  EXPECT_GT(small.stats.culled, 0u);
  EXPECT_LT(small.stats.micropolygons * 4, full.stats.micropolygons);
  std::printf("measured: untrimmed %llu grids %llu micropolygons; small disk kept: %llu grids %llu micropolygons, "
              "%llu pieces culled, %.1f px (disk %.1f)\n",
              (unsigned long long)full.stats.grids, (unsigned long long)full.stats.micropolygons,
              (unsigned long long)small.stats.grids, (unsigned long long)small.stats.micropolygons,
              (unsigned long long)small.stats.culled, small.AlphaSum(), DiskPixels(0.05));
}

TEST(NuPatchRender, BadLoopsAndPatchesGiveLocatedErrorsAndTheRenderGoesOn) {
  std::string open = CircleTrim(0.5, 0.5, 0.3);
  open.replace(open.find("[0] [1]"), 7, "[0] [0.5]");  // half a circle: not closed
  const std::string rib = Header() +                                                  // lines 1-6
                          "WorldBegin Translate 0 0 5\n"                              // 7
                          "AttributeBegin\n"                                          // 8
                          + open +                                                    // 9
                          FlatSquare() +                                              // 10: untrimmed
                          "AttributeEnd\n"                                            // 11
                          "NuPatch 2 2 [0 1 0.5 1] 0 1 2 2 [0 0 1 1] 0 1 \"P\" [-1.5 -1.5 0 1.5 -1.5 0 "
                          "-1.5 1.5 0 1.5 1.5 0]\n"                                   // 12: decreasing knots
                          "NuPatch 3 2 [0 0 0.5 1 1] 0 1 2 2 [0 0 1 1] 0 1 \"P\" [-1.5 -1.5 0 1.5 -1.5 0 "
                          "-1.5 1.5 0 1.5 1.5 0]\n"                                   // 13: 4 points for 6
                          "NuPatch 2 1 [0 0 1] 0 1 2 2 [0 0 1 1] 0 1 \"P\" [0 0 0 1 0 0 0 1 0 1 1 0]\n"  // 14: order 1
                          "WorldEnd\n";
  const Image image = pipelinetest::Render(rib);
  EXPECT_EQ(image.renders, 1);
  EXPECT_GE(image.Mentions("test.rib:9: error"), 1) << image.FirstLine();
  EXPECT_GE(image.Mentions("not closed"), 1);
  EXPECT_GE(image.Mentions("test.rib:12: error"), 1);
  EXPECT_GE(image.Mentions("test.rib:13: error"), 1);
  EXPECT_GE(image.Mentions("test.rib:14: error"), 1);
  // The bad loop leaves the square untrimmed: it renders whole.
  EXPECT_NEAR(image.AlphaSum(), 192.0 * 192.0, 1.0);
  EXPECT_EQ(image.Mentions("not rendered"), 0);
}

}  // namespace
