#pragma once
// Helpers of the display tests: scratch directories and images read back
// through OpenImageIO.

#include <OpenImageIO/imageio.h>

#include <filesystem>
#include <string>
#include <vector>

namespace hidertest {

/// A fresh, empty directory for one test, removed afterwards.
struct ScopedDir {
  std::filesystem::path path;
  explicit ScopedDir(const std::string& name);
  ~ScopedDir();
};

/// The file names in dir, sorted.
std::vector<std::string> Entries(const std::filesystem::path& dir);

/// An image read back: its spec and the data window's pixels as floats.
struct ReadImage {
  OIIO::ImageSpec spec;
  std::vector<float> pixels;  ///< spec.nchannels per pixel, data window, rows top down
  /// Index of the channel called name, or -1.
  int Channel(const std::string& name) const;
  /// Channel `name` of pixel (x, y) in absolute pixel coordinates (a failure when absent).
  float At(int x, int y, const std::string& name) const;
};

/// Reads the first subimage of path (a test failure when it cannot).
ReadImage Read(const std::string& path);

}  // namespace hidertest
