// Visibility: front-to-back compositing of transparent points, the opaque
// fast path, othreshold, matte holes and the clipping range.

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include "tests/hider/test_scenes.h"

namespace {

hider::FrameOptions Options() {
  hider::FrameOptions o;
  o.xResolution = 16;
  o.yResolution = 16;
  o.xSamples = 2;
  o.ySamples = 2;
  o.filter = {"box", 1.0f, 1.0f};
  o.bucketSize = 8;
  return o;
}

// A constant square of colour c (not premultiplied) and opacity o at depth z.
hider::ShadedGridStorage Square(float x0, float y0, float x1, float y1, float z, const float c[3],
                                const float o[3]) {
  const float premult[3] = {c[0] * o[0], c[1] * o[1], c[2] * o[2]};
  return hidertest::Rectangle(x0, y0, x1, y1, z, 4, 4, premult, o);
}

TEST(Composite, TwoTransparentSquaresInEitherOrder) {
  const hider::Frame frame(Options());
  const float cA[3] = {1.0f, 0.5f, 0.25f}, oA[3] = {0.5f, 0.25f, 0.75f};
  const float cB[3] = {0.0f, 1.0f, 0.5f}, oB[3] = {0.25f, 0.5f, 0.5f};
  auto a = Square(1, 1, 10, 10, 1.0f, cA, oA);  // in front
  auto b = Square(6, 6, 15, 15, 2.0f, cB, oB);
  const auto ab = hidertest::RenderImage(frame, {a.View(), b.View()});
  const auto ba = hidertest::RenderImage(frame, {b.View(), a.View()});
  EXPECT_EQ(ab, ba);
  // Pixel (8, 8) is inside both: A over B.
  float alphaSum = 0;
  for (int c = 0; c < 3; ++c) {
    const float expected = cA[c] * oA[c] + (1 - oA[c]) * cB[c] * oB[c];
    EXPECT_NEAR(hidertest::PixelOf(frame, ab, 8, 8, c), expected, 1e-6f);
    alphaSum += oA[c] + (1 - oA[c]) * oB[c];
  }
  EXPECT_NEAR(hidertest::PixelOf(frame, ab, 8, 8, hider::kChanA), alphaSum / 3, 1e-6f);
  // Pixel (3, 3) only A, pixel (13, 13) only B, pixel (0, 15) nothing.
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(hidertest::PixelOf(frame, ab, 3, 3, c), cA[c] * oA[c], 1e-6f);
    EXPECT_NEAR(hidertest::PixelOf(frame, ab, 13, 13, c), cB[c] * oB[c], 1e-6f);
    EXPECT_EQ(hidertest::PixelOf(frame, ab, 0, 15, c), 0.0f);
  }
  EXPECT_NEAR(hidertest::PixelOf(frame, ab, 3, 3, hider::kChanZ), 1.0f, 1e-6f);
  EXPECT_NEAR(hidertest::PixelOf(frame, ab, 13, 13, hider::kChanZ), 2.0f, 1e-6f);
  EXPECT_EQ(hidertest::PixelOf(frame, ab, 0, 15, hider::kChanZ), std::numeric_limits<float>::infinity());
}

TEST(Composite, TransparentOverOpaqueAndOpaqueOccludesWhatIsBehind) {
  const hider::Frame frame(Options());
  const float white[3] = {1, 1, 1}, red[3] = {1, 0, 0}, blue[3] = {0, 0, 1};
  const float one[3] = {1, 1, 1}, glass[3] = {0.3f, 0.3f, 0.3f};
  auto back = Square(0, 0, 16, 16, 5.0f, blue, glass);  // behind the wall: hidden
  auto wall = Square(0, 0, 16, 16, 4.0f, white, one);
  auto front = Square(4, 4, 12, 12, 1.0f, red, glass);
  for (int order = 0; order < 3; ++order) {
    std::vector<hider::ShadedGrid> grids = {back.View(), wall.View(), front.View()};
    std::rotate(grids.begin(), grids.begin() + order, grids.end());
    const auto img = hidertest::RenderImage(frame, grids);
    // Inside the red glass: 0.3 red + 0.7 white.
    EXPECT_NEAR(hidertest::PixelOf(frame, img, 8, 8, 0), 0.3f + 0.7f, 1e-6f);
    EXPECT_NEAR(hidertest::PixelOf(frame, img, 8, 8, 1), 0.7f, 1e-6f);
    EXPECT_NEAR(hidertest::PixelOf(frame, img, 8, 8, 2), 0.7f, 1e-6f);
    EXPECT_NEAR(hidertest::PixelOf(frame, img, 8, 8, hider::kChanA), 1.0f, 1e-6f);
    // Outside: the white wall, nothing of the blue glass behind it.
    EXPECT_EQ(hidertest::PixelOf(frame, img, 1, 1, 2), 1.0f);
    EXPECT_EQ(hidertest::PixelOf(frame, img, 1, 1, 0), 1.0f);
  }
}

