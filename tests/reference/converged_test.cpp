// Rendered references converge: for a plastic sphere under three lights,
// two successively finer reference settings differ by much less than an
// ordinary setting differs from them, and errors shrink as settings refine.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "tools/imgdiff/imgdiff.h"

namespace {

const char* kWorld =
    "Format 96 72 1\n"
    "Projection \"perspective\" \"fov\" [30]\n"
    "Translate 0 0 5\n"
    "WorldBegin\n"
    "  LightSource \"ambientlight\" 1 \"intensity\" [0.1]\n"
    "  LightSource \"distantlight\" 2 \"intensity\" [0.8] \"from\" [1 2 -2] \"to\" [0 0 0]\n"
    "  LightSource \"pointlight\" 3 \"intensity\" [10] \"from\" [-2 1 -3]\n"
    "  Surface \"plastic\" \"Ks\" [0.6] \"roughness\" [0.1]\n"
    "  Color [0.8 0.3 0.2]\n"
    "  Sphere 1 -1 1 360\n"
    "  Translate 1.2 -0.6 -0.5\n"
    "  Color [0.2 0.5 0.8]\n"
    "  Sphere 0.35 -0.35 0.35 360\n"
    "WorldEnd\n";

class ConvergedTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("reyes_converged_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Render(double shadingRate, int samples) {
    char name[64];
    std::snprintf(name, sizeof name, "sr%g_ps%d", shadingRate, samples);
    const std::string image = (dir_ / (std::string(name) + ".exr")).string();
    const std::string rib = (dir_ / (std::string(name) + ".rib")).string();
    std::ofstream(rib) << "Display \"" << image << "\" \"openexr\" \"rgba\" \"string type\" \"float\"\n"
                       << "ShadingRate " << shadingRate << "\nPixelSamples " << samples << " " << samples << "\n"
                       << kWorld;
    const std::string cmd = std::string(REYES_EXE) + " --quiet --shaderpath " + REYES_SHADER_DIR + " " + rib;
    const int status = std::system(cmd.c_str());
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << cmd;
    return image;
  }
  static double Rms(const std::string& a, const std::string& b) {
    imgdiff::DiffResult r;
    std::string error;
    EXPECT_TRUE(imgdiff::CompareFiles(a, b, imgdiff::DiffOptions{}, &r, &error)) << error;
    return r.overall.rms;
  }
  std::filesystem::path dir_;
};

TEST_F(ConvergedTest, FinerReferencesAgree) {
  const std::string finest = Render(0.0625, 16);
  const std::string fine = Render(0.125, 12);
  const std::string ordinary = Render(1, 4);
  const std::string coarse = Render(4, 1);
  const double eFine = Rms(fine, finest), eOrdinary = Rms(ordinary, finest), eCoarse = Rms(coarse, finest);
  std::printf("RMS against ShadingRate 0.0625 / PixelSamples 16: 0.125/12 %.5f, 1/4 %.5f, 4/1 %.5f\n", eFine,
              eOrdinary, eCoarse);
  EXPECT_GT(eFine, 0.0);  // the settings do change the image
  EXPECT_LT(eFine, 0.25 * eOrdinary);
  EXPECT_LT(eOrdinary, eCoarse);
}

}  // namespace
