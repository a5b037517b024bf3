#pragma once
// Renders RIB text through the Context and the pipeline into an in-memory
// image, for the pipeline tests.

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <utility>
#include <string>
#include <vector>

#include "reyes/context.h"
#include "reyes/pipeline/pipeline.h"
#include "rib/parser.h"

namespace reyes::testing {

/// A rendered frame (r g b a per pixel, rows top to bottom, and Z) and what the render reported.
struct Image {
  int width = 0, height = 0;
  std::vector<float> rgba;
  std::vector<float> depth;  ///< the Z channel
  reyes::RenderStats stats;
  int renders = 0;
  std::vector<std::string> lines;  ///< diagnostics
  int errors = 0;
  float At(int x, int y, int c) const { return rgba[(size_t(y) * width + x) * 4 + c]; }
  float Alpha(int x, int y) const { return At(x, y, 3); }
  float Red(int x, int y) const { return At(x, y, 0); }
  double AlphaSum() const {
    double sum = 0;
    for (size_t i = 3; i < rgba.size(); i += 4) sum += rgba[i];
    return sum;
  }
  /// The first diagnostic, or "".
  std::string FirstLine() const { return lines.empty() ? std::string() : lines.front(); }
};

/// How to render.
struct RenderOptions {
  int threads = 2;                  ///< TBB workers (more than the cores is allowed)
  std::string shaderPath;           ///< searched before the standard shaders
  slvm::vm::Profile* profile = nullptr;             ///< RenderSettings::profile
  std::function<void(const reyes::Grid&)> onGrid;   ///< RenderSettings::onGrid
};

/// Renders every world block of rib (the last one is kept) with the standard shaders.
inline Image Render(const std::string& rib, const RenderOptions& how = {}) {
  Image image;
  rib::CollectingSink sink;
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
        image.rgba.assign(size_t(image.width) * image.height * 4, 0.0f);
        image.depth.assign(size_t(image.width) * image.height, 0.0f);
        reyes::RenderSettings settings;
        settings.writeDisplays = false;
        settings.profile = how.profile;
        settings.onGrid = how.onGrid;
        settings.onBlock = [&](const hider::PixelBlock& block) {
          for (int y = block.rect.y0; y < block.rect.y1; ++y)
            for (int x = block.rect.x0; x < block.rect.x1; ++x)
              for (int c = 0; c < 5; ++c) {
                if (c < 4) image.rgba[(size_t(y) * image.width + x) * 4 + c] = block.At(x, y, c);
                else image.depth[size_t(y) * image.width + x] = block.At(x, y, c);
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

/// Writes SL sources (file name, text) into the directory `name` under the
/// test's temporary directory; returns that directory (for RenderOptions::shaderPath).
inline std::string ShaderDir(const std::string& name,
                             const std::vector<std::pair<std::string, std::string>>& files) {
  const std::string dir = ::testing::TempDir() + "/" + name;
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  EXPECT_FALSE(error) << dir << ": " << error.message();
  for (const auto& [file, text] : files) std::ofstream(dir + "/" + file) << text;
  return dir;
}

}  // namespace reyes::testing
