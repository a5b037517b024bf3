#include "tools/merge/merge.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <memory>

#include "hider/display.h"

namespace reyesmerge {
namespace {

struct Tile {
  std::string path;
  OIIO::ImageSpec spec;
  std::vector<unsigned char> pixels;  // native channel formats, rows top down
  std::string format;                 // the file format, as OpenImageIO names it
};

std::string Rect(const OIIO::ImageSpec& s) {
  return std::to_string(s.width) + "x" + std::to_string(s.height) + "+" + std::to_string(s.x) + "+" +
         std::to_string(s.y);
}

bool ReadTile(const std::string& path, Tile* tile, std::string* error) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    *error = "tile " + path + " does not exist";
    return false;
  }
  std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path);
  if (!in) {
    *error = "tile " + path + ": cannot read it: " + OIIO::geterror();
    return false;
  }
  tile->path = path;
  tile->spec = in->spec();
  tile->format = in->format_name();
  const OIIO::ImageSpec& s = tile->spec;
  if (s.deep || s.depth != 1 || in->seek_subimage(1, 0)) {
    *error = "tile " + path + ": not a flat 2D image of one part (deep, volume or several subimages)";
    return false;
  }
  if (!in->seek_subimage(0, 0) || s.width <= 0 || s.height <= 0 || s.nchannels <= 0) {
    *error = "tile " + path + ": an empty image";
    return false;
  }
  tile->pixels.resize(s.image_bytes(true));
  if (!in->read_image(0, 0, 0, s.nchannels, OIIO::TypeUnknown, tile->pixels.data())) {
    *error = "tile " + path + ": cannot read its pixels: " + in->geterror();
    return false;
  }
  return true;
}

// The first way b differs from the first tile a, or "".
std::string Mismatch(const OIIO::ImageSpec& a, const OIIO::ImageSpec& b) {
  if (a.full_x != b.full_x || a.full_y != b.full_y || a.full_width != b.full_width || a.full_height != b.full_height)
    return "another display window";
  if (a.channelnames != b.channelnames) return "other channels";
  if (a.format != b.format || a.channelformats != b.channelformats) return "other channel formats";
  return "";
}

// The matrices a depth map carries (hider/display.h) must agree too.
bool SameMatrices(const OIIO::ImageSpec& a, const OIIO::ImageSpec& b) {
  for (const char* name : {"worldtocamera", "worldtoscreen"}) {
    const OIIO::ParamValue* pa = a.find_attribute(name);
    const OIIO::ParamValue* pb = b.find_attribute(name);
    if (!pa != !pb) return false;
    if (pa && (pa->type() != pb->type() || pa->get_string() != pb->get_string())) return false;
  }
  return true;
}

bool Overlap(const OIIO::ImageSpec& a, const OIIO::ImageSpec& b) {
  return a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
}

}  // namespace

bool MergeTiles(const std::vector<std::string>& tiles, const std::string& output, std::string* error) {
  if (tiles.empty()) {
    *error = "no tiles to merge";
    return false;
  }
  std::vector<Tile> read(tiles.size());
  for (size_t k = 0; k < tiles.size(); ++k) {
    if (!ReadTile(tiles[k], &read[k], error)) return false;
    if (k == 0) continue;
    std::string why = Mismatch(read[0].spec, read[k].spec);
    if (why.empty() && read[k].format != read[0].format) why = "another file format";
    if (why.empty() && !SameMatrices(read[0].spec, read[k].spec)) why = "another camera (depth map matrices)";
    if (!why.empty()) {
      *error = "tile " + tiles[k] + " is not a crop of the same image as " + tiles[0] + ": " + why;
      return false;
    }
  }
  // The tiles must cover their bounding rectangle exactly once: no two
  // overlap and their areas add up to its area.
  int x0 = read[0].spec.x, y0 = read[0].spec.y, x1 = x0 + read[0].spec.width, y1 = y0 + read[0].spec.height;
  long long area = 0;
  for (size_t k = 0; k < read.size(); ++k) {
    const OIIO::ImageSpec& s = read[k].spec;
    x0 = std::min(x0, s.x);
    y0 = std::min(y0, s.y);
    x1 = std::max(x1, s.x + s.width);
    y1 = std::max(y1, s.y + s.height);
    area += (long long)s.width * s.height;
    for (size_t j = 0; j < k; ++j)
      if (Overlap(read[j].spec, s)) {
        *error = "tiles " + tiles[j] + " (" + Rect(read[j].spec) + ") and " + tiles[k] + " (" + Rect(s) +
                 ") overlap; a format that stores no image origin (PNG) cannot hold a tile";
        return false;
      }
  }
  if (area != (long long)(x1 - x0) * (y1 - y0)) {
    *error = "the tiles leave pixels of " + std::to_string(x1 - x0) + "x" + std::to_string(y1 - y0) + "+" +
             std::to_string(x0) + "+" + std::to_string(y0) + " uncovered: a tile is missing";
    return false;
  }

  OIIO::ImageSpec spec = read[0].spec;
  spec.x = x0;
  spec.y = y0;
  spec.width = x1 - x0;
  spec.height = y1 - y0;
  const size_t pixelBytes = spec.pixel_bytes(true);
  std::vector<unsigned char> image(size_t(spec.width) * size_t(spec.height) * pixelBytes);
  for (const Tile& t : read) {
    const size_t row = size_t(t.spec.width) * pixelBytes;
    for (int y = 0; y < t.spec.height; ++y)
      std::memcpy(&image[(size_t(t.spec.y - y0 + y) * size_t(spec.width) + size_t(t.spec.x - x0)) * pixelBytes],
                  &t.pixels[size_t(y) * row], row);
  }

  // The tiles' own format, whatever the name says (a depth map "NAME.z" is
  // TIFF, as the renderer wrote it).
  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(read[0].format);
  if (!out) {
    *error = output + ": cannot write " + read[0].format + ": " + OIIO::geterror();
    return false;
  }
  const std::string temp = hider::TemporaryPathFor(output);
  bool ok = out->open(temp, spec) && out->write_image(OIIO::TypeUnknown, image.data());
  ok = out->close() && ok;
  if (!ok) {
    *error = output + ": cannot write it: " + out->geterror();
    std::filesystem::remove(temp);
    return false;
  }
  std::error_code ec;
  std::filesystem::rename(temp, output, ec);
  if (ec) {
    *error = "cannot rename " + temp + " to " + output + ": " + ec.message();
    std::filesystem::remove(temp, ec);
    return false;
  }
  return true;
}

}  // namespace reyesmerge