TEST(Composite, StopsAtOpacityThreshold) {
  hider::FrameOptions opt = Options();
  for (float& t : opt.opacityThreshold) t = 0.98f;
  const hider::Frame frame(opt);
  const float o[3] = {0.9f, 0.9f, 0.9f};
  const float c1[3] = {1, 0, 0}, c2[3] = {0, 1, 0}, c3[3] = {0, 0, 1};
  auto l1 = Square(0, 0, 16, 16, 1, c1, o), l2 = Square(0, 0, 16, 16, 2, c2, o);
  auto l3 = Square(0, 0, 16, 16, 3, c3, o);
  const auto img = hidertest::RenderImage(frame, {l3.View(), l1.View(), l2.View()});
  // After two layers the opacity is 0.99 >= 0.98: the third is not added.
  EXPECT_NEAR(hidertest::PixelOf(frame, img, 5, 5, 0), 0.9f, 1e-6f);
  EXPECT_NEAR(hidertest::PixelOf(frame, img, 5, 5, 1), 0.1f * 0.9f, 1e-6f);
  EXPECT_EQ(hidertest::PixelOf(frame, img, 5, 5, 2), 0.0f);
  EXPECT_NEAR(hidertest::PixelOf(frame, img, 5, 5, hider::kChanA), 0.99f, 1e-6f);
  // With the default threshold (0.996) the third layer shows.
  const hider::Frame deflt(Options());
  const auto all = hidertest::RenderImage(deflt, {l3.View(), l1.View(), l2.View()});
  EXPECT_NEAR(hidertest::PixelOf(deflt, all, 5, 5, 2), 0.01f * 0.9f, 1e-6f);
  EXPECT_NEAR(hidertest::PixelOf(deflt, all, 5, 5, hider::kChanA), 0.999f, 1e-6f);
}

TEST(Composite, MatteCutsAHole) {
  const hider::Frame frame(Options());
  const float white[3] = {1, 1, 1}, one[3] = {1, 1, 1}, half[3] = {0.5f, 0.5f, 0.5f};
  const float red[3] = {1, 0, 0};
  auto wall = Square(0, 0, 16, 16, 4.0f, white, one);
  auto matte = Square(4, 4, 12, 12, 2.0f, white, one);
  matte.matte = true;
  auto behind = Square(0, 0, 8, 16, 6.0f, white, one);  // behind the wall
  behind.matte = true;
  auto glass = Square(6, 6, 10, 10, 1.0f, red, half);  // in front of the matte
  for (bool reversed : {false, true}) {
    std::vector<hider::ShadedGrid> grids = {wall.View(), matte.View(), behind.View(), glass.View()};
    if (reversed) std::reverse(grids.begin(), grids.end());
    const auto img = hidertest::RenderImage(frame, grids);
    // In the hole: zero colour, zero alpha.
    EXPECT_EQ(hidertest::PixelOf(frame, img, 5, 5, 0), 0.0f);
    EXPECT_EQ(hidertest::PixelOf(frame, img, 5, 5, hider::kChanA), 0.0f);
    // Outside it: the wall, the matte behind it changes nothing.
    EXPECT_EQ(hidertest::PixelOf(frame, img, 1, 1, 0), 1.0f);
    EXPECT_EQ(hidertest::PixelOf(frame, img, 1, 1, hider::kChanA), 1.0f);
    // Glass over the hole: only the glass's own contribution.
    EXPECT_NEAR(hidertest::PixelOf(frame, img, 8, 8, 0), 0.5f, 1e-6f);
    EXPECT_EQ(hidertest::PixelOf(frame, img, 8, 8, 1), 0.0f);
    EXPECT_NEAR(hidertest::PixelOf(frame, img, 8, 8, hider::kChanA), 0.5f, 1e-6f);
  }
}

TEST(Composite, ClippingRangeIgnoresSamplesOutside) {
  hider::FrameOptions opt = Options();
  opt.nearClip = 1.0f;
  opt.farClip = 10.0f;
  const hider::Frame frame(opt);
  const float white[3] = {1, 1, 1}, one[3] = {1, 1, 1};
  auto tooNear = Square(0, 0, 8, 16, 0.5f, white, one);
  auto tooFar = Square(8, 0, 16, 16, 11.0f, white, one);
  auto inside = Square(0, 0, 16, 4, 5.0f, white, one);
  const auto img = hidertest::RenderImage(frame, {tooNear.View(), tooFar.View(), inside.View()});
  EXPECT_EQ(hidertest::PixelOf(frame, img, 2, 8, hider::kChanA), 0.0f);
  EXPECT_EQ(hidertest::PixelOf(frame, img, 12, 8, hider::kChanA), 0.0f);
  EXPECT_EQ(hidertest::PixelOf(frame, img, 12, 1, hider::kChanA), 1.0f);
  EXPECT_EQ(hidertest::PixelOf(frame, img, 12, 1, hider::kChanZ), 5.0f);
}

