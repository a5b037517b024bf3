#include "bench/speed_vs_error/generated_scenes.h"

#include "hider/sampler.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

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

namespace {

double FieldHeight(double x, double y) {
  return 0.35 * std::sin(1.7 * x) * std::cos(1.3 * y) + 0.15 * std::sin(4.1 * x + 2.3 * y) +
         0.05 * std::cos(9.0 * x - 7.0 * y);
}

}  // namespace

bool WriteSubdivisionFieldRib(long faces, bool asPatchMesh, std::FILE* out) {
  if (faces < 9) return false;
  // side x side quads over (side + 1)^2 control points.
  long side = 3;
  while (side * side < faces) ++side;
  const long n = side + 1;
  char comment[200];
  std::snprintf(comment, sizeof comment, "Benchmark: a rolling heightfield over %ldx%ld control points as %s (generated).",
                n, n,
                asPatchMesh ? "a uniform bicubic B-spline PatchMesh"
                            : "a Catmull-Clark SubdivisionMesh whose outer ring of faces are holes");
  WriteHeader(out, comment, "Projection \"perspective\" \"fov\" [45]\nTranslate 0 0 9\nRotate -50 1 0 0\n");
  std::fprintf(out, "  Surface \"plastic\" \"Ks\" [0.4] \"roughness\" [0.15]\n  Color [0.55 0.6 0.45]\n");
  if (asPatchMesh) {
    std::fprintf(out, "  Basis \"b-spline\" 1 \"b-spline\" 1\n  PatchMesh \"bicubic\" %ld \"nonperiodic\" %ld \"nonperiodic\"",
                 n, n);
  } else {
    std::fprintf(out, "  SubdivisionMesh \"catmull-clark\" [");
    for (long i = 0; i < side * side; ++i) std::fputs(i % 64 == 63 ? "4\n" : "4 ", out);
    std::fprintf(out, "]\n  [");
    for (long j = 0; j < side; ++j)
      for (long i = 0; i < side; ++i) {
        const long a = j * n + i;
        std::fprintf(out, "%ld %ld %ld %ld\n", a, a + 1, a + n + 1, a + n);
      }
    std::fprintf(out, "]\n  [\"hole\"] [%ld 0] [", 4 * side - 4);
    for (long j = 0; j < side; ++j)
      for (long i = 0; i < side; ++i)
        if (i == 0 || j == 0 || i == side - 1 || j == side - 1) std::fprintf(out, "%ld ", j * side + i);
    std::fprintf(out, "] []");
  }
  std::fprintf(out, "\n  \"P\" [");
  for (long v = 0; v < n * n; ++v) {
    const double x = -5.0 + 10.0 * double(v % n) / double(side);
    const double y = -5.0 + 10.0 * double(v / n) / double(side);
    std::fprintf(out, "%.5f %.5f %.5f\n", x, y, FieldHeight(x, y));
  }
  std::fprintf(out, "]\nWorldEnd\n");
  return std::ferror(out) == 0;
}

