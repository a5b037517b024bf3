// imgdiff on images built here with known differences: every expected
// value follows from the construction (sums of squares written out).

#include "tools/imgdiff/imgdiff.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <OpenImageIO/imagebufalgo.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace {

OIIO::ImageBuf Constant(int w, int h, float r, float g, float b) {
  OIIO::ImageSpec spec(w, h, 3, OIIO::TypeDesc::FLOAT);
  spec.channelnames = {"R", "G", "B"};
  OIIO::ImageBuf img(spec);
  const float values[3] = {r, g, b};
  OIIO::ImageBufAlgo::fill(img, values);
  return img;
}

void SetPixel(OIIO::ImageBuf* img, int x, int y, int c, float v) {
  float px[4];
  img->getpixel(x, y, px, 4);
  px[c] = v;
  img->setpixel(x, y, px, img->nchannels());
}

imgdiff::DiffResult Diff(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b, float threshold,
                         bool perceptual = false) {
  imgdiff::DiffOptions o;
  o.threshold = threshold;
  o.perceptual = perceptual;
  imgdiff::DiffResult r;
  std::string error;
  EXPECT_TRUE(imgdiff::Compare(a, b, o, &r, &error)) << error;
  return r;
}

TEST(ImgDiff, IdenticalImagesAreSame) {
  OIIO::ImageBuf a = Constant(8, 6, 0.2f, 0.4f, 0.6f);
  imgdiff::DiffResult r = Diff(a, a, 0.0f);
  EXPECT_EQ(r.overall.rms, 0.0);
  EXPECT_EQ(r.overall.max, 0.0);
  EXPECT_EQ(r.overall.shareOver, 0.0);
  EXPECT_TRUE(r.Same());
  ASSERT_EQ(r.channels.size(), 3u);
  EXPECT_EQ(r.channels[1].name, "G");
}

TEST(ImgDiff, OnePixelOneChannel) {
  OIIO::ImageBuf a = Constant(10, 10, 0.5f, 0.5f, 0.5f);
  OIIO::ImageBuf b(a);  // a deep copy
  SetPixel(&b, 3, 7, 1, 1.0f);  // G: 0.5 -> 1.0 at (3, 7)
  imgdiff::DiffResult r = Diff(a, b, 0.1f);
  // G: one error of 0.5 among 100 values: rms = sqrt(0.25 / 100) = 0.05.
  EXPECT_NEAR(r.channels[1].rms, 0.05, 1e-6);
  EXPECT_NEAR(r.channels[1].max, 0.5, 1e-6);
  EXPECT_EQ(r.channels[1].maxX, 3);
  EXPECT_EQ(r.channels[1].maxY, 7);
  EXPECT_NEAR(r.channels[1].shareOver, 0.01, 1e-12);
  EXPECT_EQ(r.channels[0].rms, 0.0);
  EXPECT_EQ(r.channels[2].shareOver, 0.0);
  // All channels: one error among 300 values.
  EXPECT_NEAR(r.overall.rms, std::sqrt(0.25 / 300.0), 1e-6);
  EXPECT_NEAR(r.overall.max, 0.5, 1e-6);
  EXPECT_NEAR(r.overall.shareOver, 0.01, 1e-12);
  EXPECT_FALSE(r.Same());
  // Above the error the images count as the same.
  EXPECT_TRUE(Diff(a, b, 0.6f).Same());
}

TEST(ImgDiff, PixelCountedOnceWhenSeveralChannelsDiffer) {
  OIIO::ImageBuf a = Constant(4, 5, 0, 0, 0);
  OIIO::ImageBuf b(a);  // a deep copy
  SetPixel(&b, 1, 1, 0, 0.3f);
  SetPixel(&b, 1, 1, 2, 0.4f);
  SetPixel(&b, 2, 4, 2, 0.2f);
  imgdiff::DiffResult r = Diff(a, b, 0.1f);
  EXPECT_NEAR(r.overall.shareOver, 2.0 / 20.0, 1e-12);  // two pixels of twenty
  EXPECT_NEAR(r.channels[2].shareOver, 2.0 / 20.0, 1e-12);
  EXPECT_NEAR(r.channels[0].shareOver, 1.0 / 20.0, 1e-12);
  EXPECT_NEAR(r.overall.rms, std::sqrt((0.09 + 0.16 + 0.04) / 60.0), 1e-6);
  EXPECT_NEAR(r.overall.max, 0.4, 1e-6);
  EXPECT_EQ(r.overall.maxX, 1);
  EXPECT_EQ(r.overall.maxY, 1);
  EXPECT_EQ(r.overall.maxX, 1);
}

