// Fuzz target of the whole renderer: any input is parsed, every world block
// it makes is rendered, and nothing may crash, hang, read out of bounds or
// overflow (with the sanitizers), whatever the numbers in it (1e38, NaN,
// huge counts). The renderer bounds what a scene asks for itself; the only
// thing this harness changes is the image: at most 16 x 16 pixels, 2 x 2
// samples and micropolygons of a pixel, and grids of at least such an
// image's 256 micropolygons ("gridsize" 1 makes each micropolygon a grid of
// its own, measured and planned alone: bounded by the micropolygon budget,
// yet 2 s for the spiked patch in a release build and a hundred times that
// under the sanitizers, for each primitive of an input), so that one input
// renders in milliseconds and a slow input is a real finding (libFuzzer's
// -timeout), not a large image or a fine grid. Nothing is
// written: no displays, no Make* files, no archives read from disk.

#include <tbb/global_control.h>

#include <algorithm>
#include <cstdlib>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string_view>

#include "reyes/camera.h"
#include "reyes/context.h"
#include "reyes/pipeline/pipeline.h"
#include "rib/parser.h"

namespace {

constexpr int kMinGridSize = 256;

class NullSink : public rib::DiagnosticSink {
 protected:
  void Report(rib::Severity, const rib::Location&, const std::string&) override {}
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static tbb::global_control oneThread(tbb::global_control::max_allowed_parallelism, 1);
  // Never OpenImageIO: a map a shader names reads as missing.
  static const int noModule = setenv("REYES_OIIO_MODULE", "/nonexistent/fuzz_render", 1);
  (void)noModule;
  std::string_view text(reinterpret_cast<const char*>(data), size);
  NullSink sink;
  reyes::ContextOptions options;
  options.defaultSearchPaths["shader"] = REYES_SHADER_DIR;
  options.makeTextures = false;
  int worlds = 0;
  reyes::Context context(
      sink,
      [&](std::shared_ptr<const reyes::Scene> scene) {
        if (++worlds > 4) return;  // a few frames per input
        reyes::Scene small = *scene;
        reyes::Options& o = small.options;
        o.xResolution = std::clamp(o.xResolution, 1, 16);
        o.yResolution = std::clamp(o.yResolution, 1, 16);
        o.xSamples = std::min(o.xSamples, 2.0f);
        o.ySamples = std::min(o.ySamples, 2.0f);
        if (o.GridSize() < kMinGridSize)
          if (const rib::Parameter* given = o.user.Find("limits", "gridsize")) {
            rib::Parameter coarser = *given;
            for (int& n : coarser.ints) n = kMinGridSize;
            for (float& n : coarser.floats) n = float(kMinGridSize);
            o.user.Set("limits", coarser);
          }
        small.spaces = reyes::BuildSpaceTable(o, scene->spaces.cameraFromWorld, scene->spaces.cameraFromNamed);
        // Micropolygons no finer than a pixel: the renderer's budget scales
        // with the image at the shading rate, and must be met in time.
        for (reyes::Primitive& p : small.primitives) {
          if (!(p.attributes->shadingRate < 1.0f)) continue;
          auto coarser = std::make_shared<reyes::Attributes>(*p.attributes);
          coarser->shadingRate = 1.0f;
          p.attributes = std::move(coarser);
        }
        reyes::RenderSettings settings;
        settings.writeDisplays = false;
        reyes::RenderScene(small, settings, sink, nullptr);
      },
      options);
  rib::ParseOptions parse;
  parse.readArchiveFiles = false;
  parse.maxReplayedRequests = 20000;
  rib::Parser parser(context, sink, parse);
  parser.ParseString(text, "fuzz.rib");
  return 0;
}