TEST(Composite, SmoothInterpolatesAndConstantTakesTheCentre) {
  hider::FrameOptions opt = Options();
  opt.xSamples = opt.ySamples = 1;
  const hider::Frame frame(opt);
  // One micropolygon over the whole image, colour r = x / 16 at the vertices.
  hider::ShadedGridStorage g;
  g.Resize(1, 1);
  g.x = {0, 16, 0, 16};
  g.y = {0, 0, 16, 16};
  g.z = {1, 3, 1, 3};
  for (std::size_t k = 0; k < 4; ++k) g.SetColor(k, g.x[k] / 16.0f, 0.25f, 0);
  float* aov = g.AddAov("u", 1);
  for (std::size_t k = 0; k < 4; ++k) aov[k] = g.x[k];
  hider::FrameOptions withAov = opt;
  withAov.aovs = {{"u", "float"}};
  const hider::Frame aovFrame(withAov);
  g.interpolation = hider::ShadingInterpolation::Smooth;
  const auto smooth = hidertest::RenderImage(aovFrame, {g.View()});
  g.interpolation = hider::ShadingInterpolation::Constant;
  const auto constant = hidertest::RenderImage(aovFrame, {g.View()});
  for (int y = 0; y < 16; y += 5) {
    for (int x = 0; x < 16; x += 3) {
      // The single sample of the pixel: its position gives the expected value.
      std::vector<hider::PixelSample> s(1);
      aovFrame.Sampler().Generate(x, y, s.data());
      EXPECT_NEAR(hidertest::PixelOf(aovFrame, smooth, x, y, 0), s[0].x / 16.0f, 1e-5f);
      EXPECT_NEAR(hidertest::PixelOf(aovFrame, smooth, x, y, hider::kChanZ), 1.0f + 2.0f * s[0].x / 16.0f, 1e-5f);
      EXPECT_NEAR(hidertest::PixelOf(aovFrame, smooth, x, y, aovFrame.AovOffset(0)), s[0].x, 1e-4f);
      // Constant: the value at the micropolygon's centre (x = 8) wherever the sample lies.
      EXPECT_EQ(hidertest::PixelOf(aovFrame, constant, x, y, 0), 0.5f);
      EXPECT_EQ(hidertest::PixelOf(aovFrame, constant, x, y, 1), 0.25f);
      EXPECT_EQ(hidertest::PixelOf(aovFrame, constant, x, y, aovFrame.AovOffset(0)), 8.0f);
      EXPECT_NEAR(hidertest::PixelOf(aovFrame, constant, x, y, hider::kChanZ), 1.0f + 2.0f * s[0].x / 16.0f, 1e-5f);
    }
  }
}

// Two grids meeting at exactly the same depth (a seam between patches):
// which one a sample keeps depends on their values, never on the order
// they arrive in, so a render does not depend on its bucket size or crop.
// The rule (hider/bucket.h): matte first, then the stored values' bit
// patterns, lowest first; B's red 0.0 comes before A's red 1.0.
TEST(Composite, ExactDepthTiesDoNotDependOnOrder) {
  const float cA[3] = {1.0f, 0.5f, 0.25f}, cB[3] = {0.0f, 1.0f, 0.5f};
  const float one[3] = {1, 1, 1}, oA[3] = {0.5f, 0.5f, 0.5f}, oB[3] = {0.25f, 0.25f, 0.25f};
  hider::FrameOptions lens = Options();
  lens.lensX = lens.lensY = 3.0f;
  lens.invFocalDistance = 1.0f;  // in focus at the squares' depth: sharp, but the per-sample path
  for (const hider::FrameOptions& options : {Options(), lens}) {
    const hider::Frame frame(options);
    // Opaque: B's values everywhere the two overlap.
    auto a = Square(1, 1, 12, 12, 1.0f, cA, one);
    auto b = Square(4, 4, 15, 15, 1.0f, cB, one);
    const auto ab = hidertest::RenderImage(frame, {a.View(), b.View()});
    const auto ba = hidertest::RenderImage(frame, {b.View(), a.View()});
    EXPECT_EQ(ab, ba);
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(hidertest::PixelOf(frame, ab, 8, 8, c), cB[c]);
      EXPECT_EQ(hidertest::PixelOf(frame, ab, 2, 2, c), cA[c]);
    }
    // Transparent: composited in the same order, B over A, either way.
    auto ta = Square(1, 1, 12, 12, 1.0f, cA, oA);
    auto tb = Square(4, 4, 15, 15, 1.0f, cB, oB);
    const auto tab = hidertest::RenderImage(frame, {ta.View(), tb.View()});
    const auto tba = hidertest::RenderImage(frame, {tb.View(), ta.View()});
    EXPECT_EQ(tab, tba);
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(hidertest::PixelOf(frame, tab, 8, 8, c), cB[c] * oB[c] + (1 - oB[c]) * cA[c] * oA[c], 1e-6f);
    // Matte against a coloured square: the matte wins, a hole either way.
    auto m = Square(4, 4, 15, 15, 1.0f, cB, one);
    m.matte = true;
    const auto am = hidertest::RenderImage(frame, {a.View(), m.View()});
    const auto ma = hidertest::RenderImage(frame, {m.View(), a.View()});
    EXPECT_EQ(am, ma);
    EXPECT_EQ(hidertest::PixelOf(frame, am, 8, 8, 0), 0.0f);
    EXPECT_EQ(hidertest::PixelOf(frame, am, 8, 8, hider::kChanA), 0.0f);
  }
}

}  // namespace
