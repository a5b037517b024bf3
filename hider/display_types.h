#pragma once
// The display types the drivers write (display_types.def), and the file
// display that stands in for a type this renderer does not have.

#include <optional>
#include <string>
#include <string_view>

namespace hider {

/// What a display driver writes.
enum class DisplayFormat { Exr, Tiff, Png, Framebuffer, DepthMap };

/// The format of a display type (lower case), or nothing for a type no
/// driver has.
inline std::optional<DisplayFormat> FindDisplayType(std::string_view type) {
  struct Row {
    std::string_view type;
    DisplayFormat format;
  };
  static constexpr Row kRows[] = {
#define DISPLAY_TYPE(type, format) {type, DisplayFormat::format},
#include "hider/display_types.def"
#undef DISPLAY_TYPE
  };
  for (const Row& row : kRows)
    if (row.type == type) return row.format;
  return std::nullopt;
}

/// A file display standing in for an unknown type.
struct FileDisplay {
  std::string type;        ///< a type of display_types.def
  std::string name;        ///< the file written
  std::string formatName;  ///< "OpenEXR", "TIFF", "PNG", for messages
};

/// The file display for `name` when its type is unknown: by the name's
/// extension (.exr OpenEXR, .tif/.tiff TIFF, .png PNG, any case), else
/// OpenEXR at NAME.exr.
inline FileDisplay FallbackFileDisplay(const std::string& name) {
  std::string lower = name;
  for (char& c : lower) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  auto endsWith = [&](std::string_view suffix) {
    return lower.size() > suffix.size() &&
           lower.compare(lower.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (endsWith(".exr")) return {"openexr", name, "OpenEXR"};
  if (endsWith(".tif") || endsWith(".tiff")) return {"tiff", name, "TIFF"};
  if (endsWith(".png")) return {"png", name, "PNG"};
  return {"openexr", name + ".exr", "OpenEXR"};
}

}  // namespace hider
