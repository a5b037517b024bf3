#pragma once
// The per-frame options of RI 3.2 (section 4.1), with the spec's defaults.

#include <array>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "reyes/core/vec.h"
#include "reyes/user_params.h"
#include "rib/request.h"

namespace reyes {

/// RI_EPSILON and RI_INFINITY: the default clipping range.
inline constexpr float kRiEpsilon = 1.0e-10f;
/// RI_INFINITY.
inline constexpr float kRiInfinity = 1.0e38f;

/// A rectangle in screen space (ScreenWindow) or in NDC fractions (CropWindow).
struct Window {
  double xMin = 0, xMax = 1, yMin = 0, yMax = 1;  ///< left right bottom top (ScreenWindow order)
};

/// Which projection Projection chose.
enum class ProjectionKind { Orthographic, Perspective, None };

/// A ClippingPlane, converted to camera space when it was declared.
struct ClippingPlane {
  Vec3 point;   ///< a point on the plane
  Vec3 normal;  ///< points are clipped on the side this normal points to
};

/// One Quantize setting.
struct QuantizeSetting {
  int one = 0, min = 0, max = 0;
  float ditherAmplitude = 0;
};

/// One Display request.
struct Display {
  std::string name;  ///< without the leading '+'
  std::string type;  ///< "file", "framebuffer", "openexr", ...
  std::string mode;  ///< "rgb", "rgba", "z", or an AOV name
  rib::ParamList params;
  rib::Location loc;
  /// Declare'd types ("varying color") of the mode's comma-separated items,
  /// as in force at this Display (the pipeline types AOVs with them).
  std::map<std::string, std::string> declared;
};

/// One DisplayChannel request.
struct DisplayChannel {
  std::string channel;  ///< e.g. "color Ci" or "float z"
  rib::ParamList params;
};

/// Imager (a shader run on the final pixels).
struct ImagerBinding {
  std::string name;
  rib::ParamList params;
  rib::Location loc;  ///< where the Imager request was read
};

/// The most a scene may ask for (more is bounded, with a warning that names
/// the request): every count or size read from a scene has a limit, so that
/// no finite input makes the renderer run without end or run out of memory.
inline constexpr int kMaxResolution = 32768;          ///< Format, per side
inline constexpr float kMaxPixelSamples = 64.0f;      ///< PixelSamples, per direction
inline constexpr float kMaxFilterWidth = 16.0f;       ///< PixelFilter widths, in pixels
inline constexpr float kMinShadingRate = 1.0f / 256;  ///< ShadingRate (micropolygons of 1/16 pixel a side)
inline constexpr int kMaxBucketSize = 1024;           ///< Option "limits" "bucketsize", per side
inline constexpr int kMaxGridSize = 1 << 20;          ///< Option "limits" "gridsize"
/// Unset, "gridsize" is 1024 micropolygons, not PRMan's 256: a grid's fixed
/// costs (its plan measures, its setup in every bucket, the shader's
/// uniform steps) are then shared by four times the micropolygons. The
/// peer sphere renders 16-21% faster in less memory at the same error;
/// a grid dices about 3-9% more micropolygons (a tensor grid's rows take
/// the count of the row that needs most).
inline constexpr int kDefaultGridSize = 1024;

/// The options of one frame.
struct Options {
  int xResolution = 640;  ///< Format
  int yResolution = 480;
  float pixelAspectRatio = 1.0f;
  std::optional<float> frameAspectRatio;  ///< FrameAspectRatio; unset = derived from Format
  std::optional<Window> screenWindow;     ///< ScreenWindow; unset = derived from the aspect
  Window cropWindow;                      ///< CropWindow xmin xmax ymin ymax

  ProjectionKind projection = ProjectionKind::Orthographic;  ///< RI default: orthographic
  float fieldOfView = 90.0f;  ///< Projection "perspective" "fov"
  rib::ParamList projectionParams;

  float nearClip = kRiEpsilon;  ///< Clipping
  float farClip = kRiInfinity;
  std::vector<ClippingPlane> clippingPlanes;

  float fStop = std::numeric_limits<float>::infinity();  ///< DepthOfField (infinite = pinhole)
  float focalLength = 0.0f;
  float focalDistance = 0.0f;
  rib::Location depthOfFieldLoc;  ///< where DepthOfField set the f-stop

  float shutterOpen = 0.0f;  ///< Shutter
  float shutterClose = 0.0f;

  float pixelVariance = 0.0f;  ///< PixelVariance (0 = unspecified)
  float xSamples = 2.0f;       ///< PixelSamples
  float ySamples = 2.0f;
  std::string pixelFilter = "gaussian";  ///< PixelFilter
  float filterXWidth = 2.0f;
  float filterYWidth = 2.0f;

  float gain = 1.0f;  ///< Exposure
  float gamma = 1.0f;
  std::optional<ImagerBinding> imager;

  /// Quantize per type: "rgba" defaults to 255 0 255 0.5, "z" to 0 0 0 0.
  std::map<std::string, QuantizeSetting, std::less<>> quantize{{"rgba", {255, 0, 255, 0.5f}},
                                                               {"z", {0, 0, 0, 0.0f}}};
  std::vector<Display> displays;  ///< empty = the renderer's default display
  std::vector<DisplayChannel> displayChannels;
  std::string hider = "hidden";  ///< Hider
  rib::ParamList hiderParams;

  int colorSamples = 3;      ///< ColorSamples
  std::vector<float> nRGB;   ///< n x 3, row major; empty = identity (n == 3)
  std::vector<float> RGBn;   ///< 3 x n
  float relativeDetail = 1.0f;  ///< RelativeDetail
  std::string errorHandler = "print";  ///< ErrorHandler
  int frameNumber = 0;       ///< FrameBegin's number
  bool inFrame = false;      ///< inside FrameBegin/FrameEnd (frameNumber is its number)

  UserParams user;  ///< generic Option storage (searchpath, limits, ...)

  /// FrameAspectRatio if given, else xres * pixelaspect / yres.
  double FrameAspect() const;
  /// ScreenWindow if given, else [-a a -1 1] for aspect a >= 1, [-1 1 -1/a 1/a] below.
  Window EffectiveScreenWindow() const;
  /// Option "limits" "bucketsize". Unset: 32 x 32 pixels at up to 16
  /// PixelSamples a pixel, else 16 x 16 (about 16,384 samples a bucket or
  /// fewer; the image is the same for any bucket size, and a larger bucket
  /// spends less on the grids that reach several).
  std::array<int, 2> BucketSize() const;
  /// Option "limits" "gridsize" (default kDefaultGridSize micropolygons).
  int GridSize() const;
  /// Option "shutter" "offset" (PRMan; default 0): added to both Shutter
  /// times, so that a shutter given per frame meets absolute motion times.
  /// Finite values only (others count as 0).
  double ShutterOffset() const;
  /// The shutter's open and close times with the offset added.
  double ShutterOpen() const { return double(shutterOpen) + ShutterOffset(); }
  double ShutterClose() const { return double(shutterClose) + ShutterOffset(); }
  /// Option "limits" "othreshold" (default 0.996 each).
  Color OpacityThreshold() const;
  /// Option "searchpath" `kind` ("shader", "texture", ...), already expanded.
  std::string SearchPath(std::string_view kind) const;
};

}  // namespace reyes
