// Writes a generated benchmark scene as RIB on stdout:
//   make_bench_scene many [COUNT]      COUNT (default 10000) small spheres
//   make_bench_scene dense [RATE]      one sphere at ShadingRate RATE (default 0.01)
//   make_bench_scene column FRAMES [RATE]  FRAMES frames of 12 spheres stacked into one tall image (RATE 0.25)

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "bench/pipeline/scene_gen.h"

int main(int argc, char** argv) {
  std::string kind = argc > 1 ? argv[1] : "many";
  std::string rib;
  if (kind == "many") rib = bench::ManySpheresRib(argc > 2 ? std::atoi(argv[2]) : 10000);
  else if (kind == "dense") rib = bench::DenseSphereRib(argc > 2 ? std::atof(argv[2]) : 0.01);
  else if (kind == "column")
    rib = bench::SphereColumnRib(argc > 2 ? std::max(1, std::atoi(argv[2])) : 1, argc > 3 ? std::atof(argv[3]) : 0.25);
  else {
    std::fprintf(stderr, "usage: make_bench_scene many [COUNT] | dense [SHADINGRATE] | column FRAMES [SHADINGRATE]\n");
    return 2;
  }
  std::fwrite(rib.data(), 1, rib.size(), stdout);
  return 0;
}
