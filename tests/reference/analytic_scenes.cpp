// The analytic scenes: what each RIB renders, written in closed form.
//
// Every scene uses an orthographic camera with ScreenWindow 0 W -H 0, so a
// camera-space point (x, y, z) lands on raster (x, -y): the closed forms
// below work in raster coordinates directly.

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tests/reference/analytic_reference.h"

namespace reference {
namespace {

std::string Camera(int w, int h) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "Format %d %d 1\nProjection \"orthographic\"\nScreenWindow 0 %d %d 0\n", w, h, w,
                -h);
  return buf;
}

// Distance from (cx, cy) to the nearest and farthest points of a rectangle.
void RectDistances(double cx, double cy, double x0, double y0, double x1, double y1, double* nearest,
                   double* farthest) {
  const double nx = std::clamp(cx, x0, x1) - cx, ny = std::clamp(cy, y0, y1) - cy;
  const double fx = std::max(std::abs(x0 - cx), std::abs(x1 - cx));
  const double fy = std::max(std::abs(y0 - cy), std::abs(y1 - cy));
  *nearest = std::hypot(nx, ny);
  *farthest = std::hypot(fx, fy);
}

void Widen(const Rgba& v, Rgba* lo, Rgba* hi) {
  for (int c = 0; c < 4; ++c) {
    (*lo)[c] = std::min((*lo)[c], v[c]);
    (*hi)[c] = std::max((*hi)[c], v[c]);
  }
}

constexpr Rgba kEmpty{0, 0, 0, 0};
constexpr Rgba kLoStart{1e300, 1e300, 1e300, 1e300};
constexpr Rgba kHiStart{-1e300, -1e300, -1e300, -1e300};

// A disk of constant colour.
class DiskImage : public AnalyticImage {
 public:
  DiskImage(double cx, double cy, double radius, double grey) : cx_(cx), cy_(cy), r_(radius), grey_(grey) {}
  Rgba At(double x, double y) const override {
    return std::hypot(x - cx_, y - cy_) < r_ ? Rgba{grey_, grey_, grey_, 1} : kEmpty;
  }
  void Range(double x0, double y0, double x1, double y1, Rgba* lo, Rgba* hi) const override {
    double nearest, farthest;
    RectDistances(cx_, cy_, x0, y0, x1, y1, &nearest, &farthest);
    *lo = kLoStart;
    *hi = kHiStart;
    if (nearest < r_) Widen({grey_, grey_, grey_, 1}, lo, hi);
    if (farthest >= r_) Widen(kEmpty, lo, hi);
  }
  bool Edge(double x0, double y0, double x1, double y1) const override {
    double nearest, farthest;
    RectDistances(cx_, cy_, x0, y0, x1, y1, &nearest, &farthest);
    return nearest <= r_ && farthest >= r_;
  }

 private:
  double cx_, cy_, r_, grey_;
};

// Axis-aligned squares of constant colour and opacity, composited front to back.
struct Layer {
  double x0, y0, x1, y1;  // raster
  double rgb[3];
  double opacity;
  double depth;           // camera z
};

