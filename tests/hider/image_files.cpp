#include "tests/hider/image_files.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>

namespace hidertest {

namespace fs = std::filesystem;

ScopedDir::ScopedDir(const std::string& name)
    : path(fs::temp_directory_path() / ("hider_test_" + name + "_" + std::to_string(::getpid()))) {
  fs::remove_all(path);
  fs::create_directories(path);
}

ScopedDir::~ScopedDir() {
  std::error_code ec;
  fs::remove_all(path, ec);
}

std::vector<std::string> Entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

int ReadImage::Channel(const std::string& name) const {
  for (int c = 0; c < spec.nchannels; ++c)
    if (spec.channelnames[std::size_t(c)] == name) return c;
  return -1;
}

float ReadImage::At(int x, int y, const std::string& name) const {
  const int c = Channel(name);
  EXPECT_GE(c, 0) << name;
  if (c < 0 || x < spec.x || y < spec.y || x >= spec.x + spec.width || y >= spec.y + spec.height)
    return -1e30f;
  return pixels[(std::size_t(y - spec.y) * std::size_t(spec.width) + std::size_t(x - spec.x)) *
                    std::size_t(spec.nchannels) +
                std::size_t(c)];
}

ReadImage Read(const std::string& path) {
  ReadImage r;
  auto in = OIIO::ImageInput::open(path);
  EXPECT_TRUE(in) << path << ": " << OIIO::geterror();
  if (!in) return r;
  r.spec = in->spec();
  r.pixels.resize(std::size_t(r.spec.width) * std::size_t(r.spec.height) *
                  std::size_t(r.spec.nchannels));
  EXPECT_TRUE(in->read_image(0, 0, 0, r.spec.nchannels, OIIO::TypeDesc::FLOAT, r.pixels.data()));
  in->close();
  return r;
}

}  // namespace hidertest
