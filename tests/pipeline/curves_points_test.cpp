// Curves and Points rendered through the whole pipeline (issue 15), against
// closed forms: covered area (the alpha sum, in pixels) of ribbons and
// disks, camera-facing and N-oriented ribbons, sub-pixel widths at several
// shading rates, primitive variables reaching the image, round disks in
// perspective, located errors for bad requests, and bounded memory.
//
// Tolerances. With PixelSamples 4 4 and a 1 x 1 box filter each pixel's
// alpha is the fraction of its 16 jittered samples covered, so the alpha
// sum estimates the covered area without bias; only strata that the
// shape's boundary crosses contribute variance, at most 1/4 * (1/16)^2
// square pixels each. A boundary of B pixels crosses about 4 B strata (a
// sub-pixel ribbon: all of its strata), so the standard deviation is at
// most sqrt(B) / 16 pixels^2; the tests allow 5 of it (SampleTolerance).

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <string>

#include "tests/pipeline/render_rib.h"

namespace {

using Image = pipelinetest::RenderedImage;

constexpr double kPi = 3.14159265358979323846;

using pipelinetest::Num;

// Five standard deviations of the alpha-sum area of a shape whose boundary
// crosses `boundaryPixels` pixels of strata rows or columns (file comment).
double SampleTolerance(double boundaryPixels) { return 5.0 * std::sqrt(4.0 * boundaryPixels / 4.0) / 16.0; }

// Orthographic view of [-2,2]^2 over 128 pixels: 32 pixels per unit.
constexpr double kPixelsPerUnit = 32.0;
std::string Ortho(const std::string& rate = "1") {
  return "Format 128 128 1\nPixelSamples 4 4\nPixelFilter \"box\" 1 1\nProjection \"orthographic\"\n"
         "ScreenWindow -2 2 -2 2\nShadingRate " +
         rate + "\n";
}

Image Render(const std::string& rib) { return pipelinetest::RenderClean(rib); }

TEST(Curves, StraightLinearCurveCoversWidthTimesLength) {
  // Length 3 units (96 px), width 0.25 units (8 px), at a slant so that no
  // edge lines up with the sample strata.
  const double w = 0.25, L = 3.0, a = 0.3;
  const double dx = 0.5 * L * std::cos(a), dy = 0.5 * L * std::sin(a);
  Image image = Render(Ortho() + "WorldBegin\nCurves \"linear\" [2] \"nonperiodic\" \"P\" [" + Num(-dx) + " " +
                       Num(-dy) + " 1 " + Num(dx) + " " + Num(dy) + " 1] \"constantwidth\" [" + Num(w) +
                       "]\nWorldEnd\n");
  const double expected = w * L * kPixelsPerUnit * kPixelsPerUnit;
  EXPECT_NEAR(image.AlphaSum(), expected, SampleTolerance(2 * (w + L) * kPixelsPerUnit));
}

TEST(Curves, DefaultWidthIsOne) {
  Image image = Render(Ortho() + "WorldBegin\nCurves \"linear\" [2] \"nonperiodic\" \"P\" [-1.5 0.1 1 1.5 0.1 1]\n"
                                 "WorldEnd\n");
  EXPECT_NEAR(image.AlphaSum(), 3.0 * 1.0 * kPixelsPerUnit * kPixelsPerUnit, SampleTolerance(8.0 * kPixelsPerUnit));
}

TEST(Curves, CubicCurveWithLinearWidthCoversItsTrapezoid) {
  // A straight Bezier (control points evenly along x, so it is traversed at
  // constant speed), width 0.1 -> 0.5: a trapezoid of area L (w0 + w1) / 2.
  const double w0 = 0.1, w1 = 0.5, L = 3.0;
  Image image = Render(Ortho() + "WorldBegin\nCurves \"cubic\" [4] \"nonperiodic\" \"P\" [-1.5 0.05 1 -0.5 0.05 1 "
                                 "0.5 0.05 1 1.5 0.05 1] \"width\" [" +
                       Num(w0) + " " + Num(w1) + "]\nWorldEnd\n");
  const double expected = L * 0.5 * (w0 + w1) * kPixelsPerUnit * kPixelsPerUnit;
  EXPECT_NEAR(image.AlphaSum(), expected, SampleTolerance((2 * L + w0 + w1) * kPixelsPerUnit));
  // And it is not the constant-width ribbon of either end.
  EXPECT_GT(std::fabs(image.AlphaSum() - L * w1 * kPixelsPerUnit * kPixelsPerUnit), 100.0);
}

// Uniform cubic B-spline point of a periodic curve of n control points c at parameter x in [0, n).
void BSpline(const std::vector<double>& cx, const std::vector<double>& cy, double x, double* px, double* py,
             double* tx, double* ty) {
  const int n = int(cx.size());
  const int s = std::min(int(std::floor(x)), n - 1);
  const double t = x - s;
  const double w[4] = {(1 - t) * (1 - t) * (1 - t) / 6, (3 * t * t * t - 6 * t * t + 4) / 6,
                       (-3 * t * t * t + 3 * t * t + 3 * t + 1) / 6, t * t * t / 6};
  const double dw[4] = {-(1 - t) * (1 - t) / 2, (9 * t * t - 12 * t) / 6, (-9 * t * t + 6 * t + 3) / 6, t * t / 2};
  *px = *py = *tx = *ty = 0;
  for (int a = 0; a < 4; ++a) {
    *px += w[a] * cx[(s + a) % n];
    *py += w[a] * cy[(s + a) % n];
    *tx += dw[a] * cx[(s + a) % n];
    *ty += dw[a] * cy[(s + a) % n];
  }
}

TEST(Curves, CameraFacingRibbonKeepsItsWidthAroundATurningCurve) {
  // A periodic B-spline through 8 points on a circle of radius 1.2 (a
  // smooth closed loop, curvature radius far above the width): area = width
  // times its arclength, integrated here from the basis.
  const int n = 8;
  const double R = 1.2, w = 0.2;
  std::vector<double> cx, cy;
  std::string P;
  for (int k = 0; k < n; ++k) {
    cx.push_back(R * std::cos(2 * kPi * k / n));
    cy.push_back(R * std::sin(2 * kPi * k / n));
    P += Num(cx.back()) + " " + Num(cy.back()) + " 1 ";
  }
  double length = 0.0;
  const int steps = 8000;
  for (int i = 0; i < steps; ++i) {
    double px, py, tx, ty;
    BSpline(cx, cy, (i + 0.5) * n / steps, &px, &py, &tx, &ty);
    length += std::hypot(tx, ty) * n / steps;
  }
  Image image = Render(Ortho() + "Basis \"b-spline\" 1 \"b-spline\" 1\nWorldBegin\nCurves \"cubic\" [8] \"periodic\" "
                                 "\"P\" [" + P + "] \"constantwidth\" [" + Num(w) + "]\nWorldEnd\n");
  const double expected = w * length * kPixelsPerUnit * kPixelsPerUnit;
  EXPECT_NEAR(image.AlphaSum(), expected, SampleTolerance(2 * length * kPixelsPerUnit) + 0.002 * expected);
}

TEST(Curves, CurveGoingInDepthShowsItsWidthProjected) {
  // Orthographic: a curve from z = 1 to z = 5 across the image; its image
  // is a band of width w along the projected segment.
  const double w = 0.2;
  Image image = Render(Ortho() + "WorldBegin\nCurves \"linear\" [2] \"nonperiodic\" \"P\" [-1 -0.5 1 1 0.5 5] "
                                 "\"constantwidth\" [" + Num(w) + "]\nWorldEnd\n");
  const double projected = std::hypot(2.0, 1.0);
  EXPECT_NEAR(image.AlphaSum(), w * projected * kPixelsPerUnit * kPixelsPerUnit,
              SampleTolerance(2 * projected * kPixelsPerUnit));
}

TEST(Curves, CameraFacingInPerspective) {
  // fov 90 on 128 pixels: 64 pixels per unit at z = 1, 32 at z = 2. A curve
  // at z = 2 of length 2 and width 0.25 covers 64 x 8 pixels.
  Image image = Render(
      "Format 128 128 1\nPixelSamples 4 4\nPixelFilter \"box\" 1 1\nProjection \"perspective\" \"fov\" 90\n"
      "WorldBegin\nCurves \"linear\" [2] \"nonperiodic\" \"P\" [-1 0.1 2 1 0.1 2] \"constantwidth\" [0.25]\n"
      "WorldEnd\n");
  EXPECT_NEAR(image.AlphaSum(), 64.0 * 8.0, SampleTolerance(2 * (64.0 + 8.0)));
}

TEST(Curves, NormalOrientsTheRibbon) {
  const std::string curve = "Curves \"linear\" [2] \"nonperiodic\" \"P\" [-1.5 0.1 1 1.5 0.1 1] \"constantwidth\" [0.25] ";
  // N along the view: the ribbon lies across it, full width.
  Image facing = Render(Ortho() + "WorldBegin\n" + curve + "\"N\" [0 0 -1 0 0 -1]\nWorldEnd\n");
  EXPECT_NEAR(facing.AlphaSum(), 3.0 * 0.25 * kPixelsPerUnit * kPixelsPerUnit, SampleTolerance(6.5 * kPixelsPerUnit));
  // N across the view: edge-on, covers nothing.
  Image edgeOn = Render(Ortho() + "WorldBegin\n" + curve + "\"N\" [0 1 0 0 1 0]\nWorldEnd\n");
  EXPECT_LT(edgeOn.AlphaSum(), 1.0);
  // N at 60 degrees from the view: the ribbon shows cos(60) of its width.
  const double c = std::cos(kPi / 3), s = std::sin(kPi / 3);
  Image tilted = Render(Ortho() + "WorldBegin\n" + curve + "\"N\" [0 " + Num(s) + " " + Num(-c) + " 0 " + Num(s) +
                        " " + Num(-c) + "]\nWorldEnd\n");
  EXPECT_NEAR(tilted.AlphaSum(), 3.0 * 0.25 * c * kPixelsPerUnit * kPixelsPerUnit,
              SampleTolerance(6.5 * kPixelsPerUnit));
}

TEST(Curves, SubPixelWidthsCoverWidthTimesLengthAtAnyShadingRate) {
  // 40 hairs 0.2 pixels wide, 96 pixels long, slanted: 40 * 0.2 * 96 = 768
  // square pixels of coverage on average, whatever the shading rate.
  const double w = 0.2 / kPixelsPerUnit, L = 3.0;
  std::string hairs;
  for (int k = 0; k < 40; ++k) {
    const double y = -1.8 + 0.09 * k;
    hairs += "Curves \"cubic\" [4] \"nonperiodic\" \"P\" [-1.5 " + Num(y) + " 1 -0.5 " + Num(y + 0.05) + " 1 0.5 " +
             Num(y + 0.1) + " 1 1.5 " + Num(y + 0.15) + " 1] \"constantwidth\" [" + Num(w) + "]\n";
  }
  const double length = std::hypot(L, 0.15) * kPixelsPerUnit;
  for (const char* rate : {"0.25", "1", "16", "100"}) {
    Image image = Render(Ortho(rate) + "WorldBegin\n" + hairs + "WorldEnd\n");
    EXPECT_NEAR(image.AlphaSum(), 40 * 0.2 * length, SampleTolerance(40 * length)) << "ShadingRate " << rate;
  }
}

TEST(Curves, PrimitiveVariablesReachTheShader) {
  // Two curves with uniform Cs red and blue, and a third with vertex Cs
  // black -> white -> green along it (linear: straight between vertices).
  Image image = Render(Ortho() + "WorldBegin\nSurface \"constant\"\n"
                                 "Curves \"linear\" [2 2] \"nonperiodic\" \"P\" [-1.5 1 1 1.5 1 1 -1.5 -1 1 1.5 -1 1] "
                                 "\"constantwidth\" [0.5] \"uniform color Cs\" [1 0 0 0 0 1]\n"
                                 "Curves \"linear\" [3] \"nonperiodic\" \"P\" [-1.5 0 1 0 0 1 1.5 0 1] "
                                 "\"constantwidth\" [0.5] \"vertex color Cs\" [0 0 0 1 1 1 0 1 0]\n"
                                 "WorldEnd\n");
  // Row of y = 1 is raster row 32, y = -1 is row 96, y = 0 row 64.
  EXPECT_NEAR(image.At(64, 32, 0), 1.0, 1e-4);
  EXPECT_NEAR(image.At(64, 32, 2), 0.0, 1e-4);
  EXPECT_NEAR(image.At(64, 96, 0), 0.0, 1e-4);
  EXPECT_NEAR(image.At(64, 96, 2), 1.0, 1e-4);
  // Vertex Cs: black at x = -1.5, white at 0, green at 1.5, linear between.
  // Pixel 32 (x = -1 + 1/64) is 1/3 + 1/96 of the way from black to white.
  const double f = (-1.0 + 0.5 / kPixelsPerUnit + 1.5) / 1.5;
  EXPECT_NEAR(image.At(32, 64, 0), f, 0.03);
  EXPECT_NEAR(image.At(32, 64, 1), f, 0.03);
  // Pixel 100 (x = 100.5/32 - 2) is that far of the way from white to green.
  EXPECT_NEAR(image.At(100, 64, 0), 1.0 - (100.5 / kPixelsPerUnit - 2.0) / 1.5, 0.03);
  EXPECT_NEAR(image.At(100, 64, 1), 1.0, 1e-3);
}

TEST(Curves, ManyHairsRenderInBoundedMemory) {
  // 20,000 short hairs (the 100,000 of the benchmark, scaled down): the
  // micropolygons held at once stay far below the scene's total.
  std::string P;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const double x = -1.9 + 3.8 * ((k * 7919) % n) / n, y = -1.9 + 3.8 * double(k) / n;
    P += Num(x) + " " + Num(y) + " 1 " + Num(x + 0.02) + " " + Num(y + 0.03) + " 1 " + Num(x + 0.03) + " " +
         Num(y + 0.07) + " 1 " + Num(x + 0.05) + " " + Num(y + 0.1) + " 1 ";
  }
  std::string nverts;
  for (int k = 0; k < n; ++k) nverts += "4 ";
  Image image = Render(Ortho() + "WorldBegin\nCurves \"cubic\" [" + nverts + "] \"nonperiodic\" \"P\" [" + P +
                       "] \"constantwidth\" [0.005]\nWorldEnd\n");
  EXPECT_GT(image.AlphaSum(), 0.0);
  EXPECT_GT(image.stats.micropolygons, uint64_t(n));
  EXPECT_LT(image.stats.peakHeldMicropolygons * 4, image.stats.micropolygons);
}

