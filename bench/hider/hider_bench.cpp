// Hider throughput on synthetic grids: point-in-micropolygon tests per
// second and filtered pixels per second, one core, for PixelSamples 1x1,
// 2x2 and 4x4 (1, 4 and 16 samples per pixel), without and with AOVs
// (N, P and s: 7 more floats per sample), micropolygons of 0.4 pixel, and
// the per-bucket sample generation (Reset); smooth and constant shading
// interpolation; and the same with motion blur and depth of field
// (BM_SampleBlurred). peak_rss_MB is the process's
// peak resident memory so far.
//
//   build/bin/hider_bench

#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <cmath>
#include <vector>

#include "hider/bucket.h"
#include "hider/frame.h"
#include "hider/sampler.h"
#include "hider/shaded_grid.h"

namespace {

// A jittered grid of micropolygons of about `mpSize` pixels on a side
// covering the whole bucket plus margin, at depth `z`, opacity `opacity`.
hider::ShadedGridStorage MakeGrid(float x0, float y0, float extent, float mpSize, float z, float opacity,
                                  unsigned seed) {
  const int n = int(std::ceil(extent / mpSize));
  hider::ShadedGridStorage g;
  g.Resize(n, n);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const std::size_t k = std::size_t(j * (n + 1) + i);
      const float jx = hider::UnitFloat(hider::HashPixel(i, j, seed, 0)) - 0.5f;
      const float jy = hider::UnitFloat(hider::HashPixel(i, j, seed, 1)) - 0.5f;
      g.x[k] = x0 + mpSize * (float(i) + 0.4f * jx);
      g.y[k] = y0 + mpSize * (float(j) + 0.4f * jy);
      g.z[k] = z + 0.01f * float(i % 7);
      g.SetColor(k, 0.5f * opacity, 0.25f * opacity, 0.75f * opacity);
      g.SetOpacity(k, opacity, opacity, opacity);
    }
  return g;
}

// Grids inserted per bucket, so that the timer pauses around Reset are
// amortised.
constexpr int kLayers = 16;

double PeakRssMb() {
  struct rusage usage {};
  return getrusage(RUSAGE_SELF, &usage) == 0 ? double(usage.ru_maxrss) / 1024.0 : 0.0;
}

// The AOVs of the "with AOVs" runs.
const std::vector<hider::AovChannel> kAovs = {{"N", "normal"}, {"P", "point"}, {"s", "float"}};

// Gives a grid the AOV planes of kAovs (values from its raster position).
void AddAovs(hider::ShadedGridStorage& g) {
  const std::size_t n = g.x.size();
  for (const hider::AovChannel& a : kAovs) {
    float* d = g.AddAov(a.name, a.Components());
    for (int c = 0; c < a.Components(); ++c)
      for (std::size_t k = 0; k < n; ++k) d[std::size_t(c) * n + k] = c == 0 ? g.x[k] : c == 1 ? g.y[k] : g.z[k];
  }
}

hider::FrameOptions Options(int samples, bool aovs = false) {
  hider::FrameOptions o;
  o.xResolution = 256;
  o.yResolution = 256;
  o.xSamples = o.ySamples = samples;
  o.filter = {"gaussian", 2.0f, 2.0f};
  o.bucketSize = 16;
  if (aovs) o.aovs = kAovs;
  return o;
}

// The timed part of the sampling benchmarks: every layer inserted into a
// bucket Reset (untimed) before each pass; counts samples tested and
// micropolygons met per second.
void TimeInserts(benchmark::State& state, const hider::Frame& frame,
                 const std::vector<hider::ShadedGridStorage>& layers) {
  std::vector<hider::ShadedGrid> views;
  for (const auto& l : layers) views.push_back(l.View());
  hider::Bucket bucket(frame);
  std::uint64_t tested = 0, micropolygons = 0;
  for (auto _ : state) {
    state.PauseTiming();
    bucket.Reset(2, 2);
    state.ResumeTiming();
    for (const auto& v : views) bucket.Insert(v);
    tested += bucket.Stats().samplesTested;
    micropolygons += bucket.Stats().micropolygons;
  }
  state.counters["samples_tested/s"] = benchmark::Counter(double(tested), benchmark::Counter::kIsRate);
  state.counters["micropolygons/s"] = benchmark::Counter(double(micropolygons), benchmark::Counter::kIsRate);
  state.counters["peak_rss_MB"] = PeakRssMb();
}

// Inserts kLayers grids of micropolygons `mpSize` pixels on a side and
// opacity `opacity` into a 16x16 bucket (the timed part), several layers deep.
void RunSampling(benchmark::State& state, float mpSize, float opacity, unsigned seed) {
  const int samples = int(state.range(0));
  const bool aovs = state.range(1) != 0;
  const bool constant = state.range(2) != 0;
  const hider::Frame frame(Options(samples, aovs));
  std::vector<hider::ShadedGridStorage> layers;
  for (int l = 0; l < kLayers; ++l) {
    layers.push_back(MakeGrid(30.0f, 30.0f, 22.0f, mpSize, 20.0f - float(l), opacity, seed + unsigned(l)));
    if (aovs) AddAovs(layers.back());
    if (constant) layers.back().interpolation = hider::ShadingInterpolation::Constant;
  }
  TimeInserts(state, frame, layers);
}

