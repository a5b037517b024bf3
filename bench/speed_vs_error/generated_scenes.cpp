#include "bench/speed_vs_error/generated_scenes.h"

#include "hider/sampler.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace speedbench {
namespace {

// Options on their own lines, so that the speed_vs_error runner can replace them.
void WriteHeader(std::FILE* out, const char* comment, const char* camera) {
  std::fprintf(out,
               "##RenderMan RIB\n# %s\nversion 3.04\nFormat 640 480 1\nPixelSamples 4 4\nShadingRate 1\n%s"
               "WorldBegin\n"
               "  LightSource \"ambientlight\" 1 \"intensity\" [0.1]\n"
               "  LightSource \"distantlight\" 2 \"intensity\" [0.8] \"from\" [1 2 -2] \"to\" [0 0 0]\n"
               "  LightSource \"pointlight\" 3 \"intensity\" [30] \"from\" [-4 3 -4]\n",
               comment, camera);
}

}  // namespace

bool WriteSpheresRib(int count, std::FILE* out) {
  if (count < 1) return false;
  int side = 1;
  while (side * side < count) ++side;
  char comment[128];
  std::snprintf(comment, sizeof comment, "Benchmark: %d plastic spheres on a %dx%d lattice (generated).", count,
                side, side);
  WriteHeader(out, comment, "Projection \"perspective\" \"fov\" [40]\nTranslate 0 0 12\n");
  // The frame at z = 12 spans about +-5.8 by +-4.4.
  const double dx = 11.2 / side, dy = 8.4 / side;
  const double radius = 0.45 * std::min(dx, dy);
  std::fprintf(out, "  Surface \"plastic\" \"Ks\" [0.5] \"roughness\" [0.1]\n");
  for (int i = 0; i < count; ++i) {
    const int ix = i % side, iy = i / side;
    const std::uint32_t h = hider::HashU32(std::uint32_t(i) + 1);
    const double x = -5.6 + dx * (ix + 0.5), y = -4.2 + dy * (iy + 0.5);
    std::fprintf(out,
                 "  AttributeBegin Color [%.3f %.3f %.3f] Translate %.5f %.5f 0 Sphere %.5f %.5f %.5f 360 "
                 "AttributeEnd\n",
                 0.2 + 0.7 * (h & 255) / 255.0, 0.2 + 0.7 * ((h >> 8) & 255) / 255.0,
                 0.2 + 0.7 * ((h >> 16) & 255) / 255.0, x, y, radius, -radius, radius);
  }
  std::fprintf(out, "WorldEnd\n");
  return std::ferror(out) == 0;
}

bool WriteTriangleMeshRib(long triangles, std::FILE* out) {
  if (triangles < 2) return false;
  // side x side quads, two triangles each.
  long side = 1;
  while (2 * side * side < triangles) ++side;
  const long verts = (side + 1) * (side + 1);
  char comment[160];
  std::snprintf(comment, sizeof comment, "Benchmark: a heightfield of %ld triangles (%ldx%ld quads, generated).",
                2 * side * side, side, side);
  WriteHeader(out, comment,
              "Projection \"perspective\" \"fov\" [45]\nTranslate 0 0 9\nRotate -50 1 0 0\n");
  std::fprintf(out, "  Surface \"plastic\" \"Ks\" [0.4] \"roughness\" [0.15]\n  Color [0.55 0.6 0.45]\n");
  std::fprintf(out, "  PointsPolygons [");
  for (long i = 0; i < 2 * side * side; ++i) std::fputs(i % 64 == 63 ? "3\n" : "3 ", out);
  std::fprintf(out, "]\n  [");
  for (long j = 0; j < side; ++j) {
    for (long i = 0; i < side; ++i) {
      const long a = j * (side + 1) + i, b = a + 1, c = a + side + 1, d = c + 1;
      std::fprintf(out, "%ld %ld %ld %ld %ld %ld\n", a, b, d, a, d, c);
    }
  }
  std::fprintf(out, "]\n  \"P\" [");
  for (long v = 0; v < verts; ++v) {
    const double x = -5.0 + 10.0 * double(v % (side + 1)) / double(side);
    const double y = -5.0 + 10.0 * double(v / (side + 1)) / double(side);
    const double z = 0.35 * std::sin(1.7 * x) * std::cos(1.3 * y) + 0.15 * std::sin(4.1 * x + 2.3 * y) +
                     0.05 * std::cos(9.0 * x - 7.0 * y);
    std::fprintf(out, "%.5f %.5f %.5f\n", x, y, z);
  }
  std::fprintf(out, "]\nWorldEnd\n");
  return std::ferror(out) == 0;
}

}  // namespace speedbench
