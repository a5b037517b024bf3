// SubdivisionMesh rendered through the whole pipeline (issue 14), against
// closed forms and independent computations: the uniform bicubic B-spline
// patch mesh over the same control points, the Catmull-Clark limit of a
// cube's face centre worked out from the subdivision masks, a fully creased
// cube's coverage, holes and boundary rules on an open flat grid, and no
// cracks in a displaced mesh at any shading rate.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tests/pipeline/render_rib.h"

namespace {

using Image = pipelinetest::RenderedImage;

using pipelinetest::Num;

// Orthographic view of [-2,2]^2 over `size` pixels (size / 4 pixels per unit).
std::string Ortho(int size, const std::string& extra = "") {
  return "Format " + std::to_string(size) + " " + std::to_string(size) +
         " 1\nPixelSamples 4 4\nPixelFilter \"box\" 1 1\nProjection \"orthographic\"\n"
         "ScreenWindow -2 2 -2 2\nShadingRate 0.5\n" +
         extra;
}

Image Render(const std::string& rib, const std::string& shaderPath = "") {
  pipelinetest::RenderOptions how;
  how.shaderPath = shaderPath;
  return pipelinetest::RenderClean(rib, how);
}

// An n x n vertex grid over [-1.5, 1.5]^2 with heights h(i, j): "P" values,
// and the (n-1)^2 quads (counterclockwise seen from -z) as nverts/verts.
struct Grid {
  int n;
  std::string P, nverts, verts;
};

template <class Height>
Grid MakeGrid(int n, Height h) {
  Grid g{n, "", "", ""};
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      g.P += Num(-1.5 + 3.0 * i / (n - 1)) + " " + Num(-1.5 + 3.0 * j / (n - 1)) + " " + Num(h(i, j)) + " ";
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const int a = j * n + i;
      g.nverts += "4 ";
      g.verts += std::to_string(a) + " " + std::to_string(a + 1) + " " + std::to_string(a + n + 1) + " " +
                 std::to_string(a + n) + " ";
    }
  return g;
}

double Rms(const Image& a, const Image& b) {
  double sum = 0.0;
  for (size_t k = 0; k < a.rgba.size(); ++k) sum += (a.rgba[k] - b.rgba[k]) * (a.rgba[k] - b.rgba[k]);
  return std::sqrt(sum / double(a.rgba.size()));
}

TEST(Subdivision, InteriorOfARegularGridIsTheUniformBicubicBSpline) {
  // 6 x 6 control points: Catmull-Clark over the 3 x 3 interior faces (the
  // 16 boundary faces are holes, which leave their neighbours unchanged) is
  // the B-spline PatchMesh of the same points, 3 x 3 patches.
  Grid g = MakeGrid(6, [](int i, int j) { return 0.5 * std::sin(1.3 * i) * std::cos(0.9 * j); });
  std::string holes;
  int nholes = 0;
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 5; ++i)
      if (i == 0 || j == 0 || i == 4 || j == 4) {
        holes += std::to_string(j * 5 + i) + " ";
        ++nholes;
      }
  const std::string scene = Ortho(96, "WorldBegin\nLightSource \"distantlight\" 1 \"from\" [0 0 0] \"to\" [0.3 0.4 1]\n"
                                      "Surface \"matte\"\nTranslate 0 0 5\nRotate 20 1 0 0\n");
  Image subd = Render(scene + "SubdivisionMesh \"catmull-clark\" [" + g.nverts + "] [" + g.verts +
                      "] [\"hole\"] [" + std::to_string(nholes) + " 0] [" + holes + "] [] \"P\" [" + g.P +
                      "]\nWorldEnd\n");
  Image bspline = Render(scene + "Basis \"b-spline\" 1 \"b-spline\" 1\nPatchMesh \"bicubic\" 6 \"nonperiodic\" 6 "
                                 "\"nonperiodic\" \"P\" [" + g.P + "]\nWorldEnd\n");
  ASSERT_GT(bspline.AlphaSum(), 500.0);
  EXPECT_NEAR(subd.AlphaSum(), bspline.AlphaSum(), 0.002 * bspline.AlphaSum());
  EXPECT_LE(Rms(subd, bspline), 1e-3);
}

