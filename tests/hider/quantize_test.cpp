// Exposure and Quantize against their closed forms.

#include "hider/quantize.h"

#include <gtest/gtest.h>

#include <cstring>

#include <cmath>

#include "hider/frame.h"

namespace {

TEST(Quantize, RoundClampAndScale) {
  const hider::QuantizeSpec q8{255, 0, 255, 0.0f};
  EXPECT_EQ(hider::QuantizeValue(0.0f, q8, 0), 0);
  EXPECT_EQ(hider::QuantizeValue(1.0f, q8, 0), 255);
  EXPECT_EQ(hider::QuantizeValue(0.5f, q8, 0), 128);  // 127.5 rounds up
  EXPECT_EQ(hider::QuantizeValue(100.4f / 255.0f, q8, 0), 100);
  EXPECT_EQ(hider::QuantizeValue(1.7f, q8, 0), 255);
  EXPECT_EQ(hider::QuantizeValue(-0.2f, q8, 0), 0);
  EXPECT_EQ(hider::QuantizeValue(NAN, q8, 0), 0);
  const hider::QuantizeSpec q16{65535, 0, 65535, 0.0f};
  EXPECT_EQ(hider::QuantizeValue(0.25f, q16, 0), 16384);  // 16383.75
  const hider::QuantizeSpec window{200, 10, 180, 0.0f};
  EXPECT_EQ(hider::QuantizeValue(0.01f, window, 0), 10);
  EXPECT_EQ(hider::QuantizeValue(0.5f, window, 0), 100);
  EXPECT_EQ(hider::QuantizeValue(0.95f, window, 0), 180);
  EXPECT_EQ(q8.IntegerBytes(), 1);
  EXPECT_EQ(q16.IntegerBytes(), 2);
  EXPECT_TRUE((hider::QuantizeSpec{0, 0, 0, 0}).IsFloat());
}

TEST(Quantize, DitherIsBoundedAndUnbiased) {
  const hider::QuantizeSpec q{255, 0, 255, 0.5f};
  const float v = 100.3f / 255.0f;
  double sum = 0;
  int n = 0;
  for (int y = 0; y < 200; ++y) {
    for (int x = 0; x < 200; ++x) {
      const float d = hider::DitherOffset(x, y, 0, q.ditherAmplitude);
      ASSERT_GE(d, -0.5f);
      ASSERT_LT(d, 0.5f);
      const int code = hider::QuantizeValue(v, q, d);
      ASSERT_TRUE(code == 100 || code == 101) << code;
      sum += code;
      ++n;
    }
  }
  // round(x + U), U uniform on [-1/2, 1/2), has mean x.
  EXPECT_NEAR(sum / n, 100.3, 0.02);
  EXPECT_EQ(hider::DitherOffset(3, 4, 1, 0.5f), hider::DitherOffset(3, 4, 1, 0.5f));
  EXPECT_EQ(hider::DitherOffset(3, 4, 1, 0.0f), 0.0f);
}

TEST(Exposure, GainAndGammaOnColourOnly) {
  hider::FrameOptions opt;
  opt.xResolution = opt.yResolution = 4;
  opt.gain = 2.0f;
  opt.gamma = 2.2f;
  const hider::Frame frame(opt);
  hider::PixelBlock block;
  block.rect = {0, 0, 1, 1};
  block.channels = frame.ChannelCount();
  block.data = {0.1f, 0.3f, -0.2f, 0.7f, 5.0f};
  frame.Expose(block);
  EXPECT_NEAR(block.data[0], std::pow(0.2f, 1.0f / 2.2f), 1e-6f);
  EXPECT_NEAR(block.data[1], std::pow(0.6f, 1.0f / 2.2f), 1e-6f);
  EXPECT_NEAR(block.data[2], -0.4f, 1e-6f);  // negative lobes keep the gain only
  EXPECT_EQ(block.data[3], 0.7f);            // alpha untouched
  EXPECT_EQ(block.data[4], 5.0f);            // depth untouched
}

TEST(CropWindow, PixelCentresInsideTheWindow) {
  const hider::PixelRect r = hider::CropWindowPixels(100, 50, 0.25f, 0.757f, 0.1f, 0.5f);
  // x: centres (i + 0.5) / 100 in [0.25, 0.757) -> i = 25 .. 75; y: (j + .5)/50 in [0.1, 0.5) -> 5 .. 24.
  EXPECT_EQ(r.x0, 25);
  EXPECT_EQ(r.x1, 76);
  EXPECT_EQ(r.y0, 5);
  EXPECT_EQ(r.y1, 25);
  const hider::PixelRect full = hider::CropWindowPixels(64, 48, 0, 1, 0, 1);
  EXPECT_EQ(full.x0, 0);
  EXPECT_EQ(full.x1, 64);
  EXPECT_EQ(full.y1, 48);
}

}  // namespace

// The four-channel dither is DitherOffset itself, channel by channel, bit
// for bit (an independent scalar computation per channel).
TEST(Quantize, FourChannelDitherIsTheScalarOne) {
  for (int py = -3; py < 40; ++py)
    for (int px = -3; px < 40; ++px)
      for (float amplitude : {0.0f, 0.5f, 0.25f, 3.0f}) {
        float four[4];
        hider::DitherOffsetsOf4(hider::HashPixelBase(px, py), amplitude, four);
        for (int c = 0; c < 4; ++c) {
          const float one = hider::DitherOffset(px, py, c, amplitude);
          ASSERT_EQ(std::memcmp(&four[c], &one, sizeof one), 0) << px << "," << py << " c" << c;
        }
      }
}