TEST(Curves, HairAndPointsAreTheSameImageForAnyThreadCount) {
  std::string P, nverts, pts;
  for (int k = 0; k < 3000; ++k) {
    const double x = -1.9 + 3.8 * ((k * 7919) % 3000) / 3000.0, y = -1.9 + 3.8 * k / 3000.0;
    P += Num(x) + " " + Num(y) + " 2 " + Num(x + 0.1) + " " + Num(y - 0.2) + " 1.5 " + Num(x) + " " + Num(y - 0.5) +
         " 1 " + Num(x + 0.2) + " " + Num(y - 0.9) + " 1 ";
    nverts += "4 ";
    pts += Num(y) + " " + Num(x) + " " + Num(1.0 + 0.3 * (k % 7)) + " ";
  }
  const std::string rib = "Format 96 96 1\nPixelSamples 2 2\nProjection \"perspective\" \"fov\" 90\nTranslate 0 0 1\n"
                          "WorldBegin\nLightSource \"distantlight\" 1\nSurface \"plastic\"\nCurves \"cubic\" [" +
                          nverts + "] \"nonperiodic\" \"P\" [" + P +
                          "] \"constantwidth\" [0.01]\nPoints \"P\" [" + pts + "] \"constantwidth\" [0.02]\nWorldEnd\n";
  pipelinetest::RenderOptions one, three;
  one.threads = 1;
  three.threads = 3;
  Image a = pipelinetest::RenderClean(rib, one), b = pipelinetest::RenderClean(rib, three);
  EXPECT_GT(a.AlphaSum(), 100.0);
  EXPECT_TRUE(a.rgba == b.rgba);
}