bool WriteFigurineRib(std::FILE* out) {
  // The profile (height, radius), bottom to top; rings 9 and 10 are the
  // hat's brim (creased), the last ring its top edge (infinitely sharp).
  const double profile[][2] = {{0.0, 0.55},  {0.05, 0.7},  {0.4, 0.85}, {0.8, 0.75}, {1.1, 0.45},
                               {1.25, 0.35}, {1.45, 0.55}, {1.75, 0.6}, {2.0, 0.45}, {2.1, 0.9},
                               {2.15, 0.9},  {2.18, 0.42}, {2.6, 0.38}};
  const int rings = int(sizeof profile / sizeof profile[0]), seg = 12;
  const double kTwoPi = 6.283185307179586;
  auto vertex = [&](int k, int m) { return k * seg + (m % seg); };
  std::fprintf(out,
               "##RenderMan RIB\n"
               "# Benchmark: a toy figure of revolution (body, head, hat with a creased brim) as\n"
               "# a Catmull-Clark SubdivisionMesh: quads, 12-gon caps, semi-sharp and sharp crease loops,\n"
               "# facevarying st with a seam where the revolution closes (generated: make_bench_rib figurine).\n"
               "# Render from the repository root (the shader path is relative).\n"
               "version 3.04\n"
               "Option \"searchpath\" \"shader\" [\"scenes/bench/shaders:shaders:&\"]\n"
               "Format 640 480 1\nPixelSamples 4 4\nShadingRate 1\n"
               "Projection \"perspective\" \"fov\" [35]\n"
               "Translate 0 -1.3 6.5\nRotate -12 1 0 0\nRotate 20 0 1 0\nWorldBegin\n"
               "  LightSource \"ambientlight\" 1 \"intensity\" [0.15]\n"
               "  LightSource \"distantlight\" 2 \"intensity\" [0.9] \"from\" [-2 3 -4] \"to\" [0 0 0]\n"
               "  LightSource \"pointlight\" 3 \"intensity\" [12] \"from\" [3 2 -3]\n"
               "  Surface \"figurine\"\n  SubdivisionMesh \"catmull-clark\" [");
  const int quads = (rings - 1) * seg;
  for (int f = 0; f < quads; ++f) std::fputs("4 ", out);
  std::fprintf(out, "%d %d]\n  [", seg, seg);
  std::string st;  // facevarying: s, t per face-vertex
  auto addST = [&](double s, double t) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.5f %.5f ", s, t);
    st += buf;
  };
  for (int k = 0; k + 1 < rings; ++k) {
    for (int m = 0; m < seg; ++m) {
      std::fprintf(out, "%d %d %d %d ", vertex(k, m), vertex(k + 1, m), vertex(k + 1, m + 1), vertex(k, m + 1));
      const double s0 = double(m) / seg, s1 = double(m + 1) / seg;
      const double t0 = double(k) / (rings - 1), t1 = double(k + 1) / (rings - 1);
      addST(s0, t0);
      addST(s0, t1);
      addST(s1, t1);
      addST(s1, t0);
    }
    std::fputs("\n", out);
  }
  // The caps run round their rings opposite to the side faces next to them
  // (which go backwards round the bottom ring and forwards round the top),
  // so that every edge is used once in each direction.
  for (int m = 0; m < seg; ++m) {
    std::fprintf(out, "%d ", vertex(0, m));
    const double a = kTwoPi * double(m) / seg;
    addST(0.5 + 0.5 * std::cos(a), 0.5 + 0.5 * std::sin(a));
  }
  for (int m = 0; m < seg; ++m) {
    std::fprintf(out, "%d ", vertex(rings - 1, seg - m));
    const double a = kTwoPi * double(seg - m) / seg;
    addST(0.5 + 0.5 * std::cos(a), 0.5 + 0.5 * std::sin(a));
  }
  // Crease loops (closed: the first vertex again at the end): the brim's
  // rings (sharpness 3) and the hat's top edge (10, infinitely sharp).
  std::fprintf(out,
               "]\n  [\"crease\" \"crease\" \"crease\" \"interpolateboundary\" \"facevaryinginterpolateboundary\"]\n"
               "  [%d 1 %d 1 %d 1 0 0 1 0]\n  [",
               seg + 1, seg + 1, seg + 1);
  for (int k : {9, 10, rings - 1})
    for (int m = 0; m <= seg; ++m) std::fprintf(out, "%d ", vertex(k, m));
  std::fprintf(out, "1]\n  [3 3 10]\n  \"P\" [");
  for (int k = 0; k < rings; ++k) {
    for (int m = 0; m < seg; ++m) {
      const double a = kTwoPi * double(m) / seg;
      std::fprintf(out, "%.5f %.5f %.5f ", profile[k][1] * std::cos(a), profile[k][0], profile[k][1] * std::sin(a));
    }
    std::fputs("\n", out);
  }
  std::fprintf(out, "]\n  \"facevarying float[2] st\" [%s]\nWorldEnd\n", st.c_str());
  return std::ferror(out) == 0;
}

namespace {

// A hash of (i, salt) in [0, 1).
double Unit(long i, std::uint32_t salt) {
  return (hider::HashU32(std::uint32_t(i) * 2654435761u + salt) >> 8) / double(1u << 24);
}

}  // namespace