class LayersImage : public AnalyticImage {
 public:
  explicit LayersImage(std::vector<Layer> frontToBack) : layers_(std::move(frontToBack)) {}
  Rgba At(double x, double y) const override {
    std::vector<bool> in(layers_.size());
    for (std::size_t i = 0; i < layers_.size(); ++i) {
      const Layer& l = layers_[i];
      in[i] = x >= l.x0 && x < l.x1 && y >= l.y0 && y < l.y1;
    }
    return Composite(in);
  }
  void Range(double x0, double y0, double x1, double y1, Rgba* lo, Rgba* hi) const override {
    std::vector<bool> in(layers_.size());
    std::vector<std::size_t> partial;
    for (std::size_t i = 0; i < layers_.size(); ++i) {
      const Layer& l = layers_[i];
      const bool overlaps = x1 > l.x0 && x0 < l.x1 && y1 > l.y0 && y0 < l.y1;
      const bool inside = x0 >= l.x0 && x1 < l.x1 && y0 >= l.y0 && y1 < l.y1;
      in[i] = inside;
      if (overlaps && !inside) partial.push_back(i);
    }
    *lo = kLoStart;
    *hi = kHiStart;
    for (std::size_t mask = 0; mask < (std::size_t(1) << partial.size()); ++mask) {
      for (std::size_t k = 0; k < partial.size(); ++k) in[partial[k]] = (mask >> k) & 1;
      Widen(Composite(in), lo, hi);
    }
  }
  bool Edge(double x0, double y0, double x1, double y1) const override {
    for (const Layer& l : layers_) {
      const bool overlaps = x1 >= l.x0 && x0 <= l.x1 && y1 >= l.y0 && y0 <= l.y1;
      const bool inside = x0 > l.x0 && x1 < l.x1 && y0 > l.y0 && y1 < l.y1;
      if (overlaps && !inside) return true;
    }
    return false;
  }

 private:
  Rgba Composite(const std::vector<bool>& in) const {
    Rgba out = kEmpty;
    double through = 1.0;  // transmission of the layers in front
    for (std::size_t i = 0; i < layers_.size(); ++i) {
      if (!in[i]) continue;
      const Layer& l = layers_[i];
      for (int c = 0; c < 3; ++c) out[c] += through * l.opacity * l.rgb[c];
      out[3] += through * l.opacity;
      through *= 1.0 - l.opacity;
    }
    return out;
  }
  std::vector<Layer> layers_;
};

// A matte sphere seen orthographically: Cs (Ka ambient + Kd light max(0, N.D)).
class MatteSphereImage : public AnalyticImage {
 public:
  MatteSphereImage(double cx, double cy, double radius, const double rgb[3], double ambient, double light,
                   const double toLight[3])
      : cx_(cx), cy_(cy), r_(radius), ambient_(ambient), light_(light) {
    const double len = std::sqrt(toLight[0] * toLight[0] + toLight[1] * toLight[1] + toLight[2] * toLight[2]);
    for (int c = 0; c < 3; ++c) {
      rgb_[c] = rgb[c];
      d_[c] = toLight[c] / len;
    }
  }
  Rgba At(double x, double y) const override {
    if (std::hypot(x - cx_, y - cy_) >= r_) return kEmpty;
    return Shade(x, y);
  }
  void Range(double x0, double y0, double x1, double y1, Rgba* lo, Rgba* hi) const override {
    double nearest, farthest;
    RectDistances(cx_, cy_, x0, y0, x1, y1, &nearest, &farthest);
    *lo = kLoStart;
    *hi = kHiStart;
    if (farthest >= r_) Widen(kEmpty, lo, hi);
    if (nearest >= r_) return;
    // N.D is linear in N: over the part of the disk in the rectangle its
    // extremes lie on the rectangle's edges, on the rim, or at N = D.
    auto visit = [&](double x, double y) {
      const double dx = x - cx_, dy = y - cy_, r = std::hypot(dx, dy);
      if (r >= r_) {  // clamp to just inside the rim
        const double s = r_ * (1 - 1e-12) / r;
        x = cx_ + dx * s;
        y = cy_ + dy * s;
      }
      Widen(Shade(x, y), lo, hi);
    };
    constexpr int kSteps = 24;
    for (int i = 0; i <= kSteps; ++i) {
      const double t = double(i) / kSteps;
      visit(x0 + t * (x1 - x0), y0);
      visit(x0 + t * (x1 - x0), y1);
      visit(x0, y0 + t * (y1 - y0));
      visit(x1, y0 + t * (y1 - y0));
    }
    // Rim points inside the rectangle.
    for (int i = 0; i < 720 && farthest >= r_; ++i) {
      const double a = 2 * M_PI * i / 720;
      const double x = cx_ + r_ * std::cos(a), y = cy_ + r_ * std::sin(a);
      if (x >= x0 && x <= x1 && y >= y0 && y <= y1) visit(x, y);
    }
    // The brightest point, where N = D (raster y runs against camera y).
    const double bx = cx_ + r_ * d_[0], by = cy_ - r_ * d_[1];
    if (d_[2] < 0 && bx >= x0 && bx <= x1 && by >= y0 && by <= y1) visit(bx, by);
  }
  bool Edge(double x0, double y0, double x1, double y1) const override {
    double nearest, farthest;
    RectDistances(cx_, cy_, x0, y0, x1, y1, &nearest, &farthest);
    return nearest <= r_ && farthest >= r_;
  }