TEST(ImgDiff, ConstantOffsetAgainstThreshold) {
  OIIO::ImageBuf a = Constant(16, 16, 0.1f, 0.2f, 0.3f);
  OIIO::ImageBuf b = Constant(16, 16, 0.2f, 0.3f, 0.4f);
  imgdiff::DiffResult below = Diff(a, b, 0.05f);
  EXPECT_NEAR(below.overall.rms, 0.1, 1e-6);
  EXPECT_NEAR(below.overall.max, 0.1, 1e-6);
  EXPECT_NEAR(below.overall.shareOver, 1.0, 1e-12);
  EXPECT_TRUE(Diff(a, b, 0.2f).Same());
}

TEST(ImgDiff, SizeAndChannelMismatchAreErrors) {
  imgdiff::DiffOptions o;
  imgdiff::DiffResult r;
  std::string error;
  EXPECT_FALSE(imgdiff::Compare(Constant(4, 4, 0, 0, 0), Constant(4, 5, 0, 0, 0), o, &r, &error));
  EXPECT_NE(error.find("4x4 against 4x5"), std::string::npos) << error;
  OIIO::ImageBuf gray(OIIO::ImageSpec(4, 4, 1, OIIO::TypeDesc::FLOAT));
  OIIO::ImageBufAlgo::zero(gray);
  EXPECT_FALSE(imgdiff::Compare(Constant(4, 4, 0, 0, 0), gray, o, &r, &error));
  EXPECT_NE(error.find("channel count"), std::string::npos) << error;
}

TEST(ImgDiff, PerceptualSeesLargeChangesOnly) {
  OIIO::ImageBuf a = Constant(32, 32, 0.5f, 0.5f, 0.5f);
  EXPECT_EQ(Diff(a, a, 0.0f, true).perceptualFailPixels, 0);
  OIIO::ImageBuf b(a);  // a deep copy
  OIIO::ImageBufAlgo::fill(b, {1.0f, 0.0f, 0.0f}, OIIO::ROI(8, 24, 8, 24, 0, 1, 0, 3));
  imgdiff::DiffResult r = Diff(a, b, 0.0f, true);
  EXPECT_TRUE(r.perceptualRun);
  EXPECT_GT(r.perceptualFailPixels, 0);
  EXPECT_FALSE(r.Same());
}

TEST(ImgDiff, JsonNamesEveryField) {
  OIIO::ImageBuf a = Constant(2, 2, 0, 0, 0);
  OIIO::ImageBuf b(a);  // a deep copy
  SetPixel(&b, 0, 1, 0, 0.25f);
  imgdiff::DiffOptions o;
  o.threshold = 0.1f;
  imgdiff::DiffResult r = Diff(a, b, 0.1f);
  std::string json = imgdiff::FormatJson(r, o);
  EXPECT_NE(json.find("\"name\": \"R\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"share_over\": 0.25"), std::string::npos) << json;
  EXPECT_NE(json.find("\"same\": false"), std::string::npos) << json;
}

// The command: exit status 0 same, 1 differ, 2 error.
class ImgDiffCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("imgdiff_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Write(const std::string& name, const OIIO::ImageBuf& img) {
    std::string path = (dir_ / name).string();
    EXPECT_TRUE(img.write(path)) << img.geterror();
    return path;
  }
  static int Run(const std::string& args) {
    std::string cmd = std::string(IMGDIFF_EXE) + " " + args + " >/dev/null 2>&1";
    int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::filesystem::path dir_;
};

TEST_F(ImgDiffCommand, ExitStatus) {
  OIIO::ImageBuf a = Constant(8, 8, 0.5f, 0.5f, 0.5f);
  OIIO::ImageBuf b(a);  // a deep copy
  SetPixel(&b, 2, 2, 0, 0.7f);
  std::string pa = Write("a.exr", a), pb = Write("b.exr", b), pc = Write("c.exr", Constant(9, 8, 0, 0, 0));
  EXPECT_EQ(Run(pa + " " + pa), 0);
  EXPECT_EQ(Run(pa + " " + pb), 1);
  EXPECT_EQ(Run(pa + " " + pb + " --threshold 0.3"), 0);
  EXPECT_EQ(Run(pa + " " + pb + " --threshold 0.1 --json"), 1);
  EXPECT_EQ(Run(pa + " " + pc), 2);
  EXPECT_EQ(Run(pa + " " + (dir_ / "missing.exr").string()), 2);
  EXPECT_EQ(Run(pa), 2);
}

}  // namespace
