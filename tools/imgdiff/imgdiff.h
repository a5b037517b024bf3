#pragma once
// Image comparison for reference and benchmark checks: RMS error, maximum
// error and the share of pixels whose error exceeds a threshold, per channel
// and overall, on top of OpenImageIO's ImageBufAlgo::compare (and
// compare_Yee for the perceptual metric).

#include <OpenImageIO/imagebuf.h>

#include <string>
#include <vector>

namespace imgdiff {

/// What to compare and how.
struct DiffOptions {
  float threshold = 1e-6f;  ///< a value differs when |A - B| > threshold
  bool perceptual = false;  ///< also run Yee's perceptual metric (first three channels)
};

/// Errors of one channel, or of all channels together.
struct ChannelError {
  std::string name;        ///< channel name ("R", ...) or "all"
  double rms = 0;          ///< root mean square of A - B
  double max = 0;          ///< largest |A - B|
  int maxX = 0, maxY = 0;  ///< pixel where the largest error is
  double shareOver = 0;    ///< share of pixels with |A - B| > threshold (any channel for "all")
};

/// The result of one comparison.
struct DiffResult {
  int width = 0, height = 0;
  std::vector<ChannelError> channels;  ///< one per channel, in file order
  ChannelError overall;                ///< over every channel
  bool perceptualRun = false;          ///< Yee's metric was run
  long perceptualFailPixels = 0;       ///< pixels Yee's metric calls visibly different
  /// True when no pixel exceeds the threshold (and, if run, Yee finds none).
  bool Same() const;
};

/// Compares two images of the same size and channel count. Returns false
/// and sets *error (naming what differs) on mismatched sizes or channels.
bool Compare(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b, const DiffOptions& options,
             DiffResult* result, std::string* error);

/// Reads an image as float (all channels); false with *error naming the file.
bool ReadImage(const std::string& path, OIIO::ImageBuf* image, std::string* error);

/// Reads both files and compares them.
bool CompareFiles(const std::string& pathA, const std::string& pathB, const DiffOptions& options,
                  DiffResult* result, std::string* error);

/// The result as a human-readable table.
std::string FormatText(const DiffResult& result, const DiffOptions& options);
/// The result as one JSON object.
std::string FormatJson(const DiffResult& result, const DiffOptions& options);

}  // namespace imgdiff
