// make_bench_rib spheres N | trimesh N: writes a generated benchmark scene
// (RIB) to standard output.

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "bench/speed_vs_error/generated_scenes.h"

int main(int argc, char** argv) {
  if (argc != 3 || (std::strcmp(argv[1], "spheres") != 0 && std::strcmp(argv[1], "trimesh") != 0)) {
    std::fprintf(stderr, "usage: make_bench_rib spheres COUNT | trimesh TRIANGLES\n");
    return 2;
  }
  char* end = nullptr;
  const long n = std::strtol(argv[2], &end, 10);
  if (*end != '\0' || n < 1 || n > 100000000) {
    std::fprintf(stderr, "make_bench_rib: bad count '%s'\n", argv[2]);
    return 2;
  }
  const bool ok = std::strcmp(argv[1], "spheres") == 0 ? speedbench::WriteSpheresRib(int(n), stdout)
                                                       : speedbench::WriteTriangleMeshRib(n, stdout);
  if (!ok) std::fprintf(stderr, "make_bench_rib: could not write the scene\n");
  return ok ? 0 : 1;
}
