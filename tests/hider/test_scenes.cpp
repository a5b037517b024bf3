#include "tests/hider/test_scenes.h"

#include <cmath>
#include <numbers>

namespace hidertest {

hider::ShadedGridStorage Rectangle(float x0, float y0, float x1, float y1, float z, int nu, int nv,
                                   const float color[3], const float opacity[3]) {
  hider::ShadedGridStorage g;
  g.Resize(nu, nv);
  for (int j = 0; j <= nv; ++j) {
    for (int i = 0; i <= nu; ++i) {
      const std::size_t k = std::size_t(j * (nu + 1) + i);
      g.x[k] = i == nu ? x1 : x0 + (x1 - x0) * float(i) / float(nu);
      g.y[k] = j == nv ? y1 : y0 + (y1 - y0) * float(j) / float(nv);
      g.z[k] = z;
      g.SetColor(k, color[0], color[1], color[2]);
      g.SetOpacity(k, opacity[0], opacity[1], opacity[2]);
    }
  }
  return g;
}

hider::ShadedGridStorage PolarDisk(double cx, double cy, double radius, int nu, int nv) {
  hider::ShadedGridStorage g;
  g.Resize(nu, nv);
  for (int j = 0; j <= nv; ++j) {
    for (int i = 0; i <= nu; ++i) {
      const std::size_t k = std::size_t(j * (nu + 1) + i);
      const int ii = i == nu ? 0 : i;  // close the seam bit-exactly
      const double theta = 2.0 * std::numbers::pi * double(ii) / double(nu);
      const double r = radius * double(j) / double(nv);
      g.x[k] = float(cx + r * std::cos(theta));
      g.y[k] = float(cy + r * std::sin(theta));
      g.z[k] = 1.0f;
      g.SetColor(k, 1, 1, 1);
    }
  }
  return g;
}

std::vector<float> RenderImage(const hider::Frame& frame, const std::vector<hider::ShadedGrid>& grids,
                               const std::vector<int>& order) {
  const hider::PixelRect crop = frame.CropPixels();
  const int nc = frame.ChannelCount();
  std::vector<float> image(std::size_t(crop.Width()) * std::size_t(crop.Height()) * std::size_t(nc), 0.0f);
  std::vector<int> buckets = order;
  if (buckets.empty())
    for (int b = 0; b < frame.BucketsX() * frame.BucketsY(); ++b) buckets.push_back(b);
  hider::Bucket bucket(frame);
  hider::PixelBlock block;
  for (int b : buckets) {
    bucket.Reset(b % frame.BucketsX(), b / frame.BucketsX());
    for (const hider::ShadedGrid& g : grids) bucket.Insert(g);
    bucket.Resolve(block);
    for (int y = block.rect.y0; y < block.rect.y1; ++y)
      for (int x = block.rect.x0; x < block.rect.x1; ++x)
        for (int c = 0; c < nc; ++c)
          image[(std::size_t(y - crop.y0) * std::size_t(crop.Width()) + std::size_t(x - crop.x0)) * std::size_t(nc) +
                std::size_t(c)] = block.At(x, y, c);
  }
  return image;
}

float PixelOf(const hider::Frame& frame, const std::vector<float>& image, int x, int y, int c) {
  const hider::PixelRect crop = frame.CropPixels();
  return image[(std::size_t(y - crop.y0) * std::size_t(crop.Width()) + std::size_t(x - crop.x0)) *
                   std::size_t(frame.ChannelCount()) +
               std::size_t(c)];
}

std::vector<hider::ShadedGrid> Views(const std::vector<hider::ShadedGridStorage>& storages) {
  std::vector<hider::ShadedGrid> out;
  for (const auto& s : storages) out.push_back(s.View());
  return out;
}

hider::FrameOptions BoxOptions(int xres, int yres, int samples) {
  hider::FrameOptions o;
  o.xResolution = xres;
  o.yResolution = yres;
  o.xSamples = samples;
  o.ySamples = samples;
  o.filter = {"box", 1.0f, 1.0f};
  return o;
}

}  // namespace hidertest
