// Renders each analytic scene and checks every pixel against the bounds that
// follow from its closed form and the renderer's sampling (one jittered
// sample per stratum, the same filter); the deliberately wrong variants of
// the scenes must break those bounds, so the check can fail.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <OpenImageIO/imagebuf.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "tests/reference/analytic_reference.h"
#include "tools/imgdiff/imgdiff.h"

namespace {

// Float EXR output; the renderer's tabulated filter is within 1e-4 of exact.
constexpr double kTolerance = 3e-4;

struct Outcome {
  long violations = 0;  // pixel channels outside [lo - tol, hi + tol]
  double worst = 0;     // largest distance outside
  double rms = 0;       // RMS error against the reference
  double alphaSum = 0, refAlphaSum = 0;
  reference::ReferenceImages ref;
};

class AnalyticTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("reyes_analytic_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Renders `rendered` (perhaps a wrong variant) and checks it against the
  // closed form of `truth`.
  Outcome Check(const reference::AnalyticScene& truth, const reference::AnalyticScene& rendered, int samples) {
    const std::string image = (dir_ / (rendered.name + ".exr")).string();
    const std::string rib = (dir_ / (rendered.name + ".rib")).string();
    std::ofstream(rib) << reference::SceneRib(rendered, samples, image);
    const std::string cmd = std::string(REYES_EXE) + " --quiet --shaderpath " + REYES_SHADER_DIR + " " + rib;
    const int status = std::system(cmd.c_str());
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << cmd;
    Outcome out;
    OIIO::ImageBuf img;
    std::string error;
    if (!imgdiff::ReadImage(image, &img, &error)) {
      ADD_FAILURE() << error;
      return out;
    }
    reference::Sampling sampling;
    sampling.pixelSamples = samples;
    sampling.filter = truth.filter;
    sampling.dilation = truth.dilation;
    out.ref = reference::ComputeReference(*truth.image, truth.width, truth.height, sampling);
    EXPECT_EQ(img.spec().width, truth.width);
    EXPECT_EQ(img.spec().height, truth.height);
    EXPECT_EQ(img.spec().nchannels, 4);
    if (img.spec().width != truth.width || img.spec().height != truth.height || img.spec().nchannels != 4)
      return out;
    double sq = 0;
    for (int y = 0; y < truth.height; ++y)
      for (int x = 0; x < truth.width; ++x) {
        float px[4];
        img.getpixel(x, y, px, 4);
        const std::size_t o = (std::size_t(y) * truth.width + x) * 4;
        for (int c = 0; c < 4; ++c) {
          const double v = px[c];
          const double outside = std::max(out.ref.lo[o + c] - kTolerance - v, v - out.ref.hi[o + c] - kTolerance);
          if (outside > 0) {
            if (out.violations < 5 && &truth == &rendered)
              ADD_FAILURE() << truth.name << " pixel (" << x << ", " << y << ") channel " << c << ": " << v
                            << " outside [" << out.ref.lo[o + c] << ", " << out.ref.hi[o + c] << "], reference "
                            << out.ref.ref[o + c];
            ++out.violations;
            out.worst = std::max(out.worst, outside);
          }
          sq += (v - out.ref.ref[o + c]) * (v - out.ref.ref[o + c]);
        }
        out.alphaSum += px[3];
        out.refAlphaSum += out.ref.ref[o + 3];
      }
    out.rms = std::sqrt(sq / (4.0 * truth.width * truth.height));
    std::printf("%s, PixelSamples %d: RMS error %.5f against the closed form, %ld channels outside the bounds\n",
                rendered.name.c_str(), samples, out.rms, out.violations);
    return out;
  }

  std::filesystem::path dir_;
};

const reference::AnalyticScene& Scene(const std::vector<reference::AnalyticScene>& scenes, const std::string& name) {
  for (const auto& s : scenes)
    if (s.name == name) return s;
  throw std::runtime_error("no scene " + name);
}

TEST_F(AnalyticTest, DiskCoverage) {
  const auto scenes = reference::AnalyticScenes();
  const auto& disk = Scene(scenes, "disk");
  for (int n : {2, 4}) {
    Outcome o = Check(disk, disk, n);
    EXPECT_EQ(o.violations, 0) << "worst " << o.worst;
    // The reference itself: 0.8 inside, nothing far outside.
    EXPECT_NEAR(o.ref.ref[(32 * 64 + 32) * 4], 0.8, 1e-6);
    EXPECT_EQ(o.ref.ref[(1 * 64 + 62) * 4 + 3], 0.0);
  }
}

TEST_F(AnalyticTest, SquaresHaveTheirArea) {
  const auto scenes = reference::AnalyticScenes();
  const auto& squares = Scene(scenes, "squares");
  const double area = 15.5 * 13.3 + 28.5 * 7.5 + 0.7 * 28.0 + 19.6 * 19.7;
  for (int n : {2, 4}) {
    Outcome o = Check(squares, squares, n);
    EXPECT_EQ(o.violations, 0) << "worst " << o.worst;
    // With a 1x1 box filter the summed alpha is the covered area: to the
    // integration's resolution for the reference; for the render within the
    // strata the edges cross (a stratum straddling an edge is off by at most
    // its area 1 / n^2, and the edges cross fewer than 2 n per pixel of
    // perimeter).
    EXPECT_NEAR(o.refAlphaSum, area, 1e-4 * area);
    const double perimeter = 2 * (15.5 + 13.3 + 28.5 + 7.5 + 0.7 + 28.0 + 19.6 + 19.7);
    EXPECT_NEAR(o.alphaSum, area, 2 * perimeter * n / double(n * n)) << "PixelSamples " << n;
  }
}

TEST_F(AnalyticTest, CompositeOfTransparentSquares) {
  const auto scenes = reference::AnalyticScenes();
  const auto& composite = Scene(scenes, "composite");
  for (int n : {2, 4}) {
    Outcome o = Check(composite, composite, n);
    EXPECT_EQ(o.violations, 0) << "worst " << o.worst;
    // Inside all four squares (pixel 30, 35): red over green over blue over grey.
    const std::size_t p = (35 * 64 + 30) * 4;
    EXPECT_NEAR(o.ref.ref[p + 0], 0.5 + 0.5 * 0.6 * 0.3 * 0.6, 1e-6);
    EXPECT_NEAR(o.ref.ref[p + 1], 0.5 * 0.4 + 0.5 * 0.6 * 0.3 * 0.6, 1e-6);
    EXPECT_NEAR(o.ref.ref[p + 2], 0.5 * 0.6 * 0.7 + 0.5 * 0.6 * 0.3 * 0.6, 1e-6);
    EXPECT_NEAR(o.ref.ref[p + 3], 1.0, 1e-6);
  }
}

TEST_F(AnalyticTest, MatteSphereShading) {
  const auto scenes = reference::AnalyticScenes();
  const auto& sphere = Scene(scenes, "matte_sphere");
  for (int n : {2, 4}) {
    Outcome o = Check(sphere, sphere, n);
    EXPECT_EQ(o.violations, 0) << "worst " << o.worst;
  }
}

// The bounds are tight enough to see a 10% change of Kd, a disk 0.3 px too
// large, squares 0.3 px off and an opacity 0.05 off.
TEST_F(AnalyticTest, WrongScenesBreakTheBounds) {
  const auto truth = reference::AnalyticScenes(0);
  const auto wrong = reference::AnalyticScenes(1);
  ASSERT_EQ(truth.size(), wrong.size());
  for (std::size_t i = 0; i < truth.size(); ++i) {
    Outcome o = Check(truth[i], wrong[i], 4);
    EXPECT_GE(o.violations, 20) << truth[i].name << ": the wrong variant passed the check";
  }
}

}  // namespace
