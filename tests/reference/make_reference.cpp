// make_reference OUTDIR [PIXELSAMPLES]: writes, for each analytic scene, the
// RIB that renders it (NAME.rib, rendering to NAME_render.exr) and its
// closed-form reference with the sampling bounds (NAME_ref.exr, NAME_lo.exr,
// NAME_hi.exr), so that `reyes NAME.rib && imgdiff NAME_render.exr
// NAME_ref.exr` can be run by hand.

#include <OpenImageIO/imagebuf.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "tests/reference/analytic_reference.h"

namespace {

bool Write(const std::string& path, const std::vector<float>& rgba, int w, int h) {
  OIIO::ImageSpec spec(w, h, 4, OIIO::TypeDesc::FLOAT);
  spec.channelnames = {"R", "G", "B", "A"};
  spec.alpha_channel = 3;
  OIIO::ImageBuf buf(spec, const_cast<float*>(rgba.data()));
  if (!buf.write(path)) {
    std::fprintf(stderr, "make_reference: %s: %s\n", path.c_str(), buf.geterror().c_str());
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: make_reference OUTDIR [PIXELSAMPLES]\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  const int samples = argc == 3 ? std::atoi(argv[2]) : 4;
  if (samples < 1 || samples > 64) {
    std::fprintf(stderr, "make_reference: PIXELSAMPLES must be 1..64\n");
    return 2;
  }
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  bool ok = true;
  for (const reference::AnalyticScene& s : reference::AnalyticScenes()) {
    const std::string base = (dir / s.name).string();
    std::ofstream(base + ".rib") << reference::SceneRib(s, samples, base + "_render.exr");
    reference::Sampling sampling;
    sampling.pixelSamples = samples;
    sampling.filter = s.filter;
    sampling.dilation = s.dilation;
    reference::ReferenceImages r = reference::ComputeReference(*s.image, s.width, s.height, sampling);
    ok = Write(base + "_ref.exr", r.ref, s.width, s.height) && ok;
    ok = Write(base + "_lo.exr", r.lo, s.width, s.height) && ok;
    ok = Write(base + "_hi.exr", r.hi, s.width, s.height) && ok;
    std::printf("%s: %s -> %s.rib, %s_ref.exr\n", s.name.c_str(), s.description.c_str(), base.c_str(), base.c_str());
  }
  return ok ? 0 : 1;
}
