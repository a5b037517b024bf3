#pragma once
// Generated benchmark scenes, so no huge RIB file is committed.

#include <cstdio>
#include <string>

namespace bench {

/// `count` small matte spheres under a distant light, on a jittered lattice filling a 640x480 frame.
inline std::string ManySpheresRib(int count) {
  std::string rib =
      "Format 640 480 1\nPixelSamples 4 4\nShadingRate 1\nProjection \"perspective\" \"fov\" [40]\n"
      "Translate 0 0 20\nWorldBegin\nLightSource \"distantlight\" 1\nSurface \"matte\"\n";
  int side = 1;
  while (side * side < count) ++side;
  char line[256];
  for (int i = 0; i < count; ++i) {
    int ix = i % side, iy = i / side;
    unsigned h = static_cast<unsigned>(i) * 2654435761u;
    double jx = ((h >> 8) & 255) / 255.0 - 0.5, jy = ((h >> 16) & 255) / 255.0 - 0.5;
    double x = -9.6 + 19.2 * (ix + 0.5 + 0.3 * jx) / side;
    double y = -7.2 + 14.4 * (iy + 0.5 + 0.3 * jy) / side;
    std::snprintf(line, sizeof line,
                  "AttributeBegin Color [%.3f %.3f %.3f] Translate %.4f %.4f %.3f Sphere %.4f %.4f %.4f 360 AttributeEnd\n",
                  0.3 + 0.7 * ((h >> 4) & 15) / 15.0, 0.3 + 0.7 * ((h >> 12) & 15) / 15.0,
                  0.3 + 0.7 * ((h >> 20) & 15) / 15.0, x, y, (h >> 24) / 255.0, 0.06, -0.06, 0.06);
    rib += line;
  }
  rib += "WorldEnd\n";
  return rib;
}

/// One sphere filling the frame at a ShadingRate that makes ~`millions`
/// million micropolygons: far more than the buckets in flight hold.
inline std::string DenseSphereRib(double shadingRate) {
  char rib[512];
  std::snprintf(rib, sizeof rib,
                "Format 640 480 1\nPixelSamples 2 2\nShadingRate %g\nProjection \"perspective\" \"fov\" [40]\n"
                "WorldBegin\nSurface \"constant\"\nTranslate 0 0 3\nSphere 1 -1 1 360\nWorldEnd\n",
                shadingRate);
  return rib;
}

/// `frames` 640x480 frames stacked into one image 640 wide and 480 * frames
/// high, each holding a 4 x 3 lattice of spheres (orthographic, so every
/// frame projects alike): the micropolygons per bucket stay the same while the
/// scene grows with `frames`.
inline std::string SphereColumnRib(int frames, double shadingRate) {
  char line[256];
  std::snprintf(line, sizeof line,
                "Format 640 %d 1\nPixelSamples 2 2\nShadingRate %g\nProjection \"orthographic\"\n"
                "ScreenWindow -1.3333333 1.3333333 %d %d\nWorldBegin\nSurface \"constant\"\nTranslate 0 0 5\n",
                480 * frames, shadingRate, -frames, frames);
  std::string rib = line;
  for (int f = 0; f < frames; ++f) {
    const double centre = -frames + 1 + 2 * f;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 3; ++j) {
        std::snprintf(line, sizeof line, "AttributeBegin Translate %.4f %.4f 0 Sphere 0.3 -0.3 0.3 360 AttributeEnd\n",
                      -1.0 + i * 0.6667, centre - 0.6667 + j * 0.6667);
        rib += line;
      }
  }
  rib += "WorldEnd\n";
  return rib;
}

}  // namespace bench
