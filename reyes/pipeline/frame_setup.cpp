#include "reyes/pipeline/frame_setup.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>

#include "reyes/user_params.h"

namespace reyes {

double MaxStretch(const Matrix4& m) {
  double ata[3][3];
  double frobenius = 0.0;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      ata[r][c] = 0.0;
      for (int k = 0; k < 3; ++k) ata[r][c] += m(r, k) * m(c, k);
      frobenius += m(r, c) * m(r, c);
    }
  if (!(frobenius > 0.0) || !std::isfinite(frobenius)) return std::sqrt(std::max(0.0, frobenius));
  double v[3] = {1.0, 0.7, 0.4}, lambda = 0.0;
  for (int it = 0; it < 100; ++it) {
    double w[3];
    for (int r = 0; r < 3; ++r) w[r] = ata[r][0] * v[0] + ata[r][1] * v[1] + ata[r][2] * v[2];
    const double len = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    if (!(len > 0.0)) break;
    for (int r = 0; r < 3; ++r) v[r] = w[r] / len;
    lambda = len;
  }
  // Power iteration approaches the largest eigenvalue from below: a tiny
  // margin keeps the bound conservative; the Frobenius norm caps it.
  return std::min(std::sqrt(frobenius), std::sqrt(lambda) * (1.0 + 1e-6));
}

hider::DisplaySpec ToDisplaySpec(const Display& d, const Options& options) {
  hider::DisplaySpec spec;
  spec.name = d.name;
  std::string type = d.type;
  for (char& ch : type) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  spec.type = type;
  spec.mode = d.mode.empty() ? "rgba" : d.mode;
  for (const rib::Parameter& p : d.params)
    if (p.name == "type" && !p.strings.empty() && p.strings[0] == "float") spec.floatPixels = true;
  auto quantize = [&](std::string_view key, hider::QuantizeSpec* out) {
    auto it = options.quantize.find(key);
    if (it == options.quantize.end()) return;
    out->one = it->second.one;
    out->min = it->second.min;
    out->max = it->second.max;
    out->ditherAmplitude = it->second.ditherAmplitude;
  };
  quantize("rgba", &spec.colorQuantize);
  quantize("z", &spec.depthQuantize);
  return spec;
}

void SetDepthMapMatrices(const SpaceTable& spaces, hider::DisplaySpec* spec) {
  const Matrix4 normalFromNdc(2, 0, 0, 0, 0, -2, 0, 0, 0, 0, 1, 0, -1, 1, 0, 1);
  const Matrix4 screen = spaces.cameraFromWorld * spaces.screenFromCamera * spaces.ndcFromScreen * normalFromNdc;
  for (int k = 0; k < 16; ++k) {
    spec->worldToCamera[size_t(k)] = static_cast<float>(spaces.cameraFromWorld.Rows()[size_t(k)]);
    spec->worldToScreen[size_t(k)] = static_cast<float>(screen.Rows()[size_t(k)]);
  }
}

hider::FrameOptions ToFrameOptions(const Options& o) {
  hider::FrameOptions f;
  f.xResolution = o.xResolution;
  f.yResolution = o.yResolution;
  f.cropXMin = static_cast<float>(o.cropWindow.xMin);
  f.cropXMax = static_cast<float>(o.cropWindow.xMax);
  f.cropYMin = static_cast<float>(o.cropWindow.yMin);
  f.cropYMax = static_cast<float>(o.cropWindow.yMax);
  f.xSamples = std::max(1, ClampToInt(std::round(o.xSamples)));
  f.ySamples = std::max(1, ClampToInt(std::round(o.ySamples)));
  f.filter.name = o.pixelFilter;
  f.filter.xWidth = o.filterXWidth;
  f.filter.yWidth = o.filterYWidth;
  f.nearClip = o.nearClip;
  f.farClip = o.farClip;
  Color threshold = o.OpacityThreshold();
  for (int c = 0; c < 3; ++c) f.opacityThreshold[c] = threshold[c];
  std::array<int, 2> bucket = o.BucketSize();
  f.bucketSize = std::max(1, std::max(bucket[0], bucket[1]));
  f.gain = o.gain;
  f.gamma = o.gamma;
  return f;
}

void SetLens(const Options& o, const SpaceTable& spaces, hider::FrameOptions* f) {
  if (!(std::isfinite(o.fStop) && o.fStop > 0.0f && o.focalLength > 0.0f && o.focalDistance > 0.0f)) return;
  if (o.projection != ProjectionKind::Perspective) return;
  const Matrix4 m = spaces.RasterFromCamera();
  const Vec3 centre = m.TransformPoint(Vec3(0.0, 0.0, 1.0));
  const Vec3 right = m.TransformPoint(Vec3(1.0, 0.0, 1.0));
  const Vec3 up = m.TransformPoint(Vec3(0.0, 1.0, 1.0));
  const double radius = double(o.focalLength) / (2.0 * double(o.fStop));
  f->lensX = static_cast<float>(radius * (right.x - centre.x));
  f->lensY = static_cast<float>(radius * (up.y - centre.y));
  f->invFocalDistance = static_cast<float>(1.0 / double(o.focalDistance));
  if (!std::isfinite(f->lensX) || !std::isfinite(f->lensY) || !std::isfinite(f->invFocalDistance))
    f->lensX = f->lensY = f->invFocalDistance = 0.0f;
}

}  // namespace reyes
