#pragma once
// Display drivers: where finished buckets go.
//
// Every driver writes to a temporary file in the destination directory and
// renames it to the final name only when Close succeeds, so an abandoned or
// failed render never leaves a half-written file under the final name.
//
// Drivers ("type" of RiDisplay; display_types.def is the list):
//   "openexr", "exr"  tiled OpenEXR (tile = bucket size, random tile order),
//                     each bucket written as it arrives; half by default,
//                     float with "string type" "float"; Z is always float.
//                     Data window = crop window, display window = the image.
//                     Close writes any tile never delivered (an interrupted
//                     render) as zeros, so the file is complete and valid.
//   "tiff", "file"    TIFF through libtiff, each 32-row strip written once
//                     all its pixels are in, the rest at Close; only the
//                     strips in flight are buffered (image_file.h says what
//                     the file holds).
//   "png"             PNG through libpng, buffered, written at Close.
//   "framebuffer"     a PNG at NAME.png (NAME if it ends in .png), and prints
//                     where it went.
//   "zfile", "shadow" a float TIFF of camera-space depth (Z only, whatever
//                     the mode; no surface: +infinity) holding the
//                     "worldtocamera" and "worldtoscreen" matrices of
//                     DisplaySpec, the input of MakeShadow.
// Integer outputs quantize colour and alpha with the "rgba" Quantize setting
// and a display holding only depth with the "z" one; one == 0 writes float.
//
// Modes: "rgb", "rgba", "rgbz", "rgbaz", "a", "z", "az", or an AOV name of
// FrameOptions::aovs, or a comma-separated list of these (one multi-channel
// file). Channel names: R G B A Z; an AOV "N" of type normal/point/vector
// gives N.x N.y N.z, of type color N.r N.g N.b, of type float just N.

#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "hider/frame.h"
#include "hider/quantize.h"

namespace hider {

/// One RiDisplay request, as the hider needs it.
struct DisplaySpec {
  std::string name;            ///< output file name
  std::string type = "openexr";  ///< driver
  std::string mode = "rgba";     ///< channels
  bool floatPixels = false;    ///< EXR: "string type" "float" (default half)
  QuantizeSpec colorQuantize{255, 0, 255, 0.5f};  ///< Quantize "rgba"
  QuantizeSpec depthQuantize{0, 0, 0, 0.0f};      ///< Quantize "z"
  /// "zfile"/"shadow": world to camera and world to screen (the image
  /// spanning [-1,1] in x and y, y up), row-vector convention.
  std::array<float, 16> worldToCamera{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  std::array<float, 16> worldToScreen{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
};

/// One output channel: its name in the file and where it is in a PixelBlock.
struct OutputChannel {
  std::string name;
  int source = 0;      ///< channel index in the frame layout
  bool depth = false;  ///< the Z channel
};

/// Expands a display mode into output channels; throws std::invalid_argument
/// naming the unknown item.
std::vector<OutputChannel> SelectChannels(const Frame& frame, std::string_view mode);

/// The receiving end of finished buckets. Calls come one at a time (the
/// Hider serialises them): Open, any number of WriteBucket, then Close or Abort.
class Display {
 public:
  virtual ~Display() = default;
  /// Opens the temporary output; throws std::runtime_error on failure.
  virtual void Open(const Frame& frame) = 0;
  /// Takes one finished bucket (frame channel layout, after exposure).
  virtual void WriteBucket(const PixelBlock& block) = 0;
  /// True when WriteBucket may be called from several threads at once (the
  /// display guards itself and compresses outside its lock); otherwise the
  /// Hider calls it from one thread at a time.
  virtual bool ConcurrentWrites() const { return false; }
  /// Completes the file and renames it to its final name; throws on failure
  /// (then nothing is left under the final name).
  virtual void Close() = 0;
  /// Abandons the output: the temporary file is removed.
  virtual void Abort() = 0;
  /// The final file name.
  virtual const std::string& Path() const = 0;
};

/// Creates the driver for spec.type; throws std::invalid_argument for an
/// unknown type. No driver needs OpenImageIO.
std::unique_ptr<Display> CreateDisplay(const DisplaySpec& spec);

/// A unique temporary name in the directory of `path` (hidden, same filesystem).
std::string TemporaryPathFor(const std::string& path);

}  // namespace hider