TEST(Curves, BadRequestsAreLocatedErrors) {
  struct Case {
    const char* rib;
    const char* message;
  };
  const Case cases[] = {
      {"Curves \"cubic\" [3] \"nonperiodic\" \"P\" [0 0 1 1 0 1 2 0 1]", "test.rib:8: error: Curves: nvertices 3"},
      {"Curves \"linear\" [-2] \"nonperiodic\" \"P\" [0 0 1 1 0 1]", "test.rib:8: error: Curves: nvertices -2"},
      {"Curves \"linear\" [2000000000] \"nonperiodic\" \"P\" [0 0 1 1 0 1]", "test.rib:8: error: Curves"},
      {"Curves \"linear\" [2] \"nonperiodic\" \"P\" [0 0 1 1 0 1] \"width\" [1 2 3]", "test.rib:8: error: Curves"},
      {"Curves \"linear\" [2] \"nonperiodic\" \"P\" [0 0 1 1 0 1] \"constantwidth\" [-1]",
       "test.rib:8: error: Curves: constantwidth value 0 (-1) is negative"},
      {"Curves \"linear\" [2] \"nonperiodic\" \"P\" [0 0 1 1 0 1] \"width\" [1 1e38]",
       "test.rib:8: error: Curves: width value 1 (1e+38) is negative, not finite or beyond 1e30"},
      {"Curves \"linear\" [2] \"nonperiodic\" \"P\" [0 0 1 1e38 0 1]",
       "test.rib:8: error: Curves: P value 3 is not finite or beyond 1e30"},
      {"Curves \"linear\" [2 2] \"nonperiodic\" \"P\" [0 0 1 1 0 1 0 1 1 1 1 1] \"uniform color Cs\" [1 0 0]",
       "test.rib:8: error: Curves"},
      {"Curves \"quadratic\" [2] \"nonperiodic\" \"P\" [0 0 1 1 0 1]", "test.rib:8: error: Curves"},
      {"Points \"P\" [0 0 1 1 0 1] \"width\" [1]", "test.rib:8: error: Points"},
      {"Points \"P\" [0 0 1 1 0 1] \"width\" [1 -2]", "test.rib:8: error: Points: width value 1 (-2)"},
      {"Points \"P\" [0 0 1 1 0 1] \"constantwidth\" [1e38]", "test.rib:8: error: Points"},
      {"Points \"P\" [0 0 1 -1e38 0 1]", "test.rib:8: error: Points: P value 3"},
  };
  for (const Case& c : cases) {
    Image image = pipelinetest::Render(Ortho() + "WorldBegin\n" + c.rib + "\nWorldEnd\n");
    EXPECT_GE(image.errors, 1) << c.rib;
    EXPECT_GE(image.Mentions(c.message), 1) << c.rib << "\n" << image.FirstLine();
    EXPECT_EQ(image.renders, 1) << c.rib;
  }
}

