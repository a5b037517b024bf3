// make_bench_rib spheres N | trimesh N | subdiv N | subdivpatch N | hair N | points N | figurine | nurbs:
// writes a generated benchmark scene (RIB) to standard output. subdiv and
// subdivpatch write the same surface, a Catmull-Clark SubdivisionMesh of at
// least N faces and the B-spline PatchMesh of its control points; hair N is
// N cubic curves on a head, points N a cloud of N particles.

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "bench/speed_vs_error/generated_scenes.h"

int main(int argc, char** argv) {
  const char* usage =
      "usage: make_bench_rib spheres COUNT | trimesh TRIANGLES | subdiv FACES | subdivpatch FACES | hair COUNT |\n"
      "       points COUNT | figurine | nurbs\n";
  if (argc == 2 && std::strcmp(argv[1], "figurine") == 0) return speedbench::WriteFigurineRib(stdout) ? 0 : 1;
  if (argc == 2 && std::strcmp(argv[1], "nurbs") == 0) return speedbench::WriteNurbsRib(stdout) ? 0 : 1;
  if (argc != 3) {
    std::fputs(usage, stderr);
    return 2;
  }
  char* end = nullptr;
  const long n = std::strtol(argv[2], &end, 10);
  if (*end != '\0' || n < 1 || n > 100000000) {
    std::fprintf(stderr, "make_bench_rib: bad count '%s'\n", argv[2]);
    return 2;
  }
  bool ok = false;
  if (std::strcmp(argv[1], "spheres") == 0) ok = speedbench::WriteSpheresRib(int(n), stdout);
  else if (std::strcmp(argv[1], "trimesh") == 0) ok = speedbench::WriteTriangleMeshRib(n, stdout);
  else if (std::strcmp(argv[1], "subdiv") == 0) ok = speedbench::WriteSubdivisionFieldRib(n, false, stdout);
  else if (std::strcmp(argv[1], "subdivpatch") == 0) ok = speedbench::WriteSubdivisionFieldRib(n, true, stdout);
  else if (std::strcmp(argv[1], "hair") == 0) ok = speedbench::WriteHairRib(n, stdout);
  else if (std::strcmp(argv[1], "points") == 0) ok = speedbench::WritePointsRib(n, stdout);
  else {
    std::fputs(usage, stderr);
    return 2;
  }
  if (!ok) std::fprintf(stderr, "make_bench_rib: could not write the scene\n");
  return ok ? 0 : 1;
}