// The Catmull-Clark cube [-1,1]^3 (8 vertices, 6 quads, outward).
const std::string kCubeP = "\"P\" [-1 -1 -1  1 -1 -1  1 1 -1  -1 1 -1  -1 -1 1  1 -1 1  1 1 1  -1 1 1]";
const std::string kCubeFaces = "[4 4 4 4 4 4] [0 3 2 1  4 5 6 7  0 1 5 4  1 2 6 5  2 3 7 6  3 0 4 7]";

TEST(Subdivision, CubeFaceCentreIsAtTheLimitOfTheMasks) {
  // After one Catmull-Clark step the face centre (0,0,-1) is a regular
  // vertex; its edge neighbours are the edge points of the face's edges,
  // ((1,-1,-1) + (-1,-1,-1) + (0,0,-1) + (0,-1,0)) / 4 -> z = -3/4, and its
  // diagonal neighbours the new corners (Q + 2R) / 3 with Q = -1/3 and
  // R = -2/3 per component -> z = -5/9. The valence-4 limit mask
  // (16 v + 4 sum e + sum f) / 36 gives z = -(16 + 12 + 20/9) / 36.
  const double limit = (16.0 + 4 * 4 * 0.75 + 4 * 5.0 / 9.0) / 36.0;
  EXPECT_NEAR(limit, 0.839506, 1e-6);
  // A window of 0.2 x 0.2 units round the face centre over 32 pixels: the
  // centre pixels lie within 0.005 of it, where the surface departs from
  // its tangent plane by well under 1e-4.
  Image image = Render("Format 32 32 1\nPixelSamples 4 4\nPixelFilter \"box\" 1 1\nProjection \"orthographic\"\n"
                       "ScreenWindow -0.1 0.1 -0.1 0.1\nShadingRate 0.5\nWorldBegin\nSurface \"constant\"\n"
                       "Translate 0 0 5\nSubdivisionMesh \"catmull-clark\" " + kCubeFaces + " [] [] [] [] " + kCubeP +
                       "\nWorldEnd\n");
  // The centre pixels see the face z = -1 pushed in to z = -limit: depth 5 - limit.
  for (int y : {15, 16})
    for (int x : {15, 16}) EXPECT_NEAR(image.depth[size_t(y) * 32 + size_t(x)], 5.0 - limit, 1e-4) << x << "," << y;
}

TEST(Subdivision, CubeWithEveryEdgeInfinitelySharpIsTheCube) {
  std::string creases, creaseArgs, creaseInts, creaseFloats;
  const int edges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  for (const auto& e : edges) {
    creases += "\"crease\" ";
    creaseArgs += "2 1 ";
    creaseInts += std::to_string(e[0]) + " " + std::to_string(e[1]) + " ";
    creaseFloats += "10 ";
  }
  const std::string mesh = "SubdivisionMesh \"catmull-clark\" " + kCubeFaces + " [" + creases +
                           "\"corner\"] [" + creaseArgs + "8 1] [" + creaseInts + "0 1 2 3 4 5 6 7] [" + creaseFloats +
                           "10] " + kCubeP + "\n";
  Image image = Render(Ortho(64) + "WorldBegin\nSurface \"constant\"\nTranslate 0 0 5\n" + mesh + "WorldEnd\n");
  // The face z = -1 seen head-on: 2 x 2 units at 16 pixels per unit.
  EXPECT_NEAR(image.AlphaSum(), 32.0 * 32.0, 0.01 * 32.0 * 32.0);
  EXPECT_NEAR(image.depth[32 * 64 + 32], 4.0, 1e-4);
  EXPECT_NEAR(image.depth[18 * 64 + 18], 4.0, 1e-4);  // near a corner: still the flat face
}

// An open flat 4 x 4 vertex grid (3 x 3 quads of 1 unit) in z = 0.
std::string FlatGrid(const std::string& tags) {
  Grid g = MakeGrid(4, [](int, int) { return 0.0; });
  return "SubdivisionMesh \"catmull-clark\" [" + g.nverts + "] [" + g.verts + "] " + tags + " \"P\" [" + g.P + "]\n";
}

double FlatCoverage(const std::string& tags) {
  Image image = Render(Ortho(64) + "WorldBegin\nSurface \"constant\"\nTranslate 0 0 5\n" + FlatGrid(tags) +
                       "WorldEnd\n");
  return image.AlphaSum();
}