TEST(Points, DisjointDisksCoverTheirArea) {
  // 10 x 10 points of width 0.2 units (6.4 px) on a 0.35-unit lattice.
  const double w = 0.2;
  std::string P;
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 10; ++i) P += Num(-1.6 + 0.35 * i) + " " + Num(-1.6 + 0.35 * j) + " 1 ";
  Image image = Render(Ortho() + "WorldBegin\nPoints \"P\" [" + P + "] \"constantwidth\" [" + Num(w) + "]\nWorldEnd\n");
  const double r = 0.5 * w * kPixelsPerUnit;
  EXPECT_NEAR(image.AlphaSum(), 100 * kPi * r * r, SampleTolerance(100 * 2 * kPi * r));
}

TEST(Points, PerPointWidthAndColour) {
  // Two points: width 0.5 red and width 0.25 green (vertex width, varying Cs).
  Image image = Render(Ortho() + "WorldBegin\nSurface \"constant\"\nPoints \"P\" [-1 0 1 1 0 1] \"width\" [0.5 0.25] "
                                 "\"varying color Cs\" [1 0 0 0 1 0]\nWorldEnd\n");
  double red = 0, green = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      red += image.At(x, y, 0);
      green += image.At(x, y, 1);
    }
  const double r0 = 0.25 * kPixelsPerUnit, r1 = 0.125 * kPixelsPerUnit;
  EXPECT_NEAR(red, kPi * r0 * r0, SampleTolerance(2 * kPi * r0));
  EXPECT_NEAR(green, kPi * r1 * r1, SampleTolerance(2 * kPi * r1));
  EXPECT_NEAR(image.At(32, 64, 0), 1.0, 1e-4);  // x = -1: the red disk's centre
  EXPECT_NEAR(image.At(96, 64, 1), 1.0, 1e-4);  // x = 1: the green one's
}