bool WriteHairRib(long count, std::FILE* out) {
  if (count < 1) return false;
  char comment[160];
  std::snprintf(comment, sizeof comment, "Benchmark: %ld hairs, cubic Curves on a head (generated).", count);
  // At z = 12 and fov 40 a pixel is about 0.018 units: widths 0.3 to 0.08 pixel.
  WriteHeader(out, comment, "Projection \"perspective\" \"fov\" [40]\nTranslate 0 -1 12\n");
  std::fprintf(out, "  Surface \"plastic\" \"Ks\" [0.6] \"roughness\" [0.05]\n");
  std::fprintf(out, "  AttributeBegin Color [0.35 0.2 0.1] Sphere 2.9 -2.9 2.9 360 AttributeEnd\n");
  std::fprintf(out, "  Curves \"cubic\" [");
  for (long i = 0; i < count; ++i) std::fputs(i % 64 == 63 ? "4\n" : "4 ", out);
  std::fprintf(out, "] \"nonperiodic\"\n  \"P\" [");
  for (long i = 0; i < count; ++i) {
    // Root direction over the upper half sphere, uniform in area.
    const double z = Unit(i, 1), phi = 2.0 * 3.14159265358979 * Unit(i, 2);
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double dx = r * std::cos(phi), dy = z, dz = r * std::sin(phi);
    const double len = 1.2 + 0.8 * Unit(i, 3);
    double p[4][3];
    for (int k = 0; k < 4; ++k) {
      const double t = k / 3.0, reach = 2.95 + len * t;
      p[k][0] = dx * reach;
      p[k][1] = dy * reach - 1.1 * len * t * t;  // droops under gravity
      p[k][2] = dz * reach;
    }
    for (int k = 0; k < 4; ++k) std::fprintf(out, "%.4f %.4f %.4f ", p[k][0], p[k][1], p[k][2]);
    std::fputc('\n', out);
  }
  std::fprintf(out, "]\n  \"width\" [");
  for (long i = 0; i < count; ++i) std::fputs("0.0055 0.0014\n", out);
  std::fprintf(out, "]\n  \"uniform color Cs\" [");
  for (long i = 0; i < count; ++i) {
    const double shade = 0.6 + 0.4 * Unit(i, 4);
    std::fprintf(out, "%.3f %.3f %.3f\n", 0.55 * shade, 0.35 * shade, 0.15 * shade);
  }
  std::fprintf(out, "]\nWorldEnd\n");
  return std::ferror(out) == 0;
}

bool WritePointsRib(long count, std::FILE* out) {
  if (count < 1) return false;
  char comment[160];
  std::snprintf(comment, sizeof comment, "Benchmark: %ld particles in a cloud, one Points (generated).", count);
  WriteHeader(out, comment, "Projection \"perspective\" \"fov\" [40]\nTranslate 0 0 12\n");
  std::fprintf(out, "  Surface \"plastic\" \"Ks\" [0.3] \"roughness\" [0.2]\n");
  std::fprintf(out, "  Points \"P\" [");
  for (long i = 0; i < count; ++i) {
    // A ball of radius 4, denser towards its centre, swirled.
    const double z = 2.0 * Unit(i, 11) - 1.0, phi = 2.0 * 3.14159265358979 * Unit(i, 12);
    const double rr = 4.0 * std::cbrt(Unit(i, 13)) * (0.6 + 0.4 * Unit(i, 14));
    const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double x = rr * s * std::cos(phi), y = rr * z, w = rr * s * std::sin(phi);
    std::fprintf(out, "%.4f %.4f %.4f\n", x + 0.3 * std::sin(2.0 * y), y, w);
  }
  std::fprintf(out, "]\n  \"constantwidth\" [0.014]\n  \"varying color Cs\" [");
  for (long i = 0; i < count; ++i)
    std::fprintf(out, "%.3f %.3f %.3f\n", 0.3 + 0.7 * Unit(i, 15), 0.3 + 0.5 * Unit(i, 16), 0.8);
  std::fprintf(out, "]\nWorldEnd\n");
  return std::ferror(out) == 0;
}

}  // namespace speedbench

