// Occlusion culling (pipeline.h, "Scheduling"): a piece whose widened bound
// lies behind the opaque depth a bucket already holds is not diced or shaded
// there. These tests check that it changes nothing visible (the same render
// with RenderSettings::occlusionCulling off is the reference), that it does
// cull what is hidden, and that the image stays independent of the thread
// count.
//
// Images are compared exactly. Culling drops only pieces that could not have
// left a visible point (every sample they reach already holds a nearer
// opaque point), and a piece deferred to a later bucket is diced there from
// the same rates, so its vertices are bit-identical; what can change is the
// order in which grids reach a bucket, which decides only exact depth ties
// between different grids on one sample. None of these scenes has
// coplanar overlapping surfaces, so no such tie occurs.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "tests/pipeline/render_rib.h"

namespace {

using Image = pipelinetest::RenderedImage;

Image Render(const std::string& rib, bool culling, int threads = 2, const std::string& shaderPath = "",
             int shadeBatch = 2) {
  pipelinetest::RenderOptions how;
  how.threads = threads;
  how.occlusionCulling = culling;
  how.shaderPath = shaderPath;
  how.shadeBatch = shadeBatch;
  Image image = pipelinetest::Render(rib, how);
  EXPECT_EQ(image.errors, 0) << image.FirstLine();
  EXPECT_EQ(image.renders, 1);
  return image;
}

bool SamePixels(const Image& a, const Image& b) {
  return a.rgba.size() == b.rgba.size() && a.depth.size() == b.depth.size() &&
         std::memcmp(a.rgba.data(), b.rgba.data(), a.rgba.size() * sizeof(float)) == 0 &&
         std::memcmp(a.depth.data(), b.depth.data(), a.depth.size() * sizeof(float)) == 0;
}

// A perspective camera at the origin looking down +z, 8x8 buckets.
std::string Perspective(int size) {
  return "Format " + std::to_string(size) + " " + std::to_string(size) +
         " 1\nPixelSamples 2 2\nPixelFilter \"gaussian\" 2 2\nProjection \"perspective\" \"fov\" [40]\n"
         "Option \"limits\" \"bucketsize\" [8 8] \"gridsize\" [64]\n";
}

// A wall at z = 6 filling the view (fov 40: half-width 2.2 at z = 6).
const char* kWall = "AttributeBegin Color [0.2 0.4 0.9] Patch \"bilinear\" \"P\" [-4 -4 6  4 -4 6  -4 4 6  4 4 6] AttributeEnd\n";

/// Renders with and without culling; expects the same pixels and returns the culled render.
Image SameWithAndWithoutCulling(const std::string& rib, const char* what, Image* unculled = nullptr,
                                const std::string& shaderPath = "") {
  Image on = Render(rib, true, 2, shaderPath), off = Render(rib, false, 2, shaderPath);
  EXPECT_TRUE(SamePixels(on, off)) << what;
  EXPECT_EQ(off.stats.occluded, 0u) << what;
  EXPECT_LE(on.stats.shadedPoints, off.stats.shadedPoints) << what;
  EXPECT_GT(on.AlphaSum(), 0.0) << what;
  if (unculled) *unculled = off;
  return on;
}

TEST(Occlusion, ClosedOpaqueSphereShadesLittleMoreThanItsFrontHalf) {
  const std::string rib = Perspective(96) + "WorldBegin\nTranslate 0 0 5\nSphere 1.5 -1.5 1.5 360\nWorldEnd\n";
  Image off;
  Image on = SameWithAndWithoutCulling(rib, "sphere", &off);
  EXPECT_GT(on.stats.occluded, 0u);
  // The pieces of the back half lie behind the front half's depth, except
  // near the silhouette, where the front surface is as far as the centre:
  // the back pieces there reach nearer than the front's depth and are shaded.
  // So a little over half of the unculled points remain, far under 0.65x.
  EXPECT_LT(double(on.stats.shadedPoints), 0.65 * double(off.stats.shadedPoints));
  EXPECT_GT(double(on.stats.shadedPoints), 0.45 * double(off.stats.shadedPoints));
}

TEST(Occlusion, WallInFrontOfSpheresShadesTheWallOnly) {
  // Orthographic, screen window [-1,1]^2 over 64 x 64 pixels, the wall is the
  // square [-1,1]^2 at z = 2: 64 pixels a side, so at shading rate 1 its dice
  // rate is 64 x 64 (a flat patch has no turning), split by gridsize 256 into
  // 4 x 4 grids of 16 x 16 micropolygons, 17 x 17 vertices each.
  std::string rib =
      "Format 64 64 1\nPixelSamples 2 2\nPixelFilter \"box\" 1 1\nProjection \"orthographic\"\nShadingRate 1\n"
      "Option \"limits\" \"bucketsize\" [16 16] \"gridsize\" [256]\nWorldBegin\n"
      "Patch \"bilinear\" \"P\" [-1 -1 2  1 -1 2  -1 1 2  1 1 2]\n";
  const int spheres = 9;
  for (int i = 0; i < spheres; ++i)
    rib += "AttributeBegin Translate " + std::to_string(-0.6 + 0.6 * (i % 3)) + " " +
           std::to_string(-0.6 + 0.6 * (i / 3)) + " 4 Sphere 0.25 -0.25 0.25 360 AttributeEnd\n";
  rib += "WorldEnd\n";
  Image off;
  Image on = SameWithAndWithoutCulling(rib, "wall and spheres", &off);
  const uint64_t wallPoints = 16u * 17u * 17u;
  EXPECT_EQ(on.stats.grids, 16u);
  EXPECT_EQ(on.stats.shadedPoints, wallPoints);
  EXPECT_GE(on.stats.occluded, uint64_t(spheres));  // every sphere, in one piece or more
  EXPECT_GT(off.stats.shadedPoints, wallPoints);    // the spheres are shaded without culling
  EXPECT_EQ(on.AlphaSum(), 64.0 * 64.0);
}

TEST(Occlusion, SphereBehindAWallIsCulledAndNothingChanges) {
  Image on = SameWithAndWithoutCulling(
      Perspective(64) + "WorldBegin\n" + kWall + "Translate 0 0 9\nSphere 1 -1 1 360\nWorldEnd\n", "sphere behind wall");
  EXPECT_GT(on.stats.occluded, 0u);
}

TEST(Occlusion, TransparentLayersInFrontAndBehindAnOpaqueWall) {
  // In front of the wall: a half-transparent sphere and an opaque sphere
  // seen through a half-transparent disk. Behind it: a half-transparent
  // sphere (hidden). A transparent surface does not occlude: the opaque
  // sphere behind the disk is shaded and shows.
  const std::string rib = Perspective(64) + "WorldBegin\n" + kWall +
                          "AttributeBegin Opacity [0.5 0.5 0.5] Color [1 0 0] Translate -0.8 0 4 Sphere 0.6 -0.6 0.6 360 AttributeEnd\n"
                          "AttributeBegin Opacity [0.4 0.4 0.4] Color [0 1 0] Translate 0.6 0 3 Disk 0 0.9 360 AttributeEnd\n"
                          "AttributeBegin Color [1 1 0] Translate 0.6 0 4.5 Sphere 0.5 -0.5 0.5 360 AttributeEnd\n"
                          "AttributeBegin Opacity [0.5 0.5 0.5] Translate 0 0 8 Sphere 1.5 -1.5 1.5 360 AttributeEnd\n"
                          "WorldEnd\n";
  Image on = SameWithAndWithoutCulling(rib, "transparent layers");
  EXPECT_GT(on.stats.occluded, 0u);
}

TEST(Occlusion, TransparentWallHidesNothing) {
  const std::string rib = Perspective(64) + "WorldBegin\nOpacity [0.5 0.5 0.5]\n" + kWall +
                          "Opacity [1 1 1]\nTranslate 0 0 9\nSphere 1 -1 1 360\nWorldEnd\n";
  Image on = SameWithAndWithoutCulling(rib, "transparent wall");
  // Only the sphere's back half hides behind its own front half.
  Image sphereAlone = Render(Perspective(64) + "WorldBegin\nTranslate 0 0 9\nSphere 1 -1 1 360\nWorldEnd\n", true);
  Image wallAlone = Render(Perspective(64) + "WorldBegin\nOpacity [0.5 0.5 0.5]\n" + kWall + "WorldEnd\n", true);
  EXPECT_EQ(on.stats.shadedPoints, sphereAlone.stats.shadedPoints + wallAlone.stats.shadedPoints);
}

TEST(Occlusion, MatteWallOccludes) {
  const std::string rib = Perspective(64) + "WorldBegin\nAttributeBegin Matte 1\n" + kWall +
                          "AttributeEnd\nAttributeBegin Translate 0.5 0 3 Sphere 0.5 -0.5 0.5 360 AttributeEnd\n"
                          "Translate 0 0 9\nSphere 1 -1 1 360\nWorldEnd\n";
  Image on = SameWithAndWithoutCulling(rib, "matte wall");
  EXPECT_GT(on.stats.occluded, 0u);
}

TEST(Occlusion, DisplacementBoundKeepsASurfacePokingThroughAWall) {
  // A plane at z = 7 behind the wall at z = 6, displaced towards the camera
  // by 2 s: its right half comes through the wall. Its displacement bound
  // (2) widens its bound to z = 5, in front of the wall, so none of it is
  // culled, and the part in front of the wall shows.
  const std::string dir = pipelinetest::ShaderDir(
      "poke", {{"poke.sl", "displacement poke(float amount = 2;) { P -= vector(0, 0, amount * s); N = calculatenormal(P); }\n"}});
  const std::string rib = Perspective(64) + "WorldBegin\n" + kWall +
                          "AttributeBegin Color [1 0 0] Attribute \"displacementbound\" \"float sphere\" [2] "
                          "\"string coordinatesystem\" \"camera\"\nDisplacement \"poke\"\n"
                          "Patch \"bilinear\" \"P\" [-4 -4 7  4 -4 7  -4 4 7  4 4 7]\nAttributeEnd\nWorldEnd\n";
  Image on = SameWithAndWithoutCulling(rib, "displaced poke", nullptr, dir);
  EXPECT_EQ(on.stats.displacementViolations, 0u);
  // At the right edge of the image (x = z tan 20 deg) the displaced plane
  // z = 7 - 2 (x + 4) / 8 lies at z = 6 / (1 + tan(20 deg) / 4), in front of
  // the wall: its colour (red) and its depth show there.
  EXPECT_GT(on.Red(62, 32), 0.5f * on.At(62, 32, 2) + 0.01f);
  EXPECT_NEAR(on.depth[32 * 64 + 63], 6.0 / (1.0 + std::tan(20.0 * 3.14159265358979 / 180.0) / 4.0), 0.01);
}

// A wall behind twelve overlapping spheres, a third of them transparent.
std::string OcclusionHeavyScene(const std::string& attributes = "") {
  std::string rib = Perspective(96) + "WorldBegin\n" + attributes + kWall;
  for (int i = 0; i < 12; ++i)
    rib += "AttributeBegin Opacity [" + std::string(i % 3 == 0 ? "0.5 0.5 0.5" : "1 1 1") + "] Translate " +
           std::to_string(-1.5 + 0.3 * i) + " " + std::to_string(0.2 * (i % 5) - 0.4) + " " +
           std::to_string(3.0 + 0.5 * (i % 7)) + " Sphere 0.7 -0.7 0.7 360 AttributeEnd\n";
  rib += "WorldEnd\n";
  return rib;
}

TEST(Occlusion, ShadingInBatchesCullsWhatOneAtATimeCulls) {
  // Undisplaced pieces join a batch only when the pieces before them in it
  // cannot change their occlusion test: exactly the pieces one at a time
  // culls are culled, and the rest shaded, in batches of two or four.
  const std::string rib = OcclusionHeavyScene();
  Image single = Render(rib, true, 2, "", 1);
  EXPECT_GT(single.stats.occluded, 0u);
  for (int batch : {2, 4}) {
    Image batched = Render(rib, true, 2, "", batch);
    EXPECT_TRUE(SamePixels(single, batched)) << batch;
    EXPECT_EQ(single.stats.occluded, batched.stats.occluded) << batch;
    EXPECT_EQ(single.stats.shadedPoints, batched.stats.shadedPoints) << batch;
    EXPECT_EQ(single.stats.grids, batched.stats.grids) << batch;
  }
}

TEST(Occlusion, DisplacedPiecesShadedInBatchesGiveTheSameImage) {
  // Displaced pieces join a batch whatever they overlap, so a batch may
  // shade one that one at a time would have culled (here 1006 culled
  // against 1013); it lies behind what the bucket holds, and the image is
  // the same. One and two threads agree.
  const std::string dir = pipelinetest::ShaderDir(
      "ripple", {{"ripple.sl", "displacement ripple() { P += 0.05 * sin(20 * s) * normalize(N); N = calculatenormal(P); }\n"}});
  const std::string rib =
      OcclusionHeavyScene("Attribute \"displacementbound\" \"float sphere\" [0.05]\nDisplacement \"ripple\"\n");
  Image single = Render(rib, true, 2, dir, 1);
  Image one = Render(rib, true, 1, dir, 2), two = Render(rib, true, 2, dir, 2);
  EXPECT_GT(single.stats.occluded, 0u);
  EXPECT_EQ(two.stats.displacementViolations, 0u);
  EXPECT_TRUE(SamePixels(single, two));
  EXPECT_TRUE(SamePixels(one, two));
  EXPECT_EQ(one.stats.occluded, two.stats.occluded);
  EXPECT_EQ(one.stats.shadedPoints, two.stats.shadedPoints);
}

TEST(Occlusion, OcclusionHeavySceneIsIdenticalForOneTwoAndEightThreads) {
  const std::string rib = OcclusionHeavyScene();
  Image one = Render(rib, true, 1), two = Render(rib, true, 2), eight = Render(rib, true, 8);
  EXPECT_GT(one.stats.occluded, 0u);
  EXPECT_TRUE(SamePixels(one, two));
  EXPECT_TRUE(SamePixels(one, eight));
  EXPECT_EQ(one.stats.shadedPoints, two.stats.shadedPoints);
  EXPECT_EQ(one.stats.shadedPoints, eight.stats.shadedPoints);
  EXPECT_EQ(one.stats.occluded, eight.stats.occluded);
  EXPECT_TRUE(SamePixels(one, Render(rib, false, 2)));
}

}  // namespace
