#include "tests/pipeline/render_rib.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "reyes/context.h"
#include "rib/parser.h"

namespace pipelinetest {

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

double RenderedImage::AlphaSum() const {
  double sum = 0;
  for (size_t i = 3; i < rgba.size(); i += 4) sum += rgba[i];
  return sum;
}

int RenderedImage::Mentions(const std::string& text) const {
  int n = 0;
  for (const std::string& line : lines)
    if (line.find(text) != std::string::npos) ++n;
  return n;
}

RenderedImage Render(const std::string& rib, const RenderOptions& how) {
  RenderedImage image;
  rib::CollectingSink sink;
  // Allow more workers than cores so that 8 threads really run 8 ways.
  tbb::global_control allow(tbb::global_control::max_allowed_parallelism, size_t(how.threads));
  tbb::task_arena arena(how.threads);
  reyes::ContextOptions options;  // the standard shaders, as the reyes command finds them
  options.defaultSearchPaths["shader"] =
      how.shaderPath.empty() ? std::string(REYES_SHADER_DIR) : how.shaderPath + ":" + REYES_SHADER_DIR;
  reyes::Context context(
      sink,
      [&](std::shared_ptr<const reyes::Scene> scene) {
        image.width = scene->options.xResolution;
        image.height = scene->options.yResolution;
        image.rgba.assign(size_t(image.width) * size_t(image.height) * 4, 0.0f);
        image.depth.assign(size_t(image.width) * size_t(image.height), 0.0f);
        reyes::RenderSettings settings;
        settings.writeDisplays = how.writeDisplays;
        settings.profile = how.profile;
        settings.onGrid = how.onGrid;
        settings.occlusionCulling = how.occlusionCulling;
        settings.dicingRatio = how.dicingRatio;
        settings.shadeBatch = how.shadeBatch;
        settings.overrideCrop = how.overrideCrop;
        for (int k = 0; k < 4; ++k) settings.cropWindow[k] = how.cropWindow[k];
        settings.onBlock = [&](const hider::PixelBlock& block) {
          for (int y = block.rect.y0; y < block.rect.y1; ++y)
            for (int x = block.rect.x0; x < block.rect.x1; ++x) {
              const size_t k = size_t(y) * size_t(image.width) + size_t(x);
              for (int c = 0; c < 4; ++c) image.rgba[k * 4 + size_t(c)] = block.At(x, y, c);
              image.depth[k] = block.At(x, y, 4);
            }
        };
        arena.execute([&] { EXPECT_TRUE(reyes::RenderScene(*scene, settings, sink, &image.stats)); });
        ++image.renders;
      },
      options);
  rib::Parser parser(context, sink);
  parser.ParseString(rib, "test.rib");
  image.lines = sink.lines;
  image.errors = sink.ErrorCount();
  return image;
}

std::string ShaderDir(const std::string& name, const std::vector<std::pair<std::string, std::string>>& files) {
  // One folder a test (ctest runs tests as parallel processes that must not
  // rewrite each other's shaders mid-compile).
  const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string dir = ::testing::TempDir() + "/" + name + (test ? std::string(".") + test->name() : "");
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  EXPECT_FALSE(error) << dir << ": " << error.message();
  for (const auto& [file, text] : files) std::ofstream(dir + "/" + file) << text;
  return dir;
}

RenderedImage RenderClean(const std::string& rib, const RenderOptions& how) {
  RenderedImage image = Render(rib, how);
  EXPECT_EQ(image.errors, 0) << image.FirstLine();
  EXPECT_EQ(image.renders, 1);
  return image;
}

}  // namespace pipelinetest
