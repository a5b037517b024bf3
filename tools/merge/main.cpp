// reyes-merge: the tiles of a frame (reyes --crop, one file each) into the
// image one reyes process writes of the whole frame, bit for bit.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "tools/merge/merge.h"

int main(int argc, char** argv) {
  std::string output;
  std::vector<std::string> tiles;
  CLI::App app{
      "reyes-merge: merges the tiles of one frame (each rendered by reyes --crop) into one image, pixels "
      "unconverted, written through a temporary file."};
  app.add_option("-o,--output", output, "the merged image")->required();
  app.add_option("tiles", tiles, "the tile images (EXR or TIFF: formats that keep a tile's origin)")->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  std::string error;
  bool merged = false;
  try {
    merged = reyesmerge::MergeTiles(tiles, output, &error);
  } catch (const std::exception& e) {  // a header claiming more pixels than memory holds
    error = std::string("cannot hold the images: ") + e.what();
  }
  if (!merged) {
    std::fprintf(stderr, "reyes-merge: error: %s; %s not written\n", error.c_str(), output.c_str());
    return 1;
  }
  return 0;
}