 private:
  Rgba Shade(double x, double y) const {
    const double nx = (x - cx_) / r_, ny = -(y - cy_) / r_;  // camera-space normal, facing the camera
    const double nz = -std::sqrt(std::max(0.0, 1 - nx * nx - ny * ny));
    const double ndotl = std::max(0.0, nx * d_[0] + ny * d_[1] + nz * d_[2]);
    const double s = ambient_ + light_ * ndotl;
    return {rgb_[0] * s, rgb_[1] * s, rgb_[2] * s, 1};
  }
  double cx_, cy_, r_, rgb_[3], ambient_, light_, d_[3];
};

std::string LayerRib(const Layer& l, bool polygon) {
  char buf[512];
  const double z = l.depth;
  if (polygon)
    std::snprintf(buf, sizeof buf,
                  "AttributeBegin\n  Color [%g %g %g]\n  Opacity [%g %g %g]\n"
                  "  Polygon \"P\" [%.6g %.6g %g  %.6g %.6g %g  %.6g %.6g %g  %.6g %.6g %g]\nAttributeEnd\n",
                  l.rgb[0], l.rgb[1], l.rgb[2], l.opacity, l.opacity, l.opacity, l.x0, -l.y0, z, l.x1, -l.y0, z, l.x1,
                  -l.y1, z, l.x0, -l.y1, z);
  else
    std::snprintf(buf, sizeof buf,
                  "AttributeBegin\n  Color [%g %g %g]\n  Opacity [%g %g %g]\n"
                  "  Patch \"bilinear\" \"P\" [%.6g %.6g %g  %.6g %.6g %g  %.6g %.6g %g  %.6g %.6g %g]\nAttributeEnd\n",
                  l.rgb[0], l.rgb[1], l.rgb[2], l.opacity, l.opacity, l.opacity, l.x0, -l.y0, z, l.x1, -l.y0, z, l.x0,
                  -l.y1, z, l.x1, -l.y1, z);
  return buf;
}

}  // namespace