namespace speedbench {
namespace {

// The unit circle as a rational quadratic NURBS: 9 points (x, y, w).
struct WeightedPoint {
  double x, y, w;
};
const WeightedPoint kUnitCircle[9] = {{1, 0, 1},  {1, 1, M_SQRT1_2},   {0, 1, 1},  {-1, 1, M_SQRT1_2}, {-1, 0, 1},
                                      {-1, -1, M_SQRT1_2}, {0, -1, 1}, {1, -1, M_SQRT1_2}, {1, 0, 1}};
const char* kCircleKnots = "[0 0 0 0.25 0.25 0.5 0.5 0.75 0.75 1 1 1]";

// One TrimCurve of circular loops (cx, cy, r) in parameter space.
void WriteCircleTrims(std::FILE* out, const std::vector<std::array<double, 3>>& circles) {
  std::string loops, orders, knots, mins, maxs, ns, us, vs, ws;
  for (const auto& c : circles) {
    loops += "1 ";
    orders += "3 ";
    knots += std::string(kCircleKnots).substr(1, std::string(kCircleKnots).size() - 2) + " ";
    mins += "0 ";
    maxs += "1 ";
    ns += "9 ";
    char buf[96];
    for (const WeightedPoint& p : kUnitCircle) {
      std::snprintf(buf, sizeof buf, "%.6f ", p.w * (c[0] + c[2] * p.x));
      us += buf;
      std::snprintf(buf, sizeof buf, "%.6f ", p.w * (c[1] + c[2] * p.y));
      vs += buf;
      std::snprintf(buf, sizeof buf, "%.6f ", p.w);
      ws += buf;
    }
  }
  std::fprintf(out, "    TrimCurve [%s] [%s] [%s] [%s] [%s] [%s] [%s] [%s] [%s]\n", loops.c_str(), orders.c_str(),
               knots.c_str(), mins.c_str(), maxs.c_str(), ns.c_str(), us.c_str(), vs.c_str(), ws.c_str());
}

// The standard 9 x 5 rational NURBS sphere of radius r.
void WriteNurbsSphere(std::FILE* out, double r) {
  const WeightedPoint profile[5] = {{0, -1, 1}, {1, -1, M_SQRT1_2}, {1, 0, 1}, {1, 1, M_SQRT1_2}, {0, 1, 1}};
  std::fprintf(out, "    NuPatch 9 3 %s 0 1 5 3 [0 0 0 0.5 0.5 1 1 1] 0 1 \"Pw\" [", kCircleKnots);
  for (const WeightedPoint& p : profile)
    for (const WeightedPoint& c : kUnitCircle) {
      const double w = c.w * p.w;
      std::fprintf(out, "%.6f %.6f %.6f %.6f ", w * r * p.x * c.x, w * r * p.x * c.y, w * r * p.y, w);
    }
  std::fprintf(out, "]\n");
}

// A rolling bicubic NURBS sheet over [-s, s]^2: 7 x 7 points, non-uniform
// knots with a double knot in v; parameters [0, 1]^2.
void WriteNurbsSheet(std::FILE* out, double s, double phase) {
  const int n = 7;
  std::fprintf(out,
               "    NuPatch 7 4 [0 0 0 0 0.3 0.55 0.8 1 1 1 1] 0 1 7 4 [0 0 0 0 0.4 0.4 0.7 1 1 1 1] 0 1 \"P\" [");
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = -s + 2 * s * i / (n - 1), y = -s + 2 * s * j / (n - 1);
      const double z = 0.35 * s * std::sin(1.3 * i + phase) * std::cos(0.9 * j - phase);
      std::fprintf(out, "%.5f %.5f %.5f ", x, y, z);
    }
  std::fprintf(out, "]\n");
}

}  // namespace

bool WriteNurbsRib(std::FILE* out) {
  WriteHeader(out, "Benchmark: trimmed NURBS: rational spheres with holes and bicubic sheets with circular holes "
                   "(generated by make_bench_rib nurbs).",
              "Projection \"perspective\" \"fov\" [40]\nTranslate 0 0 12\n");
  std::fprintf(out, "  Surface \"plastic\" \"Ks\" [0.4] \"roughness\" [0.15]\n  Attribute \"trimcurve\" \"sense\" [\"outside\"]\n");
  // Top row: three spheres, each with round holes (in u, v: around and up).
  for (int k = 0; k < 3; ++k) {
    std::fprintf(out, "  AttributeBegin\n    Color [%.2f %.2f %.2f]\n    Translate %.2f 2.1 0\n    Rotate 90 1 0 0\n    Rotate %d 0 0 1\n",
                 0.8 - 0.2 * k, 0.4 + 0.2 * k, 0.3, -3.8 + 3.8 * k, -90 + 30 * k);
    std::vector<std::array<double, 3>> holes;
    for (int h = 0; h < 4 + 2 * k; ++h) holes.push_back({(h + 0.5) / (4 + 2 * k), 0.5, 0.35 / (4 + 2 * k)});
    holes.push_back({0.5, 0.82, 0.07});
    WriteCircleTrims(out, holes);
    WriteNurbsSphere(out, 1.5);
    std::fprintf(out, "  AttributeEnd\n");
  }
  // Bottom row: three bicubic sheets with a lattice of holes.
  for (int k = 0; k < 3; ++k) {
    std::fprintf(out, "  AttributeBegin\n    Color [0.35 %.2f %.2f]\n    Translate %.2f -2.1 0\n    Rotate -35 1 0 0\n",
                 0.5 + 0.15 * k, 0.8 - 0.2 * k, -3.8 + 3.8 * k);
    std::vector<std::array<double, 3>> holes;
    const int side = 2 + k;
    for (int j = 0; j < side; ++j)
      for (int i = 0; i < side; ++i) holes.push_back({(i + 0.5) / side, (j + 0.5) / side, 0.3 / side});
    WriteCircleTrims(out, holes);
    WriteNurbsSheet(out, 1.6, 0.7 * k);
    std::fprintf(out, "  AttributeEnd\n");
  }
  std::fprintf(out, "WorldEnd\n");
  return std::ferror(out) == 0;
}

}  // namespace speedbench