TEST(Points, UserVariablesReachTheShader) {
  // A vertex float per point and a uniform colour for all, read by a shader.
  const std::string dir = pipelinetest::ShaderDir(
      "points_vars", {{"showk.sl", "surface showk(varying float k = 0; uniform color tint = 0) {\n"
                                   "  Oi = 1; Ci = color(k, 0, 0) + tint;\n}\n"}});
  pipelinetest::RenderOptions how;
  how.shaderPath = dir;
  Image image = pipelinetest::RenderClean(Ortho() + "WorldBegin\nSurface \"showk\"\nPoints \"P\" [-1 0 1 1 0 1] "
                                                    "\"constantwidth\" [0.5] \"vertex float k\" [0.25 0.75] "
                                                    "\"uniform color tint\" [0 0 0.5]\nWorldEnd\n",
                                          how);
  EXPECT_NEAR(image.At(32, 64, 0), 0.25, 1e-5);  // x = -1
  EXPECT_NEAR(image.At(96, 64, 0), 0.75, 1e-5);  // x = 1
  EXPECT_NEAR(image.At(96, 64, 2), 0.5, 1e-5);
}

TEST(Points, PerspectiveKeepsDisksRound) {
  // fov 90 on 128 pixels: 64 pixels per unit at z = 1. A point of width 1 at
  // (1.5, 1, 4), off the axis where a sphere's projection would stretch:
  // radius 0.5 * 64 / 4 = 8 pixels, centre (64 + 1.5 * 16, 64 - 16).
  Image image = Render("Format 128 128 1\nPixelSamples 4 4\nPixelFilter \"box\" 1 1\nProjection \"perspective\" "
                       "\"fov\" 90\nWorldBegin\nPoints \"P\" [1.5 1 4] \"constantwidth\" [1]\nWorldEnd\n");
  const double r = 8.0;
  EXPECT_NEAR(image.AlphaSum(), kPi * r * r, SampleTolerance(2 * kPi * r));
  // Extent in x and in y: the covered columns and rows, equal for a disk.
  int x0 = 1000, x1 = -1, y0 = 1000, y1 = -1;
  double cx = 0, cy = 0, sum = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const double a = image.Alpha(x, y);
      if (a <= 0) continue;
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
      y0 = std::min(y0, y);
      y1 = std::max(y1, y);
      cx += a * (x + 0.5);
      cy += a * (y + 0.5);
      sum += a;
    }
  EXPECT_EQ(x1 - x0, y1 - y0);
  EXPECT_NEAR(x1 - x0 + 1, 2 * r, 1.0);
  EXPECT_NEAR(cx / sum, 64 + 1.5 * 16, 0.2);
  EXPECT_NEAR(cy / sum, 64 - 16, 0.2);
}

