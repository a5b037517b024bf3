// Pipeline throughput: micropolygons and shaded points per second per core
// for the benchmark scenes (SL shaders running: plastic, bumpy + plastic,
// matte), at 1 and 2 threads, with the load average of the machine beside
// each figure. Peak memory against scene size is measured by rss_scaling.sh
// (one process per size).

#include <benchmark/benchmark.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "bench/pipeline/scene_gen.h"
#include "bench/speed_vs_error/generated_scenes.h"
#include "reyes/context.h"
#include "reyes/pipeline/pipeline.h"
#include "rib/parser.h"

namespace {

/// The 1-minute load average (the machine is shared: report it beside every figure).
double LoadAverage() {
  double load = -1.0;
  if (std::FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf", &load) != 1) load = -1.0;
    std::fclose(f);
  }
  return load;
}

std::string ReadScene(const std::string& name) {
  std::ifstream in(std::string(REYES_SCENE_DIR) + "/" + name);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Parses `rib` once and renders its world block on every iteration.
void RenderBenchmark(benchmark::State& state, const std::string& rib) {
  const int threads = static_cast<int>(state.range(0));
  tbb::global_control allow(tbb::global_control::max_allowed_parallelism, size_t(threads));
  rib::CollectingSink sink;
  std::shared_ptr<const reyes::Scene> scene;
  reyes::ContextOptions options;
  options.defaultSearchPaths["shader"] = std::string(REYES_SCENE_DIR) + "/../shaders";
  reyes::Context context(sink, [&](std::shared_ptr<const reyes::Scene> s) { scene = s; }, options);
  rib::Parser parser(context, sink);
  parser.ParseString(rib, "bench.rib");
  if (!scene) {
    state.SkipWithError("no world block");
    return;
  }
  tbb::task_arena arena(threads);
  reyes::RenderSettings settings;
  settings.writeDisplays = false;
  uint64_t micropolygons = 0, shaded = 0;
  for (auto _ : state) {
    reyes::RenderStats stats;
    arena.execute([&] { reyes::RenderScene(*scene, settings, sink, &stats); });
    micropolygons += stats.micropolygons;
    shaded += stats.shadedPoints;
  }
  state.counters["upolys/s/core"] =
      benchmark::Counter(double(micropolygons) / threads, benchmark::Counter::kIsRate);
  state.counters["shaded/s/core"] = benchmark::Counter(double(shaded) / threads, benchmark::Counter::kIsRate);
  state.counters["upolys"] = double(micropolygons) / double(state.iterations());
  state.counters["shaded"] = double(shaded) / double(state.iterations());
  state.counters["load1"] = LoadAverage();
}

void BM_PlasticSpheres(benchmark::State& state) { RenderBenchmark(state, ReadScene("bench_spheres.rib")); }
void BM_DisplacedBicubicPatch(benchmark::State& state) {
  RenderBenchmark(state, ReadScene("bench_displaced_patch.rib"));
}
void BM_TenThousandSmallPrimitives(benchmark::State& state) {
  RenderBenchmark(state, bench::ManySpheresRib(10000));
}

// One rolling heightfield (at least 4096 faces) as a Catmull-Clark
// SubdivisionMesh and as the B-spline PatchMesh of the same control points:
// the same surface, so the same micropolygons, through two primitives.
// The text a generator of generated_scenes.h writes.
template <class Write>
std::string Generated(Write write) {
  std::string text;
  if (std::FILE* f = std::tmpfile()) {
    write(f);
    std::rewind(f);
    char buf[65536];
    for (size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) text.append(buf, n);
    std::fclose(f);
  }
  return text;
}
std::string FieldRib(bool asPatchMesh) {
  return Generated([&](std::FILE* f) { speedbench::WriteSubdivisionFieldRib(4096, asPatchMesh, f); });
}
void BM_SubdivisionField(benchmark::State& state) { RenderBenchmark(state, FieldRib(false)); }
// Trimmed NURBS (scenes/nurbs.rib): per-sample trim tests on the pieces the loops cross.
void BM_TrimmedNurbs(benchmark::State& state) { RenderBenchmark(state, ReadScene("nurbs.rib")); }
void BM_BSplinePatchField(benchmark::State& state) { RenderBenchmark(state, FieldRib(true)); }

// 10,000 sub-pixel cubic hairs on a head (make_bench_rib hair) and 100,000
// particles (make_bench_rib points); "items/s" counts curves or points.
constexpr long kHairs = 10000, kParticles = 100000;
void BM_Hair(benchmark::State& state) {
  RenderBenchmark(state, Generated([](std::FILE* f) { speedbench::WriteHairRib(kHairs, f); }));
  state.SetItemsProcessed(int64_t(state.iterations()) * kHairs);
}
void BM_Points(benchmark::State& state) {
  RenderBenchmark(state, Generated([](std::FILE* f) { speedbench::WritePointsRib(kParticles, f); }));
  state.SetItemsProcessed(int64_t(state.iterations()) * kParticles);
}

BENCHMARK(BM_PlasticSpheres)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_DisplacedBicubicPatch)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TenThousandSmallPrimitives)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SubdivisionField)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_BSplinePatchField)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Hair)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Points)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TrimmedNurbs)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
