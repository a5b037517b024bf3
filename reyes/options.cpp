#include "reyes/options.h"

#include <algorithm>
#include <cmath>

namespace reyes {

double Options::FrameAspect() const {
  if (frameAspectRatio && *frameAspectRatio > 0.0f) return *frameAspectRatio;
  if (yResolution <= 0) return 1.0;
  return static_cast<double>(xResolution) * pixelAspectRatio / static_cast<double>(yResolution);
}

Window Options::EffectiveScreenWindow() const {
  if (screenWindow) return *screenWindow;
  double a = FrameAspect();
  if (!(a > 0.0)) a = 1.0;
  if (a >= 1.0) return Window{-a, a, -1.0, 1.0};
  return Window{-1.0, 1.0, -1.0 / a, 1.0 / a};
}

std::array<int, 2> Options::BucketSize() const {
  const double samples = double(std::max(1.0f, std::round(xSamples))) * double(std::max(1.0f, std::round(ySamples)));
  const int side = samples <= 16.0 ? 32 : 16;
  const float fallback = float(side);
  std::vector<float> v = user.Floats("limits", "bucketsize", {fallback, fallback});
  if (v.size() < 2 || !(v[0] >= 1.0f) || !(v[1] >= 1.0f)) return {side, side};
  return {std::min(ClampToInt(v[0]), kMaxBucketSize), std::min(ClampToInt(v[1]), kMaxBucketSize)};
}

int Options::GridSize() const {
  int n = user.Int("limits", "gridsize", kDefaultGridSize);
  return n > 0 ? std::min(n, kMaxGridSize) : kDefaultGridSize;
}

double Options::ShutterOffset() const {
  const float offset = user.Float("shutter", "offset", 0.0f);
  return std::isfinite(offset) ? double(offset) : 0.0;
}

Color Options::OpacityThreshold() const {
  std::vector<float> v = user.Floats("limits", "othreshold", {0.996f, 0.996f, 0.996f});
  if (v.size() == 1) return Color(v[0]);
  if (v.size() < 3) return Color(0.996f);
  return Color(v[0], v[1], v[2]);
}

std::string Options::SearchPath(std::string_view kind) const {
  return user.String("searchpath", kind, "");
}

}  // namespace reyes
