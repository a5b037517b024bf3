#pragma once
// The frame-wide settings of the hider and the layout of its output pixels.

#include <memory>
#include <string>
#include <vector>

#include "hider/filter.h"
#include "hider/sampler.h"

namespace hider {

/// A rectangle of pixels, half-open: [x0, x1) x [y0, y1).
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int Width() const { return x1 - x0; }    ///< pixels along x
  int Height() const { return y1 - y0; }   ///< pixels along y
  bool Empty() const { return x1 <= x0 || y1 <= y0; }  ///< no pixel inside
};

/// An arbitrary output variable the displays ask for.
struct AovChannel {
  std::string name;           ///< matches GridAov::name
  std::string type = "color";  ///< "float", "color", "point", "vector", "normal"
  /// 1 for float, 3 otherwise.
  int Components() const { return type == "float" ? 1 : 3; }
};

/// Everything the hider needs from the RI options (the pipeline converts
/// reyes::Options into this, keeping the hider free of the graphics state).
struct FrameOptions {
  int xResolution = 640;  ///< Format
  int yResolution = 480;
  /// CropWindow in NDC (xmin xmax ymin ymax, y down like raster).
  float cropXMin = 0, cropXMax = 1, cropYMin = 0, cropYMax = 1;
  int xSamples = 2;  ///< PixelSamples
  int ySamples = 2;
  FilterSpec filter;               ///< PixelFilter
  float nearClip = 1.0e-10f;       ///< Clipping: samples with z outside [near, far] are ignored
  float farClip = 1.0e38f;
  float opacityThreshold[3] = {0.996f, 0.996f, 0.996f};  ///< othreshold per channel
  int bucketSize = 16;             ///< bucket (and EXR tile) edge in pixels
  std::vector<AovChannel> aovs;    ///< AOVs carried to the displays
  float gain = 1.0f;               ///< Exposure
  float gamma = 1.0f;
  /// DepthOfField as a thin lens at the eye: seen through lens position
  /// (lu, lv) in the unit disk, a point at camera depth z moves in raster
  /// space by (lu * lensX, lv * lensY) * (1/z - 1/focalDistance), so its
  /// circle of confusion has raster radius |lensX * (1/z - 1/focalDistance)|
  /// (lensX = lens radius times raster pixels per unit of x/z). Zero lensX
  /// and lensY: a pinhole (no depth of field).
  float lensX = 0.0f, lensY = 0.0f;
  float invFocalDistance = 0.0f;
  /// True when the frame has depth of field.
  bool DepthOfField() const { return lensX != 0.0f || lensY != 0.0f; }
};

/// The pixels a bucket resolved: `channels` floats per pixel, interleaved,
/// rows top to bottom, in the frame's channel layout (Frame::ChannelNames).
struct PixelBlock {
  PixelRect rect;
  int channels = 0;
  std::vector<float> data;
  /// Channel c of pixel (x, y), in absolute pixel coordinates.
  float& At(int x, int y, int c) {
    return data[(std::size_t(y - rect.y0) * std::size_t(rect.Width()) + std::size_t(x - rect.x0)) *
                    std::size_t(channels) + std::size_t(c)];
  }
  /// Same, read-only.
  float At(int x, int y, int c) const {
    return data[(std::size_t(y - rect.y0) * std::size_t(rect.Width()) + std::size_t(x - rect.x0)) *
                    std::size_t(channels) + std::size_t(c)];
  }
};

/// Fixed channel positions in a PixelBlock; AOV components follow kFirstAov.
enum FrameChannel { kChanR = 0, kChanG, kChanB, kChanA, kChanZ, kFirstAov };

/// The immutable, shared description of a frame: options, filter, sampler,
/// bucket tiling of the crop window, and the output channel layout.
class Frame {
 public:
  /// Throws std::invalid_argument for an unknown filter or bad resolution.
  explicit Frame(const FrameOptions& options);

  const FrameOptions& Options() const { return options_; }  ///< as given
  const PixelFilter& Filter() const { return *filter_; }    ///< the pixel filter
  const PixelSampler& Sampler() const { return sampler_; }  ///< the sample pattern
  /// The pixels rendered: the crop window (pixel centres inside it).
  const PixelRect& CropPixels() const { return crop_; }
  int BucketsX() const { return bucketsX_; }  ///< buckets across the crop window
  int BucketsY() const { return bucketsY_; }  ///< buckets down the crop window
  /// The output pixels of bucket (bx, by), clipped to the crop window.
  PixelRect BucketPixels(int bx, int by) const;
  /// The pixels whose samples bucket (bx, by) holds: its output pixels
  /// grown by the filter margin. A grid matters to the bucket when its
  /// raster bound meets [x0, x1) x [y0, y1) of this rectangle.
  PixelRect BucketSamplePixels(int bx, int by) const;
  /// The buckets whose sample pixels a raster bound meets, as an inclusive
  /// range [*bx0, *bx1] x [*by0, *by1]; false when there are none (then the
  /// grid can be dropped).
  bool BucketsOverlapping(float xMin, float yMin, float xMax, float yMax, int* bx0, int* by0, int* bx1,
                          int* by1) const;
  /// Floats per output pixel: r g b a z, then each AOV's components.
  int ChannelCount() const { return channelCount_; }
  /// Offset of AOV `index` (in Options().aovs) in a pixel.
  int AovOffset(int index) const { return aovOffsets_[std::size_t(index)]; }
  /// Total AOV components.
  int AovComponents() const { return channelCount_ - kFirstAov; }
  /// Applies Exposure (gain, gamma) to the colour channels of a block.
  void Expose(PixelBlock& block) const;

 private:
  FrameOptions options_;
  std::unique_ptr<PixelFilter> filter_;
  PixelSampler sampler_;
  PixelRect crop_;
  int bucketsX_ = 0, bucketsY_ = 0;
  int channelCount_ = kFirstAov;
  std::vector<int> aovOffsets_;
};

/// The pixels whose centres lie in the NDC crop window (RI CropWindow):
/// x from ceil(xres*xmin - 0.5) to ceil(xres*xmax - 0.5), exclusive.
PixelRect CropWindowPixels(int xRes, int yRes, float xMin, float xMax, float yMin, float yMax);

}  // namespace hider
