// Option defaults per RI 3.2 and the option requests' semantics.

#include "reyes/options.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/reyes/request_builder.h"

namespace reyes {
namespace {

using testing::F;
using testing::Harness;
using testing::I;
using testing::S;
using testing::StringParam;

TEST(Options, DefaultsFollowRiSpec) {
  Options o;
  EXPECT_EQ(o.xResolution, 640);
  EXPECT_EQ(o.yResolution, 480);
  EXPECT_EQ(o.pixelAspectRatio, 1.0f);
  EXPECT_EQ(o.projection, ProjectionKind::Orthographic);
  EXPECT_EQ(o.nearClip, 1e-10f);
  EXPECT_EQ(o.farClip, 1e38f);
  EXPECT_EQ(o.xSamples, 2.0f);
  EXPECT_EQ(o.ySamples, 2.0f);
  EXPECT_EQ(o.pixelFilter, "gaussian");
  EXPECT_EQ(o.filterXWidth, 2.0f);
  EXPECT_EQ(o.filterYWidth, 2.0f);
  EXPECT_EQ(o.gain, 1.0f);
  EXPECT_EQ(o.gamma, 1.0f);
  EXPECT_EQ(o.shutterOpen, 0.0f);
  EXPECT_EQ(o.shutterClose, 0.0f);
  EXPECT_TRUE(std::isinf(o.fStop));
  EXPECT_EQ(o.hider, "hidden");
  EXPECT_EQ(o.colorSamples, 3);
  EXPECT_EQ(o.relativeDetail, 1.0f);
  EXPECT_EQ(o.quantize.at("rgba").one, 255);
  EXPECT_EQ(o.quantize.at("rgba").min, 0);
  EXPECT_EQ(o.quantize.at("rgba").max, 255);
  EXPECT_EQ(o.quantize.at("rgba").ditherAmplitude, 0.5f);
  EXPECT_EQ(o.quantize.at("z").one, 0);
  EXPECT_EQ(o.cropWindow.xMin, 0.0f);
  EXPECT_EQ(o.cropWindow.xMax, 1.0f);
  EXPECT_EQ((o.BucketSize()), (std::array<int, 2>{32, 32}));  // 2 x 2 PixelSamples
  EXPECT_TRUE(o.displays.empty());
}

TEST(Options, DefaultBucketHoldsAbout16kSamples) {
  // Unset, a bucket is 32 x 32 pixels up to 16 samples a pixel and 16 x 16
  // above (the image does not depend on it); a bucketsize given is kept.
  Options o;
  for (float s : {1.0f, 2.0f, 3.0f, 4.0f}) {
    o.xSamples = o.ySamples = s;
    EXPECT_EQ((o.BucketSize()), (std::array<int, 2>{32, 32})) << s;
  }
  o.xSamples = 4.0f;
  o.ySamples = 5.0f;
  EXPECT_EQ((o.BucketSize()), (std::array<int, 2>{16, 16}));
  o.xSamples = o.ySamples = 8.0f;
  EXPECT_EQ((o.BucketSize()), (std::array<int, 2>{16, 16}));
  o.user.Set("limits", testing::FloatParam("bucketsize", {24.0f, 24.0f}));
  EXPECT_EQ((o.BucketSize()), (std::array<int, 2>{24, 24}));
}

TEST(Options, DefaultScreenWindowFollowsTheFrameAspect) {
  Options o;  // 640x480: aspect 4/3
  Window w = o.EffectiveScreenWindow();
  EXPECT_DOUBLE_EQ(w.xMin, -4.0 / 3.0);
  EXPECT_DOUBLE_EQ(w.xMax, 4.0 / 3.0);
  EXPECT_DOUBLE_EQ(w.yMin, -1.0f);
  EXPECT_DOUBLE_EQ(w.yMax, 1.0f);

  o.xResolution = 480;
  o.yResolution = 640;  // aspect 3/4 < 1: [-1 1 -4/3 4/3]
  w = o.EffectiveScreenWindow();
  EXPECT_DOUBLE_EQ(w.xMin, -1.0f);
  EXPECT_DOUBLE_EQ(w.xMax, 1.0f);
  EXPECT_DOUBLE_EQ(w.yMin, -4.0 / 3.0);
  EXPECT_DOUBLE_EQ(w.yMax, 4.0 / 3.0);

  o.xResolution = 640;
  o.yResolution = 480;
  o.pixelAspectRatio = 2.0f;  // 640 * 2 / 480 = 8/3
  EXPECT_DOUBLE_EQ(o.EffectiveScreenWindow().xMax, 8.0 / 3.0);

  o.frameAspectRatio = 2.0f;  // an explicit frame aspect wins
  EXPECT_DOUBLE_EQ(o.EffectiveScreenWindow().xMin, -2.0f);
  EXPECT_DOUBLE_EQ(o.EffectiveScreenWindow().yMax, 1.0f);

  o.screenWindow = Window{0, 1, 0, 1};  // an explicit window wins over everything
  EXPECT_DOUBLE_EQ(o.EffectiveScreenWindow().xMin, 0.0f);
}

TEST(Options, RequestsSetOptions) {
  Harness h;
  h.Do("Format", {I(320), I(200), F(1.5f)});
  h.Do("PixelSamples", {F(4), F(3)});
  h.Do("PixelFilter", {S("box"), F(1), F(1)});
  h.Do("Exposure", {F(2), F(2.2f)});
  h.Do("Quantize", {S("rgba"), I(65535), I(0), I(65535), F(0)});
  h.Do("Clipping", {F(0.1f), F(100)});
  h.Do("Shutter", {F(0), F(0.5f)});
  h.Do("DepthOfField", {F(2.8f), F(0.05f), F(3)});
  h.Do("Hider", {S("hidden")});
  h.Do("CropWindow", {F(0.25f), F(0.75f), F(-1), F(0.5f)});
  const Options& o = h.context.CurrentOptions();
  EXPECT_EQ(o.xResolution, 320);
  EXPECT_EQ(o.pixelAspectRatio, 1.5f);
  EXPECT_EQ(o.xSamples, 4.0f);
  EXPECT_EQ(o.pixelFilter, "box");
  EXPECT_EQ(o.gamma, 2.2f);
  EXPECT_EQ(o.quantize.at("rgba").one, 65535);
  EXPECT_EQ(o.nearClip, 0.1f);
  EXPECT_EQ(o.shutterClose, 0.5f);
  EXPECT_EQ(o.fStop, 2.8f);
  EXPECT_EQ(o.hider, "hidden");
  EXPECT_EQ(o.cropWindow.yMin, 0.0f);  // clamped to [0, 1]
  EXPECT_TRUE(h.sink.lines.empty());
}

TEST(Options, DisplayPlusAddsAndPlainNameReplaces) {
  Harness h;
  h.Do("Display", {S("a.exr"), S("openexr"), S("rgba")});
  h.Do("Display", {S("+z.exr"), S("openexr"), S("z")});
  ASSERT_EQ(h.context.CurrentOptions().displays.size(), 2u);
  EXPECT_EQ(h.context.CurrentOptions().displays[1].name, "z.exr");
  EXPECT_EQ(h.context.CurrentOptions().displays[1].mode, "z");
  h.Do("Display", {S("b.tif"), S("file"), S("rgb")});
  ASSERT_EQ(h.context.CurrentOptions().displays.size(), 1u);
  EXPECT_EQ(h.context.CurrentOptions().displays[0].name, "b.tif");
}

TEST(Options, SearchPathExpandsAmpersandAndAt) {
  ContextOptions co;
  co.defaultSearchPaths["shader"] = "/usr/share/shaders";
  Harness h(co);
  EXPECT_EQ(h.context.CurrentOptions().SearchPath("shader"), "/usr/share/shaders");
  h.Do("Option", {S("searchpath")}, {StringParam("shader", "/first")});
  h.Do("Option", {S("searchpath")}, {StringParam("shader", "/second:&:@")});
  EXPECT_EQ(h.context.CurrentOptions().SearchPath("shader"),
            "/second:/first:/usr/share/shaders");
  h.Do("Option", {S("searchpath")}, {StringParam("texture", "&:/tex")});
  EXPECT_EQ(h.context.CurrentOptions().SearchPath("texture"), "/tex");
  h.Do("Option", {S("limits")}, {testing::FloatParam("bucketsize", {32, 8})});
  EXPECT_EQ((h.context.CurrentOptions().BucketSize()), (std::array<int, 2>{32, 8}));
}

TEST(Options, FrameBlockRestoresOptions) {
  Harness h;
  h.Do("FrameBegin", {I(7)});
  EXPECT_EQ(h.context.CurrentOptions().frameNumber, 7);
  h.Do("Format", {I(100), I(100), F(1)});
  h.Do("FrameEnd");
  EXPECT_EQ(h.context.CurrentOptions().xResolution, 640);
  EXPECT_EQ(h.context.CurrentOptions().frameNumber, 0);
}

TEST(Options, OptionInsideWorldIsAnError) {
  Harness h;
  h.Do("WorldBegin", {}, {}, 3);
  h.Do("Format", {I(100), I(100), F(1)}, {}, 4);
  EXPECT_EQ(h.context.CurrentOptions().xResolution, 640);
  ASSERT_EQ(h.sink.ErrorCount(), 1);
  EXPECT_EQ(h.LastLine().rfind("test.rib:4: error:", 0), 0u) << h.LastLine();
}

TEST(Options, BadValuesAreReportedNotStored) {
  Harness h;
  h.Do("Format", {I(0), I(480), F(1)}, {}, 2);
  h.Do("PixelSamples", {F(0), F(1)}, {}, 3);
  h.Do("Projection", {S("fisheye")}, {}, 4);
  h.Do("Clipping", {F(5), F(1)}, {}, 5);
  EXPECT_EQ(h.sink.ErrorCount(), 4);
  EXPECT_EQ(h.context.CurrentOptions().xResolution, 640);
  EXPECT_EQ(h.context.CurrentOptions().xSamples, 2.0f);
  EXPECT_EQ(h.context.CurrentOptions().projection, ProjectionKind::Orthographic);
  EXPECT_EQ(h.sink.lines[2].rfind("test.rib:4:", 0), 0u);
}

}  // namespace
}  // namespace reyes