std::vector<AnalyticScene> AnalyticScenes(int variant) {
  std::vector<AnalyticScene> scenes;
  const int w = 64, h = 64;
  {
    // A disk of radius 21.3 pixels off the pixel grid.
    AnalyticScene s;
    s.name = "disk";
    s.description = "a constant disk of radius 21.3 px (area 1425.3 px^2)";
    const double cx = 31.7, cy = 30.4, r = 21.3, grey = 0.8;
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "WorldBegin\nSurface \"constant\"\nColor [%g %g %g]\nTranslate %g %g 10\nDisk 0 %g 360\nWorldEnd\n",
                  grey, grey, grey, cx, -cy, variant ? r + 0.3 : r);
    s.rib = Camera(w, h) + buf;
    s.image = std::make_shared<DiskImage>(cx, cy, r, grey);
    s.dilation = 0.05;  // chords of micropolygons a pixel long: sagitta 1/(8 r) < 0.01 px
    scenes.push_back(s);
  }
  {
    // Opaque squares of known area, one thinner than a pixel, box-filtered so
    // that the summed alpha is their area.
    AnalyticScene s;
    s.name = "squares";
    s.description = "opaque constant squares and a 0.7 px wide strip, box filter 1x1";
    const double shift = variant ? 0.3 : 0.0;
    std::vector<Layer> layers = {
        {5.3, 6.1, 20.8, 19.4, {1, 0.5, 0.25}, 1, 10},
        {30.25, 4.5, 58.75, 12.0, {0.25, 1, 0.5}, 1, 10},
        {10.2, 30.0, 10.9, 58.0, {1, 1, 1}, 1, 10},
        {35.7, 30.4, 55.3, 50.1, {0.5, 0.25, 1}, 1, 10},
    };
    std::string world = "WorldBegin\nSurface \"constant\"\n";
    for (Layer l : layers) {
      l.x0 += shift;
      l.x1 += shift;
      world += LayerRib(l, true);
    }
    s.rib = Camera(w, h) + world + "WorldEnd\n";
    s.image = std::make_shared<LayersImage>(layers);
    s.filter.kind = Filter::Box;
    s.filter.width = 1.0;
    s.dilation = 0.01;
    scenes.push_back(s);
  }
  {
    // Three semi-transparent squares over an opaque one, given in the RIB out
    // of depth order.
    AnalyticScene s;
    s.name = "composite";
    s.description = "semi-transparent constant squares (opacity 0.5, 0.4, 0.7) over an opaque one";
    std::vector<Layer> frontToBack = {
        {10.0, 10.0, 40.0, 40.0, {1, 0, 0}, 0.5, 5},
        {24.5, 18.3, 54.5, 48.3, {0, 1, 0}, 0.4, 10},
        {16.2, 28.7, 46.2, 58.7, {0, 0, 1}, 0.7, 15},
        {4.0, 4.0, 60.0, 60.0, {0.6, 0.6, 0.6}, 1.0, 20},
    };
    std::vector<Layer> ribLayers = frontToBack;
    if (variant) ribLayers[0].opacity += 0.05;
    std::string world = "WorldBegin\nSurface \"constant\"\n";
    for (int i : {1, 3, 0, 2}) world += LayerRib(ribLayers[i], false);
    s.rib = Camera(w, h) + world + "WorldEnd\n";
    s.image = std::make_shared<LayersImage>(frontToBack);
    s.dilation = 0.01;
    scenes.push_back(s);
  }
  {
    // A matte sphere under an ambient and a distant light.
    AnalyticScene s;
    s.name = "matte_sphere";
    s.description = "a matte sphere of radius 24 px, ambient 0.2 and a distant light 0.8 from (-1, 1, -2)";
    const double rgb[3] = {0.9, 0.7, 0.5}, toLight[3] = {-1, 1, -2};
    const double cx = 32.3, cy = 31.6, r = 24.0;
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "WorldBegin\nLightSource \"ambientlight\" 1 \"intensity\" [0.2]\n"
                  "LightSource \"distantlight\" 2 \"intensity\" [0.8] \"from\" [-1 1 -2] \"to\" [0 0 0]\n"
                  "Color [%g %g %g]\nSurface \"matte\" \"Kd\" [%g]\nTranslate %g %g 50\nSphere %g %g %g 360\n"
                  "WorldEnd\n",
                  rgb[0], rgb[1], rgb[2], variant ? 0.9 : 1.0, cx, -cy, r, -r, r);
    s.rib = Camera(w, h) + buf;
    s.image = std::make_shared<MatteSphereImage>(cx, cy, r, rgb, 0.2, 0.8, toLight);
    s.shadingRate = 0.25;
    // Shading is held at a micropolygon vertex: a sample can be up to a
    // micropolygon diagonal (sqrt(2) sqrt(ShadingRate), with slack) from it.
    s.dilation = 1.6 * std::sqrt(s.shadingRate);
    scenes.push_back(s);
  }
  return scenes;
}

std::string SceneRib(const AnalyticScene& scene, int pixelSamples, const std::string& imagePath) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "Display \"%s\" \"openexr\" \"rgba\" \"string type\" \"float\"\nPixelSamples %d %d\nShadingRate %g\n",
                imagePath.c_str(), pixelSamples, pixelSamples, scene.shadingRate);
  return std::string(buf) + scene.filter.Rib() + scene.rib;
}

}  // namespace reference