TEST(Subdivision, HoleRemovesExactlyItsFace) {
  // The centre face of a flat uniform grid is a regular B-spline patch that
  // reproduces its square (linear precision): the hole takes 1 x 1 units =
  // 16 x 16 pixels, nothing else.
  const double full = FlatCoverage("[\"interpolateboundary\"] [0 0] [] []");
  const double holed = FlatCoverage("[\"interpolateboundary\" \"hole\"] [0 0 1 0] [4] []");
  EXPECT_NEAR(full - holed, 256.0, 3.0);
}

TEST(Subdivision, InterpolateBoundaryRules) {
  // 0: boundary faces are not rendered, only the centre face (1 x 1 units).
  EXPECT_NEAR(FlatCoverage("[\"interpolateboundary\"] [1 0] [0] []"), 256.0, 3.0);
  // 1: edges and corners interpolated: the flat grid's limit is its whole 3 x 3 square.
  const double edgesAndCorners = FlatCoverage("[\"interpolateboundary\"] [1 0] [1] []");
  EXPECT_NEAR(edgesAndCorners, 48.0 * 48.0, 0.01 * 48.0 * 48.0);
  // 2: edges only: the corners are smooth boundary vertices and are cut off.
  const double edgesOnly = FlatCoverage("[\"interpolateboundary\"] [1 0] [2] []");
  EXPECT_LT(edgesOnly, edgesAndCorners - 20.0);
  EXPECT_GT(edgesOnly, 0.9 * edgesAndCorners);
}

TEST(Subdivision, DisplacedMeshHasNoCracksAtAnyShadingRate) {
  // A Catmull-Clark cube (a rounded box) with noise displacement, seen from
  // a face: every pixel well inside its silhouette is covered.
  const std::string dir = pipelinetest::ShaderDir(
      "subdiv", {{"bumps.sl",
                  "displacement bumps(float amount = 0.05;) { P += amount * (noise(4 * P) - 0.5) * normalize(N); "
                  "N = calculatenormal(P); }\n"}});
  for (const char* rate : {"4", "1", "0.25"}) {
    const std::string rib = "Format 96 96 1\nPixelSamples 4 4\nPixelFilter \"box\" 1 1\nProjection \"orthographic\"\n"
                            "Option \"limits\" \"gridsize\" [16]\nScreenWindow -1.5 1.5 -1.5 1.5\nShadingRate " + std::string(rate) +
                            "\nWorldBegin\nAttribute \"displacementbound\" \"sphere\" [0.05]\nDisplacement \"bumps\"\n"
                            "Surface \"constant\"\nTranslate 0 0 5\nRotate 25 1 1 0\nSubdivisionMesh \"catmull-clark\" " +
                            kCubeFaces + " [] [] [] [] " + kCubeP + "\nWorldEnd\n";
    Image image = Render(rib, dir);
    // 32 pixels per unit; the rounded box contains the ball of radius 0.8
    // (its face centres lie at 0.8395), less the displacement.
    const int holes = pipelinetest::HolesInside(image, 1.0, [](double x, double y) {
      return std::hypot(x - 48.0, y - 48.0) < 32.0 * (0.8 - 0.03);
    });
    EXPECT_EQ(holes, 0) << "ShadingRate " << rate;
    EXPECT_GT(image.AlphaSum(), 3.14 * 24.0 * 24.0) << "ShadingRate " << rate;
  }
}

TEST(Subdivision, SameImageForOneAndThreeThreads) {
  const std::string rib = Ortho(64) + "WorldBegin\nSurface \"matte\"\nLightSource \"distantlight\" 1\n"
                          "Translate 0 0 5\nRotate 30 1 1 0\nSubdivisionMesh \"catmull-clark\" " + kCubeFaces +
                          " [] [] [] [] " + kCubeP + "\nWorldEnd\n";
  pipelinetest::RenderOptions one, three;
  one.threads = 1;
  three.threads = 3;
  Image a = pipelinetest::Render(rib, one), b = pipelinetest::Render(rib, three);
  ASSERT_EQ(a.rgba.size(), b.rgba.size());
  EXPECT_EQ(a.rgba, b.rgba);
  EXPECT_EQ(a.depth, b.depth);
}

