// Merging the tiles of a frame (each rendered with its own crop window, as
// a farm renders it) into the image one process would have written.
#pragma once

#include <string>
#include <vector>

namespace reyesmerge {

/// Reads `tiles` (crops of one image: the same display window, channels and
/// channel formats, data windows that cover a rectangle exactly once),
/// copies their pixels unconverted into one image of that rectangle with the
/// first tile's header, and writes it to `output` through a temporary file
/// in the same directory (renamed at the end, removed on failure). Returns
/// false with *error naming the tile or the file at fault; nothing then
/// exists under `output` that was not there before.
bool MergeTiles(const std::vector<std::string>& tiles, const std::string& output, std::string* error);

}  // namespace reyesmerge