TEST(Points, ManyPointsSplitIntoChunks) {
  // 50,000 tiny points over the image (several chunks of 4096): every one
  // is drawn once (coverage), and the grids held at once stay bounded. One
  // worker: how many buckets are in flight at once (and so the peak held)
  // would otherwise follow the machine's load (it reached n under ctest -j2).
  const tbb::global_control oneThread(tbb::global_control::max_allowed_parallelism, 1);
  const int n = 50000;
  const double w = 0.5 / kPixelsPerUnit;  // half a pixel
  std::string P;
  for (int k = 0; k < n; ++k) {
    const int i = k % 250, j = k / 250;
    P += Num(-1.99 + 0.0159 * i) + " " + Num(-1.99 + 0.0199 * j) + " 1 ";
  }
  Image image = Render(Ortho() + "WorldBegin\nPoints \"P\" [" + P + "] \"constantwidth\" [" + Num(w) + "]\nWorldEnd\n");
  const double r = 0.25;
  EXPECT_NEAR(image.AlphaSum(), n * kPi * r * r, SampleTolerance(n * 2 * kPi * r) + 0.02 * n * kPi * r * r);
  EXPECT_EQ(image.stats.micropolygons, uint64_t(n));
  EXPECT_LT(image.stats.peakHeldMicropolygons, uint64_t(n));
}

}  // namespace