TEST(Subdivision, BadMeshesAreErrorsAndTheSceneRenders) {
  const std::string head = Ortho(32) + "WorldBegin\nSurface \"constant\"\nTranslate 0 0 5\n";
  const std::string sphere = "Sphere 0.5 -0.5 0.5 360\n";
  for (const std::string& mesh : {
           std::string("SubdivisionMesh \"catmull-clark\" [4] [0 1 2 9] [] [] [] [] \"P\" [0 0 0 1 0 0 1 1 0 0 1 0]\n"),
           std::string("SubdivisionMesh \"catmull-clark\" [-4] [0 1 2 3] [] [] [] [] \"P\" [0 0 0 1 0 0 1 1 0 0 1 0]\n"),
           std::string("SubdivisionMesh \"catmull-clark\" [4] [0 1 2 3] [\"crease\"] [5 1] [0 1] [10] \"P\" [0 0 0 1 0 "
                       "0 1 1 0 0 1 0]\n"),
           std::string("SubdivisionMesh \"catmull-clark\" [] [] [] [] [] []\n"),
           std::string("SubdivisionMesh \"loop\" [4] [0 1 2 3] [] [] [] [] \"P\" [0 0 0 1 0 0 1 1 0 0 1 0]\n"),
           std::string("SubdivisionMesh \"catmull-clark\" [3 3 3] [0 1 2  0 1 3  0 1 4] [] [] [] [] \"P\" [0 0 0 1 0 "
                       "0 0 1 0 0 -1 0 0 0 1]\n"),
       }) {
    pipelinetest::RenderOptions how;
    Image image = pipelinetest::Render(head + mesh + sphere + "WorldEnd\n", how);
    EXPECT_GT(image.errors + image.Mentions("warning"), 0) << mesh;
    EXPECT_EQ(image.renders, 1) << mesh;
    // The sphere still renders: radius 0.5 at 8 pixels per unit = 4 pixels.
    EXPECT_NEAR(image.AlphaSum(), 3.14159 * 16.0, 6.0) << mesh;
  }
}

TEST(Subdivision, CreaseMethodByNameOrNumber) {
  // A crease chain round the cube's front face whose sharpness changes from
  // edge to edge (1, 3, 1, 3): Chaikin's rule smooths the sharpness along
  // the chain, the normal rule does not, so the two differ; PRMan's string
  // form and the integer form of each give the same image.
  auto cube = [&](const std::string& method) {
    std::string tags = "[\"crease\"" + std::string(method.empty() ? "" : " \"creasemethod\"") + "]";
    std::string nargs, strings, ints = "[0 3 2 1 0", floats = "[1 3 1 3";
    if (method.empty()) {
      nargs = "[5 4]";
    } else if (method[0] == '"') {
      nargs = "[5 4 0  0 0 1]";
      strings = " [" + method + "]";
    } else {
      nargs = "[5 4  1 0]";
      ints += " " + method;
    }
    return Ortho(64) + "WorldBegin\nSurface \"constant\"\nTranslate 0 0 5\nRotate 20 1 1 0\nSubdivisionMesh "
           "\"catmull-clark\" " + kCubeFaces + " " + tags + " " + nargs + " " + ints + "] " + floats + "]" + strings +
           " " + kCubeP + "\nWorldEnd\n";
  };
  Image none = Render(cube("")), normalName = Render(cube("\"normal\"")), normalNumber = Render(cube("0"));
  Image chaikinName = Render(cube("\"chaikin\"")), chaikinNumber = Render(cube("1"));
  EXPECT_EQ(normalName.depth, none.depth);
  EXPECT_EQ(normalNumber.depth, none.depth);
  EXPECT_EQ(chaikinName.depth, chaikinNumber.depth);
  EXPECT_NE(chaikinName.depth, none.depth);
  // An unknown method is an error at the request, and the mesh renders with the normal rule.
  pipelinetest::RenderOptions how;
  Image bad = pipelinetest::Render(cube("\"catmull\""), how);
  EXPECT_EQ(bad.Mentions("creasemethod"), 1);
  EXPECT_EQ(bad.depth, none.depth);
}

}  // namespace