// Sampling: opaque grids, micropolygons ~1 pixel (shading rate 1).
void BM_SampleOpaque(benchmark::State& state) { RunSampling(state, 1.0f, 1.0f, 10u); }

// Micropolygons of 0.4 pixel on a side (shading rate 0.16, as in dense
// renders), opaque: most hold zero, one or two samples, so per-micropolygon
// costs dominate.
void BM_SampleSmallOpaque(benchmark::State& state) { RunSampling(state, 0.4f, 1.0f, 40u); }

// Same as BM_SampleOpaque with partly transparent grids (visible-point lists).
void BM_SampleTransparent(benchmark::State& state) { RunSampling(state, 1.0f, 0.4f, 20u); }

// Blurred sampling: the opaque 1-pixel micropolygons of BM_SampleOpaque
// moving `motion` pixels along x over the shutter, in a frame whose lens
// gives a circle of confusion of `coc` pixels at their depth (0: none).
// Compared with BM_SampleOpaque at the same samples, it is the price of the
// blur (each micropolygon reaches more samples, and tests each at its time
// through its lens).
void BM_SampleBlurred(benchmark::State& state) {
  const int samples = int(state.range(0));
  const float motion = float(state.range(1)), coc = float(state.range(2));
  hider::FrameOptions o = Options(samples);
  if (coc > 0.0f) {
    // focus at depth 10; the layers lie at 20 - l: |1/10 - 1/z| about 0.05.
    o.lensX = o.lensY = coc / 0.05f;
    o.invFocalDistance = 0.1f;
  }
  const hider::Frame frame(o);
  std::vector<hider::ShadedGridStorage> layers;
  for (int l = 0; l < kLayers; ++l) {
    hider::ShadedGridStorage g = MakeGrid(30.0f - motion / 2, 30.0f, 22.0f, 1.0f, 20.0f - float(l), 1.0f, 10u + unsigned(l));
    if (motion > 0.0f) {
      g.keyTimes = {0.0f, 1.0f};
      g.keyX = g.x;
      g.keyY = g.y;
      g.keyZ = g.z;
      for (float x : g.x) g.keyX.push_back(x + motion);
      g.keyY.insert(g.keyY.end(), g.y.begin(), g.y.end());
      g.keyZ.insert(g.keyZ.end(), g.z.begin(), g.z.end());
    }
    layers.push_back(std::move(g));
  }
  TimeInserts(state, frame, layers);
}

// Reset: the samples of a bucket (16x16 pixels plus margin).
void BM_Reset(benchmark::State& state) {
  const int samples = int(state.range(0));
  const hider::Frame frame(Options(samples));
  hider::Bucket bucket(frame);
  std::uint64_t buckets = 0;
  for (auto _ : state) {
    bucket.Reset(2, 2);
    benchmark::ClobberMemory();
    ++buckets;
  }
  state.counters["buckets/s"] = benchmark::Counter(double(buckets), benchmark::Counter::kIsRate);
  state.counters["peak_rss_MB"] = PeakRssMb();
}

// Resolve: compositing plus the 2x2 gaussian filter, per output pixel.
void BM_Resolve(benchmark::State& state) {
  const int samples = int(state.range(0));
  const bool aovs = state.range(1) != 0;
  const hider::Frame frame(Options(samples, aovs));
  auto grid = MakeGrid(30.0f, 30.0f, 22.0f, 1.0f, 5.0f, 1.0f, 31u);
  if (aovs) AddAovs(grid);
  hider::Bucket bucket(frame);
  bucket.Reset(2, 2);
  bucket.Insert(grid.View());
  hider::PixelBlock block;
  std::uint64_t pixels = 0;
  for (auto _ : state) {
    bucket.Resolve(block);
    benchmark::DoNotOptimize(block.data.data());
    pixels += std::uint64_t(block.rect.Width() * block.rect.Height());
  }
  state.counters["pixels/s"] = benchmark::Counter(double(pixels), benchmark::Counter::kIsRate);
  state.counters["peak_rss_MB"] = PeakRssMb();
}

}  // namespace

// xy_samples 1, 2, 4: PixelSamples 1, 4, 16 per pixel; aovs 0 / 1;
// constant 0 / 1: ShadingInterpolation "smooth" / "constant".
BENCHMARK(BM_SampleOpaque)
    ->ArgsProduct({{1, 2, 4}, {0, 1}, {0, 1}})
    ->ArgNames({"xy_samples", "aovs", "constant"});
BENCHMARK(BM_SampleTransparent)
    ->ArgsProduct({{1, 2, 4}, {0, 1}, {0, 1}})
    ->ArgNames({"xy_samples", "aovs", "constant"});
BENCHMARK(BM_SampleSmallOpaque)->ArgsProduct({{2, 4}, {0}, {0, 1}})->ArgNames({"xy_samples", "aovs", "constant"});
// motion 0 / 8 / 32 pixels, circle of confusion 0 / 4 / 16 pixels.
BENCHMARK(BM_SampleBlurred)
    ->ArgsProduct({{2, 4}, {0, 8, 32}, {0, 4, 16}})
    ->ArgNames({"xy_samples", "motion", "coc"});
BENCHMARK(BM_Reset)->Arg(2)->Arg(4)->ArgName("xy_samples");
BENCHMARK(BM_Resolve)->ArgsProduct({{1, 2, 4}, {0, 1}})->ArgNames({"xy_samples", "aovs"});
BENCHMARK_MAIN();
